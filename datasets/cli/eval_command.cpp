#include "eval_command.h"

#include <cstdio>
#include <iostream>
#include <sstream>

#include "airground/core/input_file.h"
#include "airground/datasets/dataset_loader.h"
#include "eval_report.h"
#include "progress_bar.h"

namespace airground::datasets {

int runEval(const EvalOptions& o) {
  EvaluationParams params;
  params.detectors.clear();
  std::stringstream list(o.detectors);
  for (std::string d; std::getline(list, d, ',');)
    if (!d.empty()) params.detectors.push_back(d);
  if (params.detectors.empty()) {
    std::fprintf(stderr, "airground dataset eval: --detector: no detector given\n");
    return 2;
  }
  params.known_altitude = !o.unknown_altitude;
  params.altitude_error_pct = o.altitude_error_pct;
  params.altitude_error_seed = o.altitude_error_seed;
  params.dictionary = o.dictionary;
  auto dataset = loadDataset(o.dataset);
  if (!dataset) {
    std::fprintf(stderr, "airground dataset eval: %s\n", dataset.error().message.c_str());
    return 1;
  }
  // The report's folder before the evaluation: one that cannot be made is refused now, not
  // after every frame has been read.
  if (!o.out.empty()) {
    if (const Status folder = prepareOutputFolder(o.out); !folder) {
      std::fprintf(stderr, "airground dataset eval: --out %s\n", folder.error().message.c_str());
      return 1;
    }
  }
  ProgressBar bar("eval", dataset->frames.size(), o.progress);
  auto result = evaluateDetectors(*dataset, params, [&](std::size_t done, std::size_t) { bar.update(done); });
  bar.finish();
  if (!result) {
    std::fprintf(stderr, "airground dataset eval: %s\n", result.error().message.c_str());
    return 2;
  }
  // One line on stderr however many frames were skipped; the table and the JSON list them all.
  if (result->skipped.size() == 1) std::fprintf(stderr, "skipped: %s\n", result->skipped.front().c_str());
  if (result->skipped.size() > 1)
    std::fprintf(stderr, "skipped: %s (and %zu more skipped frame(s), listed with the results)\n", result->skipped.front().c_str(),
                 result->skipped.size() - 1);
  if (o.json)
    std::cout << evaluationJson(*result, params).dump() << "\n";
  else
    std::cout << evaluationTable(*result, params);
  int status = result->skipped.empty() ? 0 : 1;
  if (!o.out.empty()) {
    auto written = writeEvaluationReport(o.out, *result, params);
    if (!written) {
      std::fprintf(stderr, "airground dataset eval: %s\n", written.error().message.c_str());
      status = 1;
    }
  }
  return status;
}

}  // namespace airground::datasets

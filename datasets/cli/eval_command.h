#pragma once
// `airground dataset eval`: runs detectors on a dataset and reports against its truth.

#include <cstdint>
#include <string>

#include "airground/datasets/detection_evaluation.h"

namespace airground::datasets {

struct EvalOptions {
  std::string dataset;
  std::string detectors = "robust,opencv,apriltag";
  std::string out;  ///< report folder; empty: none
  bool json = false;
  bool unknown_altitude = false;
  double altitude_error_pct = 0.0;    ///< --altitude-error PCT
  std::uint64_t altitude_error_seed = 1;  ///< --altitude-error-seed S
  std::string dictionary;  ///< --dict; empty: the dataset's
  bool progress = true;
};

int runEval(const EvalOptions& options);

}  // namespace airground::datasets

#pragma once
// `airground dataset eval`: runs detectors on a dataset and reports against its truth.

#include <string>

#include "airground/datasets/detection_evaluation.h"

namespace airground::datasets {

struct EvalOptions {
  std::string dataset;
  std::string detectors = "robust,opencv,apriltag";
  std::string out;  ///< report folder; empty: none
  bool json = false;
  bool unknown_altitude = false;
  std::string dictionary;  ///< --dict; empty: the dataset's
  bool progress = true;
};

int runEval(const EvalOptions& options);

}  // namespace airground::datasets

#pragma once
// `airground dataset generate`: renders a synthetic dataset in the airground format.

#include <cstdint>
#include <optional>
#include <string>

namespace airground::datasets {

struct GenerateOptions {
  std::string out;
  std::string preset = "paper";
  std::size_t frames = 500;
  std::uint64_t seed = 1;
  std::string camera_file;  ///< ViSP camera XML; empty: the preset's camera
  std::string dictionary;   ///< empty: the preset's
  std::optional<double> marker_side_m;  ///< none: the preset's
  bool progress = true;     ///< progress bar when stderr is a terminal
};

/// Returns the exit status; errors are printed as one line on stderr.
int runGenerate(const GenerateOptions& options);

}  // namespace airground::datasets

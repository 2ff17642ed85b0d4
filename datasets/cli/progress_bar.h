#pragma once
// A one-line progress bar on stderr, drawn only when stderr is a terminal.

#include <chrono>
#include <cstddef>
#include <string>

namespace airground::datasets {

class ProgressBar {
public:
  ProgressBar(std::string label, std::size_t total, bool enabled = true);
  void update(std::size_t done);
  /// Ends the line (when drawn).
  void finish();

private:
  std::string label_;
  std::size_t total_;
  bool enabled_;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace airground::datasets

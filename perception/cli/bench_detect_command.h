#pragma once
// `airground bench detect`: Google Benchmark, one thread (cv::setNumThreads(1)), times the
// robust detector with the altitude known (one side a) and unknown (the default range of
// sides) and OpenCV's baseline (cv::aruco::detectMarkers at its default parameters) on the
// same 320×240 and 640×480 frames in one run, then prints the CPU times and the ratios
// robust/opencv per frame size (below 1: robust is faster).

#include <cstdint>
#include <ostream>
#include <string>

#include <CLI/CLI.hpp>

namespace airground::perception {

struct BenchDetectOptions {
  double min_time_s = 0.5;  ///< Google Benchmark's minimum time per benchmark
  std::uint64_t seed = 1;   ///< seed of the composed frames
  /// Google Benchmark's --benchmark_filter: a regex on "detect/VARIANT/WxH" (all when empty)
  std::string filter;
  /// Folder to write the composed frames to as PNG (WxH.png), to run them through
  /// `airground detect` or another detector; none when empty.
  std::string save_frames;
};

/// Runs the benchmarks; returns 0, or 1 when a detector cannot be built or the filter
/// matches no benchmark.
int runBenchDetect(const BenchDetectOptions& options, std::ostream& out, std::ostream& err);

void addBenchDetectCommand(CLI::App& bench, int& exit_code);

}  // namespace airground::perception

#pragma once
// `airground bench detect`: Google Benchmark, one thread (cv::setNumThreads(1)), times the
// robust detector with the altitude known (one side a) and unknown (the default range of
// sides) and OpenCV's baseline (cv::aruco::detectMarkers at its default parameters) on the
// same 320×240 and 640×480 frames in one run, then prints the CPU times and the ratios
// robust/opencv per frame size (below 1: robust is faster); with --repetitions N, the
// medians of N runs interleaved at random.

#include <cstdint>
#include <ostream>
#include <string>

#include <CLI/CLI.hpp>

namespace airground::perception {

/// The most runs of each benchmark --repetitions takes.
inline constexpr int kMaxBenchRepetitions = 100;

struct BenchDetectOptions {
  double min_time_s = 0.5;  ///< Google Benchmark's minimum time per benchmark (per repetition)
  /// Runs of each benchmark; above 1 they are interleaved in random order with the other
  /// benchmarks' (Google Benchmark's random interleaving) and the ratios are those of the
  /// median CPU times, so that a slow spell of the machine falls on every detector alike.
  int repetitions = 1;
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

#include "bench_detect_command.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <map>
#include <optional>
#include <memory>
#include <regex>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "airground/perception/contour_candidates.h"
#include "airground/perception/marker_detector_factory.h"
#include "airground/perception/threshold_components.h"
#include "airground/render/synthetic_frames.h"

namespace airground::perception {
namespace {

struct BenchFrame {
  std::string name;  ///< "320x240", "640x480-oblique"
  vpImage<unsigned char> image;
  double marker_side_px = 0.0;  ///< 0 when the sides vary (an oblique view): no known-a run
};

// The frames come from the renderer's presets (render/): the paper preset seen straight
// down from 1 m by a camera of focal 0.8·width px, so that every marker's side is known,
// 0.08·width px (25.6 px on 320×240): a textured floor, dark blobs, 10 cm 4X4_50 markers
// with a 1.5-module margin, half of them with strokes across it, blur and noise. With
// oblique: the oblique preset (views 0–80° from the vertical), whose sides vary across the
// frame: no known-size run.
BenchFrame composeFrame(int width, int height, std::uint64_t seed, bool oblique = false) {
  render::PresetParams params = render::presetParams(oblique ? render::Preset::Oblique : render::Preset::Paper);
  params.width = static_cast<unsigned>(width);
  params.height = static_cast<unsigned>(height);
  params.focal_px = 0.8 * width;
  if (!oblique) {
    params.altitude_m = {1.0, 1.0};
    params.tilt_max_deg = 0.0;
    params.markers_min = params.markers_max = 4;
  }
  auto generator = render::SyntheticFrameGenerator::create(params, seed);  // 4X4_50 exists: cannot fail
  const render::RenderedFrame rendered = generator->frame(0).render();
  BenchFrame frame;
  frame.name = std::to_string(width) + "x" + std::to_string(height) + (oblique ? "-oblique" : "");
  frame.marker_side_px = oblique ? 0.0 : params.focal_px * params.marker_side_m / 1.0;
  frame.image = rendered.image;
  return frame;
}

// Google Benchmark's console table, plus each run's CPU time kept for the ratios: on a
// shared machine CPU time is what one thread of detection costs; wall time also counts the
// waits for a core.
class RatioReporter : public benchmark::ConsoleReporter {
public:
  RatioReporter() : ConsoleReporter(OO_Tabular) {}

  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs) {
      if (run.error_occurred) continue;
      // One run per benchmark, or with repetitions its median (the aggregates come after
      // the repetitions, so the median overwrites them).
      const bool median = run.run_type == Run::RT_Aggregate && run.aggregate_name == "median";
      if (run.run_type == Run::RT_Iteration || median) ms_[run.run_name.function_name] = run.GetAdjustedCPUTime();
    }
  }
  const std::map<std::string, double>& milliseconds() const { return ms_; }

private:
  std::map<std::string, double> ms_;
};

}  // namespace

int runBenchDetect(const BenchDetectOptions& options, std::ostream& out, std::ostream& err) {
  try {  // Google Benchmark matches names with an extended regular expression
    (void)std::regex(options.filter, std::regex::extended);
  } catch (const std::regex_error& e) {
    err << "airground bench detect: --filter '" << options.filter << "' is not a regular expression (" << e.what()
        << ")\n";
    return 2;
  }
  // Google Benchmark aborts the process on a minimum time that is not positive.
  if (!(options.min_time_s > 0.0) || !std::isfinite(options.min_time_s)) {
    err << "airground bench detect: --min-time " << options.min_time_s << ": must be a positive number of seconds\n";
    return 2;
  }
  if (options.repetitions < 1 || options.repetitions > kMaxBenchRepetitions) {
    err << "airground bench detect: --repetitions " << options.repetitions << " is outside [1, "
        << kMaxBenchRepetitions << "]\n";
    return 2;
  }
  const std::vector<BenchFrame> frames = {
      composeFrame(320, 240, options.seed), composeFrame(640, 480, options.seed + 1),
      composeFrame(1920, 1080, options.seed + 2), composeFrame(640, 480, options.seed + 3, true)};
  if (!options.save_frames.empty()) {
    for (const BenchFrame& frame : frames) {
      const std::string path = options.save_frames + "/" + frame.name + ".png";
      const cv::Mat image(static_cast<int>(frame.image.getHeight()),
                          static_cast<int>(frame.image.getWidth()), CV_8UC1,
                          const_cast<unsigned char*>(frame.image.bitmap));
      bool written = false;
      try {
        written = cv::imwrite(path, image);
      } catch (const cv::Exception&) {
      }
      if (!written) {
        err << "airground bench detect: --save-frames: cannot write " << path << "\n";
        return 1;
      }
    }
  }
  // The robust detector in both of its modes: the altitude known (a = f·d/z, the paper's
  // setting and what the mission and `live --altitude` use) and unknown (the default
  // range of sides, searched at several scales).
  struct Variant {
    std::string name;      ///< benchmark name part
    std::string detector;  ///< makeMarkerDetector name
    bool known_side;
  };
  const std::vector<Variant> variants = {{"robust-known-a", "robust", true},
                                         {"robust-range", "robust", false},
                                         {"opencv", "opencv", false}};
  std::vector<std::unique_ptr<MarkerDetector>> owned;
  std::vector<std::string> names;  // of the benchmarks registered
  size_t expected = 0;
  for (const BenchFrame& frame : frames) {
    for (const Variant& variant : variants) {
      if (variant.known_side && !(frame.marker_side_px > 0.0)) continue;
      ++expected;
      DetectorChoice choice;
      choice.detector = variant.detector;
      choice.dictionary = "4X4_50";
      if (variant.known_side) choice.expected_side_px = frame.marker_side_px;
      auto made = makeMarkerDetector(choice);
      if (!made) {
        err << "airground bench detect: " << made.error().message << "\n";
        continue;
      }
      MarkerDetector* detector = made->get();
      owned.push_back(std::move(*made));
      const vpImage<unsigned char>* image = &frame.image;
      names.push_back("detect/" + variant.name + "/" + frame.name);
      benchmark::RegisterBenchmark(names.back().c_str(),
                                   [detector, image](benchmark::State& state) {
                                     for (auto _ : state) detector->detect(*image);
                                     state.counters["markers"] = static_cast<double>(
                                         detector->detections().size());
                                   })
          ->Unit(benchmark::kMillisecond)
          ->MinTime(options.min_time_s)
          ->Repetitions(options.repetitions);
    }
  }
  // The classic pipeline's first stage alone, as cv::aruco::detectMarkers runs it: an adaptive
  // threshold at each of its windows (3, 13, 23 px, offset 7) and every contour of each
  // (RETR_LIST, CHAIN_APPROX_NONE), nothing after. A detector that runs this stage to find
  // what the classic detector finds (the robust detector's contour pass) costs at least this
  // much: its ratio is the floor of such a design.
  for (const BenchFrame& frame : frames) {
    const cv::Mat grey(static_cast<int>(frame.image.getHeight()), static_cast<int>(frame.image.getWidth()),
                       CV_8UC1, const_cast<unsigned char*>(frame.image.bitmap));
    names.push_back("detect/classic-contours/" + frame.name);
    benchmark::RegisterBenchmark(names.back().c_str(),
                                 [grey](benchmark::State& state) {
                                   const ContourCandidateParams classic;
                                   std::size_t contours = 0;
                                   for (auto _ : state) {
                                     contours = 0;
                                     for (const int window : contourThresholdWindows(classic)) {
                                       const cv::Mat dark = thresholdDarkAdaptive(grey, window, classic.threshold_offset);
                                       std::vector<std::vector<cv::Point>> found;
                                       cv::findContours(dark, found, cv::RETR_LIST, cv::CHAIN_APPROX_NONE);
                                       contours += found.size();
                                     }
                                   }
                                   state.counters["contours"] = static_cast<double>(contours);
                                 })
        ->Unit(benchmark::kMillisecond)
        ->MinTime(options.min_time_s)
        ->Repetitions(options.repetitions);
  }
  // A filter that matches nothing is refused here, with one line, before Google Benchmark
  // says so in its own words (its filter is a POSIX extended regex searched in the name; a
  // leading '-' negates it).
  if (!options.filter.empty() && options.filter[0] != '-') {
    const std::regex re(options.filter, std::regex::extended);
    if (std::none_of(names.begin(), names.end(), [&](const std::string& n) { return std::regex_search(n, re); })) {
      benchmark::ClearRegisteredBenchmarks();
      err << "airground bench detect: --filter '" << options.filter << "' matches no benchmark\n";
      return 1;
    }
  }
  // One thread: OpenCV would otherwise spread detectMarkers' thresholds over its pool, and
  // Google Benchmark's CPU time counts the calling thread only.
  const int opencv_threads = cv::getNumThreads();
  cv::setNumThreads(1);
  // Google Benchmark's flags, set by Initialize: random interleaving when repeating (the
  // default otherwise, as Initialize resets every flag it does not find). Initialize keeps
  // argv[0] and prints it with every later run's context: the strings live as long as the
  // program (ASan found a run reading them after a local copy was freed).
  {
    static char program[] = "airground bench detect";
    static char interleave[] = "--benchmark_enable_random_interleaving=true";
    std::vector<char*> argv{program};
    if (options.repetitions > 1) argv.push_back(interleave);
    int argc = static_cast<int>(argv.size());
    benchmark::Initialize(&argc, argv.data());
  }
  RatioReporter reporter;
  reporter.SetOutputStream(&out);
  reporter.SetErrorStream(&err);
  const size_t ran = options.filter.empty()
                         ? benchmark::RunSpecifiedBenchmarks(&reporter)
                         : benchmark::RunSpecifiedBenchmarks(&reporter, options.filter);
  benchmark::ClearRegisteredBenchmarks();
  cv::setNumThreads(opencv_threads);

  const auto& ms = reporter.milliseconds();
  auto cpuMs = [&ms](const std::string& variant, const BenchFrame& frame) -> std::optional<double> {
    const auto it = ms.find("detect/" + variant + "/" + frame.name);
    if (it == ms.end()) return std::nullopt;
    return it->second;
  };
  auto cell = [&out](std::optional<double> value, int width) {
    out << std::setw(width);
    if (value) out << *value; else out << "n/a";
  };
  out << "\nCPU time per frame (ms), one thread";
  if (options.repetitions > 1) out << ", median of " << options.repetitions << " runs interleaved";
  out << "; ratio = robust / opencv; classic = the classic\n"
      << "pipeline's thresholds and contours alone / opencv\n"
      << "frame            opencv  robust-known-a  ratio  robust-range  ratio  classic\n";
  int status = owned.size() == expected ? 0 : 1;
  if (ran == 0) {
    err << "airground bench detect: --filter '" << options.filter << "' matches no benchmark\n";
    status = 1;
  }
  for (const BenchFrame& frame : frames) {
    const std::optional<double> opencv = cpuMs("opencv", frame);
    const std::optional<double> known = cpuMs("robust-known-a", frame);
    const std::optional<double> range = cpuMs("robust-range", frame);
    auto ratio = [&opencv](std::optional<double> robust) -> std::optional<double> {
      if (!robust || !opencv) return std::nullopt;
      return *robust / *opencv;
    };
    out << std::left << std::setw(16) << frame.name << std::right << std::fixed
        << std::setprecision(3);
    cell(opencv, 7);
    cell(known, 16);
    cell(ratio(known), 7);
    cell(range, 14);
    cell(ratio(range), 7);
    cell(ratio(cpuMs("classic-contours", frame)), 9);
    out << "\n";
  }
  return status;
}

void addBenchDetectCommand(CLI::App& bench, int& exit_code) {
  auto options = std::make_shared<BenchDetectOptions>();
  CLI::App* cmd = bench.add_subcommand(
      "detect", "Time the robust detector (altitude known, and sides unknown) and the classic pipeline's threshold-and-contour stage against opencv on 320x240, 640x480, 1920x1080 and an oblique 640x480 frame (one thread)");
  cmd->add_option("--min-time", options->min_time_s, "Minimum seconds per benchmark")
      ->capture_default_str();
  cmd->add_option("--seed", options->seed, "Seed of the composed frames")->capture_default_str();
  cmd->add_option("--repetitions", options->repetitions,
                  "Runs of each benchmark, interleaved at random with the others'; the ratios are the medians'")
      ->capture_default_str();
  cmd->add_option("--filter", options->filter,
                  "Run only the benchmarks whose name (detect/VARIANT/WxH) matches this regex");
  cmd->add_option("--save-frames", options->save_frames,
                  "Write the composed frames to this existing folder as WxH.png");
  cmd->callback([options, &exit_code] {
    exit_code = runBenchDetect(*options, std::cout, std::cerr);
  });
}

}  // namespace airground::perception

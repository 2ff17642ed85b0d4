#include "bench_detect_command.h"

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
      ms_[run.run_name.function_name] = run.GetAdjustedCPUTime();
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
      benchmark::RegisterBenchmark(("detect/" + variant.name + "/" + frame.name).c_str(),
                                   [detector, image](benchmark::State& state) {
                                     for (auto _ : state) detector->detect(*image);
                                     state.counters["markers"] = static_cast<double>(
                                         detector->detections().size());
                                   })
          ->Unit(benchmark::kMillisecond)
          ->MinTime(options.min_time_s);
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
    benchmark::RegisterBenchmark(("detect/classic-contours/" + frame.name).c_str(),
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
        ->MinTime(options.min_time_s);
  }
  // One thread: OpenCV would otherwise spread detectMarkers' thresholds over its pool, and
  // Google Benchmark's CPU time counts the calling thread only.
  const int opencv_threads = cv::getNumThreads();
  cv::setNumThreads(1);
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
  out << "\nCPU time per frame (ms), one thread; ratio = robust / opencv; classic = the classic\n"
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
  cmd->add_option("--filter", options->filter,
                  "Run only the benchmarks whose name (detect/VARIANT/WxH) matches this regex");
  cmd->add_option("--save-frames", options->save_frames,
                  "Write the composed frames to this existing folder as WxH.png");
  cmd->callback([options, &exit_code] {
    exit_code = runBenchDetect(*options, std::cout, std::cerr);
  });
}

}  // namespace airground::perception

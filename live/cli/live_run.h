#pragma once
// `airground live`: the options and the run they describe (sources, detector, poses,
// outputs), kept apart from the CLI11 wiring so tests can run it in-process.

#include <atomic>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>

#include "airground/live/body_pose_source.h"
#include "airground/live/frame_source.h"
#include "airground/live/live_pipeline.h"
#include "airground/perception/marker_detector.h"

namespace airground::live {

/// Most threads --opencv-threads may ask for (OpenCV crashed at exit with 100 000).
inline constexpr int kMaxOpenCvThreads = 256;

struct LiveOptions {
  std::string source;
  std::string camera_file;
  std::string extrinsics_file;
  std::string dictionary = "4X4_50";
  double marker_size_m = 0.0;
  std::string detector = "robust";
  double altitude_m = 0.0;
  std::string pose_source;
  std::string publish;
  std::string record_dir;
  bool display = false;
  /// Threads OpenCV may use inside one detection. 1 by default: the pipeline already runs
  /// capture and processing on two threads, and OpenCV's OpenMP workers spin between
  /// parallel regions, which on a small on-board computer costs more than they save.
  int opencv_threads = 1;  ///< 1 to kMaxOpenCvThreads
  FrameSourceParams source_params;
  LivePipelineParams pipeline;
};

/// The pieces a run is made of, so a test can put in its own source or detector.
struct LiveParts {
  std::unique_ptr<FrameSource> source;
  std::unique_ptr<perception::MarkerDetector> detector;
};

/// Runs `airground live` until the source ends or stop is set: JSON lines on out, reports
/// and statistics on err. parts may hold a source or detector to use instead of those the
/// options name. Returns the exit code (0: ended normally; 1: bad input or a failure,
/// reported on err in one line).
int runLive(const LiveOptions& options, LiveParts parts, std::ostream& out, std::ostream& err,
            std::atomic<bool>& stop);

}  // namespace airground::live

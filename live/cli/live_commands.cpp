#include "live_commands.h"

#include <atomic>
#include <iostream>

#include "live_run.h"
#include "airground/core/signal_watch.h"

namespace airground::live {

void addLiveCommands(CLI::App& app, CLI::App& /*bench*/, int& exit_code) {
  auto options = std::make_shared<LiveOptions>();
  CLI::App* live = app.add_subcommand("live", "Live camera pipeline: frames in, marker detections out as JSON lines");
  live->add_option("--source", options->source, "/dev/videoN, a video file, a folder of images or a pattern img_%04d.png")->required();
  live->add_option("--camera", options->camera_file, "Camera file (ViSP XML or OpenCV YAML); needed for poses");
  live->add_option("--extrinsics", options->extrinsics_file, "Camera-to-body extrinsics YAML (BTC); needed for ITM");
  live->add_option("--dict", options->dictionary, "Marker dictionary")->capture_default_str();
  live->add_option("--marker-size", options->marker_size_m, "Marker side in metres (black border included)");
  live->add_option("--detector", options->detector, "robust|opencv|aruco2014|apriltag")->capture_default_str();
  live->add_option("--altitude", options->altitude_m,
                   "Camera altitude above the markers, metres: the robust detector looks for sides a = f·d/z");
  live->add_option("--pose-source", options->pose_source, "Body poses ITB: a pose file or udp://HOST:PORT");
  live->add_option("--publish", options->publish, "Send the JSON lines to tcp://HOST:PORT or udp://HOST:PORT");
  live->add_option("--record", options->record_dir, "Keep frames and JSON lines in this folder");
  live->add_flag("--display", options->display, "Show the detections in a window when a display exists");
  live->add_flag("--realtime", options->pipeline.realtime, "Play a file at its nominal frame rate");
  live->add_flag("--loop", options->pipeline.loop, "Start a file again at its end");
  live->add_option("--fps", options->source_params.sequence_fps, "Frame rate of an image sequence")->capture_default_str();
  live->add_option("--queue", options->pipeline.queue_capacity, "Frames waiting for detection (1 or 2)")
      ->check(CLI::Range(1, 2))->capture_default_str();
  live->add_option("--stats-period", options->pipeline.stats_period_s, "Seconds between statistics lines on stderr (0: none)")->capture_default_str();
  live->add_option("--opencv-threads", options->opencv_threads, "Threads OpenCV may use within one detection")->capture_default_str();
  live->add_option("--max-frames", options->pipeline.max_frames, "Stop after this many frames (0: no limit)");
  live->add_option("--duration", options->pipeline.max_duration_s, "Stop after this many seconds (0: no limit)");
  live->callback([options, &exit_code] {
    std::atomic<bool> stop{false};
    airground::SignalWatch signals(stop);
    exit_code = runLive(*options, LiveParts{}, std::cout, std::cerr, stop);
  });
}

}  // namespace airground::live

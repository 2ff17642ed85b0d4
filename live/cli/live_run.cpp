#include "live_run.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <mutex>
#include <ostream>
#include <thread>

#include <opencv2/core/utility.hpp>
#include <opencv2/core/utils/logger.hpp>

#include "airground/calib/extrinsics_file.h"
#include "airground/live/detection_display.h"
#include "airground/live/endpoint.h"
#include "airground/live/frame_recorder.h"
#include "airground/live/marker_frame_processor.h"
#include "airground/live/stream_publisher.h"
#include "airground/perception/camera_file.h"
#include "airground/perception/marker_detector_factory.h"
#include "airground/perception/marker_localizer.h"

namespace airground::live {

namespace {

Result<std::unique_ptr<perception::MarkerDetector>> makeDetector(const LiveOptions& o) {
  perception::DetectorChoice choice;
  choice.detector = o.detector;
  choice.dictionary = o.dictionary;
  // The robust detector is given a = f·d/z with every frame (MarkerFrameProcessor), not here.
  Result<std::unique_ptr<perception::MarkerDetector>> d = perception::makeMarkerDetector(choice);
  if (d) return d;
  // A known detector that cannot be made was refused for its dictionary (or AprilTag family).
  const std::vector<std::string> names = perception::detectorNames();
  const bool known = std::find(names.begin(), names.end(), o.detector) != names.end();
  return makeError(std::string(known ? "argument --dict: " : "argument --detector: ") + d.error().message);
}

double secondsSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

int runLive(const LiveOptions& o, LiveParts parts, std::ostream& out, std::ostream& err,
            std::atomic<bool>& stop) {
  std::mutex err_mutex;
  auto log = [&](const std::string& line) {
    std::lock_guard<std::mutex> lock(err_mutex);
    err << line << '\n' << std::flush;
  };
  auto fail = [&](const std::string& message) {
    log("airground live: " + message);
    return 1;
  };

  if (o.opencv_threads < 1 || o.opencv_threads > kMaxOpenCvThreads)
    return fail("argument --opencv-threads: must be from 1 to " + std::to_string(kMaxOpenCvThreads) + " (got " +
                std::to_string(o.opencv_threads) + ")");
  // More threads than cores gains nothing and makes TBB print its own warning on stderr.
  cv::setNumThreads(std::min(o.opencv_threads, static_cast<int>(std::max(1u, std::thread::hardware_concurrency()))));
  // Our one line says what failed; OpenCV's own log lines would break that rule.
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
  // Everything that can be checked before the first frame is, so bad input costs nothing.
  std::optional<perception::CameraModel> camera;
  if (!o.camera_file.empty()) {
    Result<perception::CameraModel> c = perception::readCameraFile(o.camera_file);
    if (!c) return fail(c.error().message);
    camera = *c;
  }
  if (o.marker_size_m < 0.0) return fail("argument --marker-size: must be positive");
  if (o.altitude_m < 0.0) return fail("argument --altitude: must be positive");
  // a = f·d/z: an altitude without the camera's f or the marker's d would be ignored.
  if (o.altitude_m > 0.0 && (!camera || !(o.marker_size_m > 0.0)))
    return fail("argument --altitude: needs --camera and --marker-size (a = f·d/z)");
  // Limits and periods: 0 turns them off; a negative or non-finite one is a mistake.
  auto seconds = [](double s) { return std::isfinite(s) && s >= 0.0; };
  if (!seconds(o.pipeline.stats_period_s)) return fail("argument --stats-period: must be a number of seconds >= 0");
  if (!seconds(o.pipeline.max_duration_s)) return fail("argument --duration: must be a number of seconds >= 0");
  if (o.pipeline.max_frames < 0) return fail("argument --max-frames: must be >= 0");
  // A recording is a dataset: dataset eval needs its marker side.
  if (!o.record_dir.empty() && !(o.marker_size_m > 0.0))
    return fail("argument --record: needs --marker-size (the recording's dataset.yaml records the marker side)");
  std::optional<vpHomogeneousMatrix> bTc;
  if (!o.extrinsics_file.empty()) {
    Result<calib::CameraExtrinsics> e = calib::readExtrinsicsFile(o.extrinsics_file);
    if (!e) return fail(e.error().message);
    bTc = e->bTc;
  }
  std::unique_ptr<BodyPoseSource> poses;
  if (!o.pose_source.empty()) {
    if (!bTc) return fail("argument --pose-source: needs --extrinsics (BTC) to place markers in I");
    Result<std::unique_ptr<BodyPoseSource>> p = makeBodyPoseSource(o.pose_source);
    if (!p) return fail(p.error().message);
    poses = std::move(*p);
  }
  std::unique_ptr<StreamPublisher> publisher;
  if (!o.publish.empty()) {
    Result<Endpoint> e = parseEndpoint(o.publish, "argument --publish");
    if (!e) return fail(e.error().message);
    Result<std::unique_ptr<StreamPublisher>> p = StreamPublisher::open(*e);
    if (!p) return fail(p.error().message);
    publisher = std::move(*p);
  }
  if (!parts.source) {
    Result<std::unique_ptr<FrameSource>> s = makeFrameSource(o.source, o.source_params);
    if (!s) return fail(s.error().message);
    parts.source = std::move(*s);
  }
  if (!parts.detector) {
    Result<std::unique_ptr<perception::MarkerDetector>> d = makeDetector(o);
    if (!d) return fail(d.error().message);
    parts.detector = std::move(*d);
  }
  std::unique_ptr<FrameRecorder> recorder;
  if (!o.record_dir.empty()) {
    datasets::DatasetInfo info;
    if (camera && camera->width > 0 && camera->height > 0)
      info.camera = datasets::DatasetCamera{camera->intrinsics, camera->width, camera->height};
    info.dictionary = o.dictionary;
    info.marker_side_m = o.marker_size_m;
    info.made_by = {{"tool", "airground live"}, {"source", o.source}, {"detector", o.detector}};
    Result<std::unique_ptr<FrameRecorder>> r = FrameRecorder::create(o.record_dir, std::move(info));
    if (!r) return fail(r.error().message);
    recorder = std::move(*r);
  }
  std::unique_ptr<DetectionDisplay> display;
  if (o.display) {
    display = std::make_unique<DetectionDisplay>();
    if (!display->available()) {
      log("airground live: " + display->why());
      display.reset();
    }
  }

  // Poses CTM need the camera and the marker size; without them detections carry corners only.
  // The robust detector's a = f·d/z needs them too, and --altitude.
  perception::MarkerLocalizerParams localizer_params;
  localizer_params.camera = camera;
  localizer_params.marker_side_m = o.marker_size_m;
  localizer_params.bTc = bTc;
  localizer_params.margin_inside_image = 0.0;  // the markers' margin is unknown: no border gate
  Result<perception::MarkerLocalizer> localizer =
      perception::MarkerLocalizer::create(std::move(parts.detector), std::move(localizer_params));
  if (!localizer) return fail(localizer.error().message);
  MarkerFrameProcessor processor(std::move(*localizer), poses.get(),
                                 o.altitude_m > 0.0 ? std::optional<double>(o.altitude_m) : std::nullopt);
  const perception::MarkerDetector& detector = processor.localizer().detector();
  const std::string source_name = parts.source->name();
  auto handle = [&](const Frame& frame) -> Result<double> {
    if (camera && camera->width > 0 && camera->height > 0 &&
        (frame.image.getWidth() != camera->width || frame.image.getHeight() != camera->height))
      return makeError("camera file '" + o.camera_file + "' is calibrated for " + std::to_string(camera->width) +
                       "x" + std::to_string(camera->height) + " but source '" + source_name + "' delivers " +
                       std::to_string(frame.image.getWidth()) + "x" + std::to_string(frame.image.getHeight()));
    // An image the detector cannot take (the AprilTag library crashes on some) ends the run.
    if (const Status takes = detector.checkImage(frame.image.getWidth(), frame.image.getHeight()); !takes)
      return makeError("source '" + source_name + "', frame " + std::to_string(frame.index) + ": " +
                       takes.error().message);
    const FrameReport report = processor.process(frame);
    nlohmann::json json = toJson(report, 0.0);
    const double latency_s = secondsSince(frame.captured);
    json["latency_ms"] = 1e3 * latency_s;
    const std::string line = json.dump();
    out << line << '\n' << std::flush;
    if (publisher) publisher->publish(line);
    if (recorder) recorder->record(frame.index, frame.image, line);
    if (display) display->show(frame, report);
    return latency_s;
  };

  LivePipeline pipeline(*parts.source, handle, log, o.pipeline);
  if (poses) pipeline.setStatisticsNote([&] { return describe(poses->counts(), poses->name()); });
  const Status ran = pipeline.run(stop);
  const Status recorded = recorder ? recorder->finish() : okStatus();
  if (publisher) publisher->close();  // bounded; what it could not send counts as dropped
  // The summary tells what a run did; a run refused at its first frame (a camera file of
  // another size, an image the detector cannot take) did nothing, and its error is its one line.
  if (pipeline.started() && (ran || pipeline.totals().processed > 0)) {
    log(describe(pipeline.totals()));
    log("live: " + parts.source->describeStamps());
  }
  if (poses) log("live: " + describe(poses->counts(), poses->name()));
  if (publisher)
    log("airground live: published " + std::to_string(publisher->sent()) + " lines to " + publisher->endpoint().url() +
        ", " + std::to_string(publisher->dropped()) + " dropped");
  if (recorder) {
    log("airground live: recorded " + std::to_string(recorder->recorded()) + " frames in '" + o.record_dir + "', " +
        std::to_string(recorder->dropped()) + " dropped");
    if (!recorded) return fail(recorded.error().message);
  }
  if (!ran) return fail(ran.error().message);
  return 0;
}

}  // namespace airground::live

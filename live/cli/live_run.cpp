#include "live_run.h"

#include <chrono>
#include <filesystem>
#include <map>
#include <fstream>
#include <iterator>
#include <regex>
#include <mutex>
#include <ostream>

#include <visp3/core/vpXmlParserCamera.h>

#include "airground/live/camera_extrinsics_file.h"
#include "airground/live/detection_display.h"
#include "airground/live/endpoint.h"
#include "airground/live/frame_recorder.h"
#include "airground/live/marker_frame_processor.h"
#include "airground/live/stream_publisher.h"
#include "airground/perception/robust_marker_detector.h"

namespace airground::live {

namespace {

struct CameraFile {
  vpCameraParameters cam;
  unsigned width = 0;
  unsigned height = 0;
};

// Until perception's camera-file reader lands: ViSP XML only.
Result<CameraFile> readCamera(const std::string& path) {
  if (!std::filesystem::exists(path)) return makeError("camera file '" + path + "': no such file");
  // ViSP's parser matches a camera by name only: take the first <name>.
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::smatch name;
  if (!std::regex_search(text, name, std::regex("<name>\\s*([^<]*?)\\s*</name>")))
    return makeError("camera file '" + path + "': no <camera><name> in it");
  vpXmlParserCamera parser;
  CameraFile c;
  try {
    if (parser.parse(c.cam, path, name[1], vpCameraParameters::perspectiveProjWithDistortion) != vpXmlParserCamera::SEQUENCE_OK &&
        parser.parse(c.cam, path, name[1], vpCameraParameters::perspectiveProjWithoutDistortion) != vpXmlParserCamera::SEQUENCE_OK)
      return makeError("camera file '" + path + "': no camera in it");
  } catch (const std::exception& e) {
    return makeError("camera file '" + path + "': " + e.what());
  }
  c.width = parser.getWidth();
  c.height = parser.getHeight();
  return c;
}

// Until perception's detector factory lands: the robust detector, predefined 4x4 dictionaries.
Result<std::unique_ptr<perception::MarkerDetector>> makeDetector(const LiveOptions& o,
                                                                 const std::optional<CameraFile>& camera) {
  if (o.detector != "robust") return makeError("argument --detector: '" + o.detector + "' is not available in this build");
  static const std::map<std::string, int> kDictionaries = {
      {"4X4_50", cv::aruco::DICT_4X4_50}, {"4X4_100", cv::aruco::DICT_4X4_100},
      {"4X4_250", cv::aruco::DICT_4X4_250}, {"4X4_1000", cv::aruco::DICT_4X4_1000}};
  const auto dict = kDictionaries.find(o.dictionary);
  if (dict == kDictionaries.end()) return makeError("argument --dict: unknown dictionary '" + o.dictionary + "'");
  perception::RobustMarkerDetectorParams p;
  p.dictionary = cv::aruco::getPredefinedDictionary(dict->second);
  if (o.marker_size_m > 0.0) p.marker_side_m = o.marker_size_m;
  if (camera) p.focal_px = camera->cam.get_px();
  if (o.altitude_m > 0.0) p.altitude_m = o.altitude_m;
  Result<perception::RobustMarkerDetector> d = perception::RobustMarkerDetector::create(p);
  if (!d) return d.error();
  return std::unique_ptr<perception::MarkerDetector>(std::make_unique<perception::RobustMarkerDetector>(std::move(*d)));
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

  // Everything that can be checked before the first frame is, so bad input costs nothing.
  std::optional<CameraFile> camera;
  if (!o.camera_file.empty()) {
    Result<CameraFile> c = readCamera(o.camera_file);
    if (!c) return fail(c.error().message);
    camera = *c;
  }
  std::optional<vpHomogeneousMatrix> bTc;
  if (!o.extrinsics_file.empty()) {
    Result<vpHomogeneousMatrix> e = readCameraExtrinsics(o.extrinsics_file);
    if (!e) return fail(e.error().message);
    bTc = *e;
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
    Result<std::unique_ptr<perception::MarkerDetector>> d = makeDetector(o, camera);
    if (!d) return fail(d.error().message);
    parts.detector = std::move(*d);
  }
  std::unique_ptr<FrameRecorder> recorder;
  if (!o.record_dir.empty()) {
    Result<std::unique_ptr<FrameRecorder>> r = FrameRecorder::create(o.record_dir);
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

  MarkerFrameProcessor processor(*parts.detector, {}, poses.get(), bTc);
  const std::string source_name = parts.source->name();
  auto handle = [&](const Frame& frame) -> Result<double> {
    if (camera && camera->width > 0 &&
        (frame.image.getWidth() != camera->width || frame.image.getHeight() != camera->height))
      return makeError("camera file '" + o.camera_file + "' is calibrated for " + std::to_string(camera->width) +
                       "x" + std::to_string(camera->height) + " but source '" + source_name + "' delivers " +
                       std::to_string(frame.image.getWidth()) + "x" + std::to_string(frame.image.getHeight()));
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
  const Status ran = pipeline.run(stop);
  if (recorder) recorder->flush();
  if (publisher) publisher->flush();
  if (pipeline.started()) log(describe(pipeline.totals()));
  if (publisher)
    log("airground live: published " + std::to_string(publisher->sent()) + " lines to " + publisher->endpoint().url() +
        ", " + std::to_string(publisher->dropped()) + " dropped");
  if (recorder) {
    log("airground live: recorded " + std::to_string(recorder->recorded()) + " frames in '" + o.record_dir + "', " +
        std::to_string(recorder->dropped()) + " dropped");
    if (!recorder->error().empty()) return fail(recorder->error());
  }
  if (!ran) return fail(ran.error().message);
  return 0;
}

}  // namespace airground::live

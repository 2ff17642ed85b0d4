// Writes the acceptance video of `airground live` into DIR: a downward camera flying
// back and forth over 16 markers (DICT_4X4_50, 0.2 m) lying on a textured floor, rendered
// by the dataset renderer, as a lossless video (video.avi, FFV1 or raw Y800), with its exact camera
// (camera.xml, ViSP format, camera name "airground"), its camera poses as body poses
// (poses.csv, "airground body poses v1"; the body is the camera: extrinsics.yaml holds the
// identity) and the ground truth of every frame (truth.jsonl: one line per frame,
// {"frame", "stamp_s", "markers": [{"id", "corners" [[u,v]×4], "fully_visible", "iTm"}]}).
//
// usage: airground_live_test_video DIR [--width 640 --height 480 --fps 30 --seconds 60 --codec FFV1|Y800]

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <opencv2/videoio.hpp>
#include <visp3/core/vpImageConvert.h>
#include <visp3/core/vpQuaternionVector.h>
#include <visp3/core/vpRotationMatrix.h>
#include <visp3/core/vpRxyzVector.h>

#include "airground/calib/extrinsics_file.h"
#include "airground/render/marker_cells.h"
#include "airground/render/scene_renderer.h"
#include "airground/live/marker_frame_processor.h"
#include "airground/perception/camera_file.h"

namespace {

using namespace airground;

struct VideoSpec {
  unsigned width = 640, height = 480;
  double fps = 30.0;
  double seconds = 60.0;
  double focal_px = 500.0;
  double marker_side_m = 0.2;
  std::uint64_t seed = 7;
  /// FFV1 (lossless, small) or Y800 (raw grey: 300 kB a frame, but decoding costs next to
  /// nothing, like a camera's frames; the real-time acceptance run uses it).
  std::string codec = "FFV1";
};

/// The camera's flight at time t: sweeps along x, sways in y, yaws and climbs a little, so
/// markers enter, cross and leave the view all along the video.
vpHomogeneousMatrix cameraPose(double t) {
  const double two_pi = 2.0 * M_PI;
  const double x = 3.0 * std::sin(two_pi * t / 30.0);
  const double y = 0.4 * std::sin(two_pi * t / 11.0);
  const double z = 2.0 + 0.3 * std::sin(two_pi * t / 23.0);
  const double yaw = 0.4 * std::sin(two_pi * t / 17.0);
  // Looking straight down: C's x along I's x, C's y along −I's y, C's z along −I's z, then yaw.
  const vpRotationMatrix down(vpRxyzVector(M_PI, 0.0, 0.0));
  const vpRotationMatrix turn(vpRxyzVector(0.0, 0.0, yaw));
  return vpHomogeneousMatrix(vpTranslationVector(x, y, z), turn * down);
}

Result<render::Scene> markerField(const VideoSpec& spec) {
  render::Scene scene;
  scene.floor.x_min = -5.0;
  scene.floor.x_max = 5.0;
  scene.floor.y_min = -2.5;
  scene.floor.y_max = 2.5;
  scene.floor.texel_m = 0.002;
  scene.floor.seed = spec.seed;
  int id = 0;
  for (int row = 0; row < 2; ++row) {
    for (int col = 0; col < 8; ++col, ++id) {
      Result<cv::Mat> cells = render::arucoMarkerCells("4X4_50", id);
      if (!cells) return cells.error();
      render::SceneMarker m;
      m.id = id;
      m.dictionary = "4X4_50";
      m.cells = *cells;
      m.side_m = spec.marker_side_m;
      m.x = -3.5 + col * 1.0;
      m.y = row == 0 ? -0.5 : 0.5;
      m.yaw = 0.3 * (id % 5) - 0.6;
      scene.markers.push_back(std::move(m));
    }
  }
  return scene;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Writes the acceptance video of airground live (renderer, markers moving through the view)"};
  std::string dir;
  VideoSpec spec;
  app.add_option("DIR", dir, "Output folder")->required();
  app.add_option("--width", spec.width)->capture_default_str();
  app.add_option("--height", spec.height)->capture_default_str();
  app.add_option("--fps", spec.fps)->capture_default_str();
  app.add_option("--seconds", spec.seconds)->capture_default_str();
  app.add_option("--codec", spec.codec, "FFV1 or Y800 (both lossless)")->check(CLI::IsMember({"FFV1", "Y800"}))->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) {
    std::fprintf(stderr, "airground_live_test_video: cannot create '%s': %s\n", dir.c_str(), ec.message().c_str());
    return 1;
  }
  Result<render::Scene> scene = markerField(spec);
  if (!scene) {
    std::fprintf(stderr, "airground_live_test_video: %s\n", scene.error().message.c_str());
    return 1;
  }
  const render::SceneRenderer renderer(std::move(*scene));
  const vpCameraParameters cam(spec.focal_px, spec.focal_px, 0.5 * (spec.width - 1), 0.5 * (spec.height - 1));

  perception::CameraModel model;
  model.intrinsics = cam;
  model.width = spec.width;
  model.height = spec.height;
  calib::CameraExtrinsics identity;  // the body is the camera: poses.csv holds ITC
  for (Status written : {perception::writeVispCameraXml(dir + "/camera.xml", model, "airground"),
                         calib::writeExtrinsicsFile(dir + "/extrinsics.yaml", identity)}) {
    if (!written) {
      std::fprintf(stderr, "airground_live_test_video: %s\n", written.error().message.c_str());
      return 1;
    }
  }
  const std::string& c = spec.codec;
  cv::VideoWriter video(dir + "/video.avi", cv::CAP_FFMPEG, cv::VideoWriter::fourcc(c[0], c[1], c[2], c[3]), spec.fps,
                        cv::Size(static_cast<int>(spec.width), static_cast<int>(spec.height)), false);
  if (!video.isOpened()) {
    std::fprintf(stderr, "airground_live_test_video: cannot write %s/video.avi (%s)\n", dir.c_str(), c.c_str());
    return 1;
  }
  std::ofstream truth(dir + "/truth.jsonl");
  std::ofstream poses(dir + "/poses.csv");
  poses << "# airground body poses v1\nt,x,y,z,qw,qx,qy,qz\n";
  poses.precision(9);

  const auto frames = static_cast<std::int64_t>(std::llround(spec.fps * spec.seconds));
  vpImage<unsigned char> image;
  render::FrameTruth frame_truth;
  cv::Mat grey;
  for (std::int64_t k = 0; k < frames; ++k) {
    const double t = static_cast<double>(k) / spec.fps;
    const vpHomogeneousMatrix iTc = cameraPose(t);
    render::Optics optics;
    optics.blur_sigma_px = 0.5;
    optics.noise_sigma = 2.0;
    optics.seed = spec.seed + static_cast<std::uint64_t>(k);
    renderer.render(iTc, cam, spec.width, spec.height, optics, image, frame_truth);
    vpImageConvert::convert(image, grey);
    video.write(grey);

    nlohmann::json markers = nlohmann::json::array();
    for (const render::MarkerTruth& m : frame_truth.markers) {
      nlohmann::json corners = nlohmann::json::array();
      for (const vpImagePoint& c : m.corners) corners.push_back({c.get_u(), c.get_v()});
      markers.push_back({{"id", m.id}, {"corners", corners}, {"fully_visible", m.fully_visible},
                         {"iTm", live::poseJson(m.iTm)}});
    }
    truth << nlohmann::json{{"frame", k}, {"stamp_s", t}, {"markers", markers}}.dump() << '\n';
    vpQuaternionVector q;
    iTc.extract(q);
    poses << t << ',' << iTc[0][3] << ',' << iTc[1][3] << ',' << iTc[2][3] << ',' << q.w() << ',' << q.x() << ','
          << q.y() << ',' << q.z() << '\n';
    if (k % 300 == 0) std::fprintf(stderr, "airground_live_test_video: frame %lld/%lld\n", static_cast<long long>(k),
                                   static_cast<long long>(frames));
  }
  std::fprintf(stderr, "airground_live_test_video: wrote %lld frames to %s/video.avi\n", static_cast<long long>(frames),
               dir.c_str());
  return 0;
}

#include "airground/mission/twin_camera.h"

#include <algorithm>
#include <cstring>

#include <opencv2/imgcodecs.hpp>

#include "airground/render/scene_renderer.h"
#include "airground/mission/camera_marker_locator.h"
#include "airground/mission/twin_scene.h"

namespace airground::mission {

Result<TwinCamera> makeTwinCamera(const World& world) {
  auto scene = twinScene(world);
  if (!scene) return scene.error();
  // Shared: the renderer is built once (the floor texture) and the std::function is copyable;
  // so are the image and truth it renders into (no allocation per frame).
  auto renderer = std::make_shared<render::SceneRenderer>(std::move(*scene));
  auto image = std::make_shared<vpImage<unsigned char>>();
  auto truth = std::make_shared<render::FrameTruth>();
  const vpCameraParameters cam = cameraParameters(world.camera);
  const CameraSpec spec = world.camera;
  const std::uint64_t seed = world.seed;
  const ErrorSources errors = world.error_sources;
  TwinCamera camera;
  camera.renderer = [renderer, image, truth, cam, spec, seed, errors](const Eigen::Isometry3d& i_T_c, const Eigen::Vector3d& velocity,
                                               std::uint64_t index, CameraFrame& frame) {
    render::Optics optics;
    optics.blur_sigma_px = 0.5;  // the AR.Drone's small lens is not perfectly sharp
    optics.noise_sigma = errors.image_noise.value_or(2.0);
    optics.illumination_gradient = errors.lighting_gradient;
    optics.vignetting = errors.vignetting;
    const double exposure = errors.exposure_s.value_or(spec.exposure);
    optics.seed = seed * 1000003u + index;
    // Motion blur only when the image moves by half a pixel or more during the exposure
    // (rendering it costs one more pass per sample; the coverage flight blurs ~0.4 px).
    const double height = std::max(0.1, i_T_c.translation().z());
    if (velocity.norm() * exposure * spec.px / height >= 0.5) {
      optics.velocity_i = cv::Vec3d(velocity.x(), velocity.y(), velocity.z());
      optics.exposure_s = exposure;
    }
    // A rolling shutter: each row at its own instant of the flight (the renderer's bands).
    if (errors.rolling_shutter_s > 0.0) {
      optics.velocity_i = cv::Vec3d(velocity.x(), velocity.y(), velocity.z());
      optics.rolling_shutter_s = errors.rolling_shutter_s;
    }
    renderer->render(toVisp(i_T_c), cam, static_cast<unsigned>(spec.width), static_cast<unsigned>(spec.height),
                     optics, *image, *truth);
    frame.width = image->getWidth();
    frame.height = image->getHeight();
    frame.step = frame.width;
    frame.data.assign(image->bitmap, image->bitmap + std::size_t(frame.width) * frame.height);
    if (errors.jpeg_quality) {
      // A lossy video link (the AR.Drone streams its camera compressed): each frame through
      // OpenCV's JPEG codec at the world's quality.
      const cv::Mat grey(static_cast<int>(frame.height), static_cast<int>(frame.width), CV_8UC1, frame.data.data());
      std::vector<unsigned char> bytes;
      cv::imencode(".jpg", grey, bytes, {cv::IMWRITE_JPEG_QUALITY, *errors.jpeg_quality});
      const cv::Mat decoded = cv::imdecode(bytes, cv::IMREAD_GRAYSCALE);
      if (decoded.size() == grey.size()) decoded.copyTo(grey);
    }
  };
  auto locator = CameraMarkerLocator::create(world);
  if (!locator) return locator.error();
  camera.locator = std::move(*locator);
  // One more for the second search thread (MissionOptions::search_threads).
  auto second = CameraMarkerLocator::create(world);
  if (!second) return second.error();
  camera.more_locators.push_back(std::move(*second));
  return camera;
}

}  // namespace airground::mission

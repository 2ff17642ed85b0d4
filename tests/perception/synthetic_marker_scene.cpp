#include "synthetic_marker_scene.h"

#include <stdexcept>

#include <opencv2/aruco.hpp>

#include "airground/render/synthetic_frames.h"

namespace airground::perception::test {
namespace {

/// The predefined dictionary's name as the renderer takes it ("4X4_50"), found by content.
std::string dictionaryName(const cv::aruco::Dictionary& dictionary) {
  const std::pair<cv::aruco::PREDEFINED_DICTIONARY_NAME, const char*> known[] = {
      {cv::aruco::DICT_4X4_50, "4X4_50"},   {cv::aruco::DICT_4X4_100, "4X4_100"},
      {cv::aruco::DICT_4X4_250, "4X4_250"}, {cv::aruco::DICT_5X5_50, "5X5_50"},
      {cv::aruco::DICT_6X6_50, "6X6_50"},   {cv::aruco::DICT_6X6_250, "6X6_250"}};
  for (const auto& [id, name] : known) {
    const cv::Ptr<cv::aruco::Dictionary> d = cv::aruco::getPredefinedDictionary(id);
    if (d->markerSize == dictionary.markerSize && d->bytesList.rows == dictionary.bytesList.rows &&
        cv::norm(d->bytesList, dictionary.bytesList, cv::NORM_INF) == 0)
      return name;
  }
  throw std::invalid_argument("synthetic_marker_scene: not a predefined dictionary the tests use");
}

}  // namespace

Scene renderScene(const cv::aruco::Dictionary& dictionary, const SceneOptions& o, std::mt19937_64& rng) {
  render::PresetParams p = render::presetParams(render::Preset::Paper);
  p.width = static_cast<unsigned>(o.width);
  p.height = static_cast<unsigned>(o.height);
  p.focal_px = o.focal_px;
  p.dictionary = dictionaryName(dictionary);
  p.marker_side_m = o.marker_side_m;
  p.margin_modules = o.margin_modules;
  p.altitude_m = {o.depth_min_m, o.depth_max_m};
  p.tilt_max_deg = o.max_tilt_deg;
  p.blur_sigma_px = {o.blur_sigma_min_px, o.blur_sigma_max_px};
  p.noise_sigma = {o.noise_sigma_min, o.noise_sigma_max};
  p.markers_min = p.markers_max = o.markers;
  p.stroke_probability = o.stroke_probability;
  auto generator = render::SyntheticFrameGenerator::create(p, rng());
  if (!generator) throw std::invalid_argument("synthetic_marker_scene: " + generator.error().message);
  const render::RenderedFrame frame = generator->frame(0).render();
  Scene scene;
  scene.image = cv::Mat(static_cast<int>(frame.image.getHeight()), static_cast<int>(frame.image.getWidth()), CV_8UC1,
                        const_cast<unsigned char*>(frame.image.bitmap))
                    .clone();
  for (const render::MarkerTruth& t : frame.truth.markers) {
    if (!t.fully_visible) continue;
    SceneMarker m;
    m.id = t.id;
    for (int k = 0; k < 4; ++k)
      m.corners[k] = cv::Point2f(static_cast<float>(t.corners[k].get_u()), static_cast<float>(t.corners[k].get_v()));
    m.perturbed = t.has(render::perturbation::kStrokes);
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) m.R(r, c) = t.cTm[r][c];
      m.t[r] = t.cTm[r][3];
    }
    m.side_px = o.focal_px * o.marker_side_m / m.t[2];
    scene.markers.push_back(m);
  }
  return scene;
}

}  // namespace airground::perception::test

#include "airground/mission/twin_scene.h"

#include <cmath>
#include <random>

#include "airground/render/marker_cells.h"
#include "airground/render/synthetic_frames.h"

namespace airground::mission {


Result<render::Scene> twinScene(const World& world, const TwinSceneParams& params) {
  std::mt19937_64 rng(world.seed ^ 0x5CE4Eull);
  render::Scene scene;
  Eigen::Vector2d lo = world.area.boundary.front(), hi = lo;
  for (const auto& p : world.area.boundary) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  scene.floor.x_min = lo.x() - params.floor_border;
  scene.floor.y_min = lo.y() - params.floor_border;
  scene.floor.x_max = hi.x() + params.floor_border;
  scene.floor.y_max = hi.y() + params.floor_border;
  scene.floor.texel_m = params.texel_m;
  scene.floor.seed = world.seed;

  for (std::size_t i = 0; i < world.markers.size(); ++i) {
    const MarkerSpec& m = world.markers[i];
    auto cells = render::arucoMarkerCells(world.marker_dictionary, m.id);
    if (!cells) return makeError("world field 'markers[" + std::to_string(i) + "].id': " + cells.error().message);
    render::SceneMarker marker;
    marker.id = m.id;
    marker.dictionary = world.marker_dictionary;
    marker.cells = *cells;
    marker.side_m = m.size;
    marker.margin_modules = m.margin / marker.moduleM();
    // A print scale error (error_sources) scales the whole print, margin included; the UAV
    // believes m.size.
    marker.side_m *= 1.0 + world.error_sources.print_scale;
    marker.x = m.position.x();
    marker.y = m.position.y();
    marker.yaw = m.yaw;
    const MarkerPlacement lie = markerPlacement(world, i);  // not flat: error_sources.marker_tilt
    marker.tilt = lie.tilt;
    marker.tilt_axis = lie.tilt_axis;
    marker.z = lie.centre.z();
    // Paper Fig. 6: curves from inside the black border out across the margin, touching the
    // border as the objects that defeat the classic detector do.
    render::MarginStrokeStyle style;
    style.margin_modules = marker.margin_modules;
    style.thickness_modules = params.stroke_thickness_modules;
    marker.strokes = render::paperMarginStrokes(rng, m.strokes, m.size, marker.moduleM(), style);
    scene.markers.push_back(std::move(marker));
  }

  // Dark blobs on the bare floor, off the markers' paper.
  std::uniform_real_distribution<double> ux(lo.x(), hi.x()), uy(lo.y(), hi.y()), r(0.006, 0.03), a(0.0, M_PI);
  const int blobs = static_cast<int>(params.blobs_per_m2 * (hi - lo).prod());
  for (int k = 0; k < blobs; ++k) {
    render::DistractorBlob b;
    b.x = ux(rng);
    b.y = uy(rng);
    b.radius_a = r(rng);
    b.radius_b = 0.5 * b.radius_a;
    b.angle = a(rng);
    bool on_paper = false;
    for (const auto& m : world.markers)
      on_paper = on_paper || (m.position - Eigen::Vector2d(b.x, b.y)).norm() < m.size / 2.0 + m.margin + b.radius_a + 0.05;
    if (!on_paper) scene.blobs.push_back(b);
  }

  for (const auto& o : world.obstacles) {
    render::Obstacle prism;
    Polygon p = outline(o);
    double area2 = 0.0;  // the renderer wants counter-clockwise footprints
    for (std::size_t k = 0; k < p.size(); ++k) {
      const auto& u = p[k];
      const auto& v = p[(k + 1) % p.size()];
      area2 += u.x() * v.y() - v.x() * u.y();
    }
    if (area2 < 0.0) std::reverse(p.begin(), p.end());
    for (const auto& v : p) prism.footprint.emplace_back(v.x(), v.y());
    prism.z_top = o.height;
    scene.obstacles.push_back(prism);
  }
  return scene;
}

}  // namespace airground::mission

#include "airground/mission/twin_camera.h"

#include <algorithm>

#include <gtest/gtest.h>

#include "airground/mission/camera_marker_locator.h"
#include "airground/mission/twin_scene.h"
#include "airground/mission/world_file.h"
#include "default_world.h"

namespace airground::mission {
namespace {

using airground::mission::test::defaultWorld;

Eigen::Isometry3d hoverOver(const Eigen::Vector2d& xy, double altitude) {
  Eigen::Isometry3d i_T_b = Eigen::Isometry3d::Identity();
  i_T_b.translation() = Eigen::Vector3d(xy.x(), xy.y(), altitude);
  return i_T_b;
}

TEST(TwinScene, DrawsEveryMarkerWithItsMarginAndStrokes) {
  const World world = defaultWorld();
  auto scene = twinScene(world);
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  ASSERT_EQ(scene->markers.size(), world.markers.size());
  for (std::size_t i = 0; i < world.markers.size(); ++i) {
    EXPECT_EQ(scene->markers[i].id, world.markers[i].id);
    EXPECT_NEAR(scene->markers[i].paperHalfSideM(), world.markers[i].size / 2 + world.markers[i].margin, 1e-12);
    EXPECT_EQ(static_cast<int>(scene->markers[i].strokes.size()), world.markers[i].strokes);
  }
  EXPECT_EQ(scene->obstacles.size(), world.obstacles.size());
}

// error_sources.marker_tilt: every print tilted by the angle, about its own axis, resting on
// its lowest corner; the twin locates each at its tilted centre, the truth it is scored on.
TEST(TwinScene, TiltsEveryMarkerOntoItsLowestCornerAndTheTwinLocatesItsCentre) {
  World world = defaultWorld();
  world.error_sources.marker_tilt_deg = 10.0;
  auto scene = twinScene(world);
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  auto camera = makeTwinCamera(world);
  ASSERT_TRUE(camera.ok()) << camera.error().message;
  for (std::size_t i = 0; i < world.markers.size(); ++i) {
    const render::SceneMarker& m = scene->markers[i];
    EXPECT_NEAR(m.tilt, 10.0 * M_PI / 180.0, 1e-15);
    EXPECT_NEAR(m.z, m.restingHeight(), 1e-12);
    const MarkerPlacement lie = markerPlacement(world, i);
    EXPECT_NEAR(m.z, lie.centre.z(), 1e-12);
    double lowest = 1e9;
    const double h = m.paperHalfSideM();
    for (double a : {-h, h})
      for (double b : {-h, h}) lowest = std::min(lowest, (m.iTm() * vpColVector{a, b, 0.0, 1.0})[2]);
    EXPECT_NEAR(lowest, 0.0, 1e-12) << "marker " << m.id;

    const Eigen::Isometry3d i_T_b = hoverOver(world.markers[i].position + Eigen::Vector2d(0.1, -0.05),
                                              world.uav.coverage_altitude);
    CameraFrame frame;
    camera->renderer(i_T_b * world.camera.body_T_camera, Eigen::Vector3d::Zero(), 0, frame);
    const auto located = camera->locator->locate(frame, i_T_b);
    const auto it = std::find_if(located.begin(), located.end(), [&](const LocatedMarker& l) { return l.id == m.id; });
    ASSERT_NE(it, located.end()) << "marker " << m.id;
    EXPECT_LT((it->position - lie.centre).norm(), 0.01) << "marker " << m.id;
  }
}

TEST(TwinCamera, LocatesAMarkerSeenFromTheCoverageAltitudeWithinACentimetre) {
  const World world = defaultWorld();
  auto camera = makeTwinCamera(world);
  ASSERT_TRUE(camera.ok()) << camera.error().message;
  for (const auto& marker : world.markers) {
    const Eigen::Isometry3d i_T_b = hoverOver(marker.position + Eigen::Vector2d(0.1, -0.05), world.uav.coverage_altitude);
    CameraFrame frame;
    camera->renderer(i_T_b * world.camera.body_T_camera, Eigen::Vector3d::Zero(), 0, frame);
    ASSERT_EQ(frame.width, 320u);
    const auto located = camera->locator->locate(frame, i_T_b);  // a neighbour may be in view too
    const auto it = std::find_if(located.begin(), located.end(), [&](const LocatedMarker& m) { return m.id == marker.id; });
    ASSERT_NE(it, located.end()) << "marker " << marker.id;
    EXPECT_LT((it->position - Eigen::Vector3d(marker.position.x(), marker.position.y(), 0.0)).norm(), 0.01)
        << "marker " << marker.id;
    for (const auto& m : located)  // every marker seen is a real one
      EXPECT_TRUE(std::any_of(world.markers.begin(), world.markers.end(), [&](const MarkerSpec& w) { return w.id == m.id; }));
  }
}

// The detector's a = f·d/z follows the measured height: at 1.6× the coverage altitude a
// marker is 0.6× the side expected while covering, outside the detector's side tolerance.
TEST(TwinCamera, LocatesAMarkerSeenFromAboveTheCoverageAltitude) {
  const World world = defaultWorld();
  auto camera = makeTwinCamera(world);
  ASSERT_TRUE(camera.ok()) << camera.error().message;
  const MarkerSpec& marker = world.markers.front();
  const double altitude = 1.6 * world.uav.coverage_altitude;
  const Eigen::Isometry3d i_T_b = hoverOver(marker.position + Eigen::Vector2d(0.05, 0.05), altitude);
  CameraFrame frame;
  camera->renderer(i_T_b * world.camera.body_T_camera, Eigen::Vector3d::Zero(), 0, frame);
  const auto located = camera->locator->locate(frame, i_T_b);
  const auto it = std::find_if(located.begin(), located.end(), [&](const LocatedMarker& m) { return m.id == marker.id; });
  ASSERT_NE(it, located.end());
  EXPECT_LT((it->position - Eigen::Vector3d(marker.position.x(), marker.position.y(), 0.0)).norm(), 0.02);
  // The detector was given the a of the camera height measured at this frame (a kept at
  // the coverage altitude would be 1.6 times too large). Since the robust detector's classic
  // contour pass also runs with a known side (outlines of 0.5-1.6 of it), a stale a alone no
  // longer loses this marker; it did before, when only the size-aware pass ran.
  const double camera_height = (i_T_b * world.camera.body_T_camera).translation().z();
  const vpCameraParameters& intrinsics = believedCamera(world).model.intrinsics;
  const double f = 0.5 * (intrinsics.get_px() + intrinsics.get_py());
  auto locator = CameraMarkerLocator::create(world);
  ASSERT_TRUE(locator.ok());
  EXPECT_FALSE((*locator)->lastExpectedSides().has_value());
  (*locator)->locate(frame, i_T_b);
  ASSERT_TRUE((*locator)->lastExpectedSides().has_value());
  EXPECT_NEAR((*locator)->lastExpectedSides()->min_px, f * marker.size / camera_height, 1e-9 * f);
  EXPECT_EQ((*locator)->lastExpectedSides()->max_px, (*locator)->lastExpectedSides()->min_px);
}

// Seen at the side of the image with the border across its white margin, a marker is
// dropped: its corners there come out shrunk and its position too far along the ray.
TEST(TwinCamera, DropsAMarkerWhoseMarginTheImageBorderCuts) {
  const World world = defaultWorld();
  auto camera = makeTwinCamera(world);
  ASSERT_TRUE(camera.ok()) << camera.error().message;
  const MarkerSpec& marker = world.markers.front();
  // 0.41 m to the side at 0.95 m: the black square ends ~4 px from the image border, inside
  // the 8 px of its margin.
  const Eigen::Isometry3d i_T_b = hoverOver(marker.position + Eigen::Vector2d(0.0, 0.41), world.uav.coverage_altitude);
  CameraFrame frame;
  camera->renderer(i_T_b * world.camera.body_T_camera, Eigen::Vector3d::Zero(), 0, frame);
  EXPECT_TRUE(camera->locator->locate(frame, i_T_b).empty());
  CameraMarkerLocatorParams keep_all;  // the premise: the detector does find it
  keep_all.margin_inside_image = 0.0;
  auto locator = CameraMarkerLocator::create(world, keep_all);
  ASSERT_TRUE(locator.ok());
  const auto located = (*locator)->locate(frame, i_T_b);
  ASSERT_EQ(located.size(), 1u);
  EXPECT_EQ(located[0].id, marker.id);
}

TEST(TwinCamera, SeesNoMarkerOverBareFloor) {
  const World world = defaultWorld();
  auto camera = makeTwinCamera(world);
  ASSERT_TRUE(camera.ok());
  const Eigen::Isometry3d i_T_b = hoverOver({0.4, 0.3}, world.uav.coverage_altitude);
  CameraFrame frame;
  camera->renderer(i_T_b * world.camera.body_T_camera, Eigen::Vector3d::Zero(), 0, frame);
  EXPECT_TRUE(camera->locator->locate(frame, i_T_b).empty());
}

TEST(TwinCamera, RendersTheSameFrameTwice) {
  const World world = defaultWorld();
  auto camera = makeTwinCamera(world);
  ASSERT_TRUE(camera.ok());
  const Eigen::Isometry3d i_T_c = hoverOver({2.0, 1.5}, 1.0) * world.camera.body_T_camera;
  CameraFrame a, b;
  camera->renderer(i_T_c, Eigen::Vector3d(0.3, 0, 0), 7, a);
  camera->renderer(i_T_c, Eigen::Vector3d(0.3, 0, 0), 7, b);
  EXPECT_EQ(a.data, b.data);
}

}  // namespace
}  // namespace airground::mission

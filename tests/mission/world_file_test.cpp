#include "airground/mission/world_file.h"

#include <string>

#include <gtest/gtest.h>

#include "airground/datasets/lens_distortion.h"

namespace airground::mission {
namespace {

// The smallest valid world: every required field, defaults for the rest.
const std::string kMinimalWorld = R"(version: 1
seed: 7
area: {type: rectangle, min: [0, 0], max: [4, 3]}
markers:
  - {id: 1, position: [1.0, 1.0], size: 0.1}
  - {id: 2, position: [3.0, 2.0], size: 0.1}
uav: {start: [0.5, 2.5, 0.0, 0.0]}
ugvs:
  - {name: ugv0, start: [0.5, 0.5, 0.0]}
  - {name: ugv1, start: [0.5, 1.0, 0.0]}
camera:
  width: 320
  height: 240
  intrinsics: {px: 320, py: 320, u0: 159.5, v0: 119.5}
  frame_rate: 15
)";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// The error of a world that must be refused: one line, naming the source.
std::string errorOf(const std::string& yaml) {
  const auto world = parseWorld(yaml, "w.yaml");
  EXPECT_FALSE(world.ok());
  if (world.ok()) return "";
  const std::string& message = world.error().message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  EXPECT_EQ(message.rfind("w.yaml", 0), 0u) << message;
  return message;
}

TEST(WorldFile, ReadsTheMinimalWorldWithDefaults) {
  const auto world = parseWorld(kMinimalWorld, "w.yaml");
  ASSERT_TRUE(world.ok()) << world.error().message;
  EXPECT_EQ(world->seed, 7u);
  ASSERT_EQ(world->markers.size(), 2u);
  EXPECT_DOUBLE_EQ(world->markers[0].margin, 0.025);  // a quarter of the side by default
  EXPECT_EQ(world->ugvs.size(), 2u);
  EXPECT_EQ(world->marker_dictionary, "DICT_4X4_50");
  EXPECT_TRUE(world->camera.body_T_camera.isApprox(downwardCameraPose()));
}

TEST(WorldFile, ReadsTheDefaultWorldOfTheReferenceExperiment) {
  const auto world = loadWorldFile(std::string(AIRGROUND_WORLDS_DIR) + "/default.yaml");
  ASSERT_TRUE(world.ok()) << world.error().message;
  EXPECT_EQ(world->markers.size(), 5u);
  EXPECT_EQ(world->ugvs.size(), 2u);
  EXPECT_EQ(world->camera.width, 320);
  EXPECT_EQ(world->camera.height, 240);
  EXPECT_DOUBLE_EQ(world->camera.frame_rate, 15.0);
  EXPECT_EQ(world->lidar.rays, 360);
  EXPECT_FALSE(world->obstacles.empty());
  int with_strokes = 0;
  for (const auto& m : world->markers) {
    EXPECT_DOUBLE_EQ(m.size, 0.10);
    with_strokes += m.strokes > 0;
  }
  EXPECT_GT(with_strokes, 0);
  // Its rpy extrinsics describe the same downward camera, 5 cm below the body.
  EXPECT_TRUE(world->camera.body_T_camera.isApprox(downwardCameraPose(0.05), 1e-12));
}

TEST(WorldFile, RefusesAMissingFieldNamingIt) {
  const std::string e = errorOf(replaced(kMinimalWorld, "  width: 320\n", ""));
  EXPECT_NE(e.find("'camera.width' is missing"), std::string::npos) << e;
}

TEST(WorldFile, RefusesAWrongTypeNamingTheFieldAndItsLine) {
  const std::string e = errorOf(replaced(kMinimalWorld, "width: 320", "width: wide"));
  EXPECT_NE(e.find("w.yaml:12: field 'camera.width' must be an integer, got 'wide'"), std::string::npos) << e;
}

TEST(WorldFile, RefusesAListWhereANumberBelongs) {
  const std::string e = errorOf(replaced(kMinimalWorld, "seed: 7", "seed: [7]"));
  EXPECT_NE(e.find("'seed' must be a non-negative integer"), std::string::npos) << e;
}

TEST(WorldFile, RefusesAMarkerOutsideTheArea) {
  const std::string e = errorOf(replaced(kMinimalWorld, "position: [3.0, 2.0]", "position: [5.2, 1.0]"));
  EXPECT_NE(e.find("'markers[1].position': marker 2 at (5.20, 1.00) is outside the search area"), std::string::npos) << e;
}

TEST(WorldFile, RefusesAMarkerWhoseMarginCrossesTheBorder) {
  const std::string e = errorOf(replaced(kMinimalWorld, "position: [3.0, 2.0]", "position: [3.95, 2.0]"));
  EXPECT_NE(e.find("'markers[1].position'"), std::string::npos) << e;
}

TEST(WorldFile, RefusesOverlappingStartPoses) {
  const std::string e = errorOf(replaced(kMinimalWorld, "start: [0.5, 1.0, 0.0]", "start: [0.6, 0.5, 0.0]"));
  EXPECT_NE(e.find("'ugvs[1].start': start (0.60, 0.50) overlaps ugvs[0].start"), std::string::npos) << e;
}

TEST(WorldFile, RefusesAGroundRobotStartingUnderTheUav) {
  const std::string e = errorOf(replaced(kMinimalWorld, "start: [0.5, 1.0, 0.0]", "start: [0.5, 2.4, 0.0]"));
  EXPECT_NE(e.find("'ugvs[1].start'"), std::string::npos) << e;
  EXPECT_NE(e.find("overlaps uav.start"), std::string::npos) << e;
}

TEST(WorldFile, RefusesAStartInsideAnObstacle) {
  const std::string e = errorOf(kMinimalWorld + "obstacles:\n  - {shape: circle, center: [0.5, 0.6], radius: 0.2}\n");
  EXPECT_NE(e.find("'ugvs[0].start'"), std::string::npos) << e;
  EXPECT_NE(e.find("obstacles[0]"), std::string::npos) << e;
}

TEST(WorldFile, RefusesAMarkerUnderAnObstacle) {
  const std::string e = errorOf(kMinimalWorld + "obstacles:\n  - {shape: box, center: [1.0, 1.0], size: [0.4, 0.4]}\n");
  EXPECT_NE(e.find("'markers[0].position': marker 1 at (1.00, 1.00) is under obstacles[0]"), std::string::npos) << e;
}

TEST(WorldFile, RefusesAnUnknownFieldSoTyposAreNotIgnored) {
  const std::string e = errorOf(replaced(kMinimalWorld, "frame_rate: 15", "frame_rate: 15\n  framerate: 30"));
  EXPECT_NE(e.find("'camera.framerate' is not a known field"), std::string::npos) << e;
}

TEST(WorldFile, RefusesAnotherVersion) {
  const std::string e = errorOf(replaced(kMinimalWorld, "version: 1", "version: 2"));
  EXPECT_NE(e.find("'version' is 2"), std::string::npos) << e;
}

TEST(WorldFile, RefusesADuplicateMarkerId) {
  const std::string e = errorOf(replaced(kMinimalWorld, "{id: 2,", "{id: 1,"));
  EXPECT_NE(e.find("'markers[1].id': repeats id 1 of markers[0]"), std::string::npos) << e;
}

TEST(WorldFile, RefusesAnIdOutsideTheDictionary) {
  const std::string e = errorOf(replaced(kMinimalWorld, "{id: 2,", "{id: 50,"));
  EXPECT_NE(e.find("'markers[1].id': 50 is not in DICT_4X4_50"), std::string::npos) << e;
}

TEST(WorldFile, RefusesMarkersOfDifferentSizes) {
  const std::string e = errorOf(replaced(kMinimalWorld, "position: [3.0, 2.0], size: 0.1", "position: [3.0, 2.0], size: 0.2"));
  EXPECT_NE(e.find("'markers[1].size': differs from markers[0].size"), std::string::npos) << e;
}

TEST(WorldFile, RefusesAnUnknownObstacleShape) {
  const std::string e = errorOf(kMinimalWorld + "obstacles:\n  - {shape: cone, center: [2, 2]}\n");
  EXPECT_NE(e.find("'obstacles[0].shape' must be circle, box or polygon, got 'cone'"), std::string::npos) << e;
  EXPECT_EQ(e.rfind("w.yaml:17:", 0), 0u) << e;  // the line of the bad value
}

TEST(WorldFile, RefusesAnUnknownAreaTypeNamingItsLine) {
  const std::string e = errorOf(replaced(kMinimalWorld, "area: {type: rectangle,", "area: {type: circle,"));
  EXPECT_NE(e.find("'area.type' must be rectangle or polygon, got 'circle'"), std::string::npos) << e;
  EXPECT_EQ(e.rfind("w.yaml:3:", 0), 0u) << e;
}

TEST(WorldFile, GivesKduTheBestInverseOfKudWhenOnlyKudIsGiven) {
  // The twin renders with kud's exact inverse and the UAV undistorts with kdu: without a
  // kdu, 0 would leave the detections distorted.
  const std::string yaml = replaced(kMinimalWorld, "  frame_rate: 15\n", "  distortion: {kud: 0.05}\n  frame_rate: 15\n");
  const auto world = parseWorld(yaml, "w.yaml");
  ASSERT_TRUE(world.ok()) << world.error().message;
  EXPECT_DOUBLE_EQ(world->camera.kud, 0.05);
  EXPECT_DOUBLE_EQ(world->camera.kdu, datasets::fitInverseKdu(320, 320, 159.5, 119.5, 0.05, 320, 240));
  EXPECT_LT(world->camera.kdu, 0.0);
  const auto given = parseWorld(replaced(yaml, "{kud: 0.05}", "{kud: 0.05, kdu: -0.04}"), "w.yaml");
  ASSERT_TRUE(given.ok());
  EXPECT_DOUBLE_EQ(given->camera.kdu, -0.04);  // a calibrated kdu is kept
}

TEST(WorldFile, ReadsAPolygonAreaAndChecksMarkersAgainstIt) {
  const std::string triangle = "area: {type: polygon, vertices: [[0, 0], [4, 0], [0, 3]]}";
  const std::string yaml = replaced(kMinimalWorld, "area: {type: rectangle, min: [0, 0], max: [4, 3]}", triangle);
  const std::string e = errorOf(yaml);  // (3, 2) is outside the triangle
  EXPECT_NE(e.find("'markers[1].position'"), std::string::npos) << e;
  const auto ok = parseWorld(replaced(yaml, "position: [3.0, 2.0]", "position: [1.5, 0.5]"), "w.yaml");
  ASSERT_TRUE(ok.ok()) << ok.error().message;
  EXPECT_EQ(ok->area.boundary.size(), 3u);
}

TEST(WorldFile, RefusesLanesTooFarApartToSeeEveryMarkerWhole) {
  // 320 px at f = 320 px from 1 m: a 1 m footprint across the lanes; a 10 cm marker with
  // 2.5 cm margins spans up to 0.21 m at 45°, and the 3 px border rule takes 9 mm each side.
  const std::string wide = replaced(kMinimalWorld, "uav: {start: [0.5, 2.5, 0.0, 0.0]}",
                                    "uav: {start: [0.5, 2.5, 0.0, 0.0], lane_spacing: 0.8}");
  const std::string e = errorOf(wide);
  EXPECT_NE(e.find("'uav.lane_spacing'"), std::string::npos) << e;
  EXPECT_NE(e.find("at most 0.769 m"), std::string::npos) << e;
  EXPECT_TRUE(parseWorld(replaced(wide, "lane_spacing: 0.8", "lane_spacing: 0.75"), "w.yaml").ok());
}

TEST(WorldFile, RefusesTextThatIsNotYaml) {
  const std::string e = errorOf("version: [1\n");
  EXPECT_NE(e.find("not valid YAML"), std::string::npos) << e;
}

TEST(WorldFile, RefusesAFileThatCannotBeOpenedNamingIt) {
  const auto world = loadWorldFile("/nonexistent/world.yaml");
  ASSERT_FALSE(world.ok());
  EXPECT_EQ(world.error().message, "/nonexistent/world.yaml: cannot open the world file");
}

TEST(WorldGeometry, GivesSignedDistancesToEachShape) {
  Obstacle circle;
  circle.center = {1.0, 1.0};
  circle.radius = 0.5;
  EXPECT_NEAR(signedDistance(circle, {2.0, 1.0}), 0.5, 1e-12);
  EXPECT_NEAR(signedDistance(circle, {1.0, 1.0}), -0.5, 1e-12);
  Obstacle box;
  box.shape = Obstacle::Shape::kBox;
  box.center = {0.0, 0.0};
  box.size = {2.0, 1.0};
  box.yaw = M_PI / 2;  // now 1 m along x, 2 m along y
  EXPECT_NEAR(signedDistance(box, {1.5, 0.0}), 1.0, 1e-12);
  EXPECT_NEAR(signedDistance(box, {0.0, 0.0}), -0.5, 1e-12);
}

}  // namespace
}  // namespace airground::mission

#include "airground/mission/world_file.h"

#include <string>

#include <sys/stat.h>

#include <gtest/gtest.h>

#include "process_temp_dir.h"

#include "airground/render/lens_distortion.h"
#include "airground/mission/error_budget.h"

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

TEST(WorldFile, ReadsTheDetectorRobustByDefault) {
  const auto robust = parseWorld(kMinimalWorld, "w.yaml");
  ASSERT_TRUE(robust.ok()) << robust.error().message;
  EXPECT_EQ(robust->mission.detector, "robust");
  const auto opencv = parseWorld(kMinimalWorld + "mission: {detector: opencv}\n", "w.yaml");
  ASSERT_TRUE(opencv.ok()) << opencv.error().message;
  EXPECT_EQ(opencv->mission.detector, "opencv");
  const auto apriltag = parseWorld(replaced(kMinimalWorld, "seed: 7\n", "seed: 7\nmarker_dictionary: DICT_APRILTAG_36h11\n") +
                                       "mission: {detector: apriltag}\n",
                                   "w.yaml");
  ASSERT_TRUE(apriltag.ok()) << apriltag.error().message;
  EXPECT_EQ(apriltag->mission.detector, "apriltag");
}

TEST(WorldFile, RefusesAnUnknownDetectorNamingTheFieldAndItsLine) {
  const std::string e = errorOf(kMinimalWorld + "mission: {detector: yolo}\n");
  EXPECT_NE(e.find("w.yaml:16: field 'mission.detector' 'yolo' is not a detector (expected robust, opencv, aruco2014 or apriltag)"),
            std::string::npos) << e;
}

TEST(WorldFile, RefusesTheAprilTagDetectorOnArUcoMarkers) {
  const std::string e = errorOf(kMinimalWorld + "mission: {detector: apriltag}\n");
  EXPECT_NE(e.find("field 'mission.detector' apriltag reads AprilTag families only, and the world's marker_dictionary is DICT_4X4_50"),
            std::string::npos) << e;
}

TEST(WorldFile, ReadsTheErrorSourcesOffByDefault) {
  const auto none = parseWorld(kMinimalWorld, "w.yaml");
  ASSERT_TRUE(none.ok()) << none.error().message;
  EXPECT_FALSE(none->error_sources.anyOn());
  const auto all = parseWorld(kMinimalWorld + R"(error_sources:
  intrinsics: {focal: 0.02, principal_point: 3}
  extrinsics: {rotation_deg: 1.5, translation: 0.004}
  time_offset: 0.08
  time_jitter: 0.01
  image_noise: 5
  jpeg_quality: 60
  print_scale: 0.01
  lighting: {gradient: 0.3, vignetting: 0.2}
  exposure: 0.02
  rolling_shutter: 0.016
  marker_tilt: 3
)", "w.yaml");
  ASSERT_TRUE(all.ok()) << all.error().message;
  const ErrorSources& e = all->error_sources;
  EXPECT_DOUBLE_EQ(e.intrinsics_focal, 0.02);
  EXPECT_DOUBLE_EQ(e.intrinsics_principal_point_px, 3.0);
  EXPECT_DOUBLE_EQ(e.extrinsics_rotation_deg, 1.5);
  EXPECT_DOUBLE_EQ(e.extrinsics_translation_m, 0.004);
  EXPECT_DOUBLE_EQ(e.time_offset_s, 0.08);
  EXPECT_DOUBLE_EQ(e.time_jitter_s, 0.01);
  EXPECT_EQ(e.image_noise, 5.0);
  EXPECT_EQ(e.jpeg_quality, 60);
  EXPECT_DOUBLE_EQ(e.print_scale, 0.01);
  EXPECT_DOUBLE_EQ(e.lighting_gradient, 0.3);
  EXPECT_DOUBLE_EQ(e.vignetting, 0.2);
  EXPECT_EQ(e.exposure_s, 0.02);
  EXPECT_DOUBLE_EQ(e.rolling_shutter_s, 0.016);
  EXPECT_DOUBLE_EQ(e.marker_tilt_deg, 3.0);
  EXPECT_TRUE(e.anyOn());
}

// Issue 17's bad inputs: a negative or non-finite size, an unknown source, a compression
// quality out of range — one line each, naming the field and its line.
TEST(WorldFile, RefusesANegativeErrorSizeNamingTheField) {
  const std::string e = errorOf(kMinimalWorld + "error_sources: {time_offset: -0.1}\n");
  EXPECT_NE(e.find("w.yaml:16: field 'error_sources.time_offset' must be in [0, 1], got '-0.1'"), std::string::npos) << e;
}

TEST(WorldFile, RefusesANonFiniteErrorSizeNamingTheField) {
  const std::string e = errorOf(kMinimalWorld + "error_sources:\n  intrinsics: {focal: .nan}\n");
  EXPECT_NE(e.find("field 'error_sources.intrinsics.focal'"), std::string::npos) << e;
}

TEST(WorldFile, RefusesARollingShutterOutOfRange) {
  for (const char* t : {"-0.01", ".inf", "0.2", "fast"}) {
    const std::string e = errorOf(kMinimalWorld + "error_sources: {rolling_shutter: " + t + "}\n");
    EXPECT_NE(e.find("w.yaml:16: field 'error_sources.rolling_shutter'"), std::string::npos) << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;  // one line
  }
}

TEST(WorldFile, RefusesAMarkerTiltOutOfRange) {
  for (const char* t : {"-1", ".nan", "45", "steep"}) {
    const std::string e = errorOf(kMinimalWorld + "error_sources: {marker_tilt: " + t + "}\n");
    EXPECT_NE(e.find("w.yaml:16: field 'error_sources.marker_tilt'"), std::string::npos) << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;  // one line
  }
}

TEST(WorldFile, RefusesACommandTimeOutShorterThanAPlannerPeriodOrOutOfRange) {
  for (const char* t : {"0.1", "0.05", "-1", ".inf", "61", "soon"}) {
    const std::string e = errorOf(kMinimalWorld + "mission: {planner_rate: 10, command_timeout: " + t + "}\n");
    EXPECT_NE(e.find("w.yaml:16: field 'mission.command_timeout'"), std::string::npos) << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
  auto world = parseWorld(kMinimalWorld + "mission: {planner_rate: 10, command_timeout: 0.25}\n", "w.yaml");
  ASSERT_TRUE(world.ok()) << world.error().message;
  EXPECT_EQ(world->mission.command_timeout, 0.25);
  EXPECT_EQ(parseWorld(kMinimalWorld, "w.yaml")->mission.command_timeout, 0.5);
  // Left out beside a slow planner: two of its periods, so the base never stops between two
  // commands (in-process runs stay as they were).
  auto slow = parseWorld(kMinimalWorld + "mission: {planner_rate: 1}\n", "w.yaml");
  ASSERT_TRUE(slow.ok()) << slow.error().message;
  EXPECT_EQ(slow->mission.command_timeout, 2.0);
}

TEST(WorldFile, ATiltedMarkerRestsOnItsLowestPointAndIsScoredAtItsCentre) {
  auto world = parseWorld(kMinimalWorld, "w.yaml");
  ASSERT_TRUE(world.ok()) << world.error().message;
  ASSERT_FALSE(world->markers.empty());
  const MarkerSpec& m = world->markers[0];
  const MarkerPlacement flat = markerPlacement(*world, 0);
  EXPECT_EQ(flat.centre, Eigen::Vector3d(m.position.x(), m.position.y(), 0.0));
  EXPECT_EQ(flat.tilt, 0.0);
  world->error_sources.marker_tilt_deg = 4.0;
  const MarkerPlacement tilted = markerPlacement(*world, 0);
  EXPECT_DOUBLE_EQ(tilted.tilt, 4.0 * M_PI / 180.0);
  EXPECT_EQ(tilted.centre.head<2>(), m.position);
  // Raised by sin(tilt)·h·(|cos a| + |sin a|): between sin(tilt)·h and √2 of it.
  const double h = 0.5 * m.size + m.margin;
  EXPECT_GE(tilted.centre.z(), std::sin(tilted.tilt) * h - 1e-12);
  EXPECT_LE(tilted.centre.z(), std::sqrt(2.0) * std::sin(tilted.tilt) * h + 1e-12);
  // The axis comes from the seed: the same world, the same axis; another seed, another.
  EXPECT_EQ(markerPlacement(*world, 0).tilt_axis, tilted.tilt_axis);
  world->seed += 1;
  EXPECT_NE(markerPlacement(*world, 0).tilt_axis, tilted.tilt_axis);
}

TEST(WorldFile, RefusesAnUnknownErrorSource) {
  const std::string e = errorOf(kMinimalWorld + "error_sources: {lens_flare: 1}\n");
  EXPECT_NE(e.find("'error_sources.lens_flare' is not a known field"), std::string::npos) << e;
}

TEST(WorldFile, RefusesAJpegQualityOutOfRange) {
  for (const char* q : {"0", "101", "high"}) {
    const std::string e = errorOf(kMinimalWorld + "error_sources: {jpeg_quality: " + q + "}\n");
    EXPECT_NE(e.find("field 'error_sources.jpeg_quality'"), std::string::npos) << e;
  }
}

TEST(WorldFile, ReadsThePaperHardwareWorldWithEverySourceOn) {
  const auto world = loadWorldFile(std::string(AIRGROUND_WORLDS_DIR) + "/paper_hardware.yaml");
  ASSERT_TRUE(world.ok()) << world.error().message;
  EXPECT_EQ(eachSourceAlone(world->error_sources).size(), 14u);  // every source on
  EXPECT_EQ(world->camera.width, 320);
  EXPECT_DOUBLE_EQ(world->camera.frame_rate, 15.0);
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
  EXPECT_DOUBLE_EQ(world->camera.kdu, render::fitInverseKdu(320, 320, 159.5, 119.5, 0.05, 320, 240));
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
  EXPECT_EQ(world.error().message, "/nonexistent/world.yaml: no such file");
}

// Issue 16: every rate, duration, count and size has a range that names the field and
// its line (F05-F09), before anything is allocated or scheduled.
TEST(WorldFile, RefusesRatesOutsideTheirRangesNamingTheRange) {
  const std::string lidar = errorOf(kMinimalWorld + "lidar: {rate: 1e-12}\n");  // F05: the scheduler's tick overflowed
  EXPECT_EQ(lidar, "w.yaml:16: field 'lidar.rate' must be in [0.1, 1000], got '1e-12'");
  const std::string dynamics = errorOf(kMinimalWorld + "mission: {dynamics_rate: 1e12}\n");  // F06
  EXPECT_NE(dynamics.find("field 'mission.dynamics_rate' must be in [500, 10000], got '1e12'"), std::string::npos) << dynamics;
  const std::string camera = errorOf(replaced(kMinimalWorld, "frame_rate: 15", "frame_rate: 1e9"));
  EXPECT_NE(camera.find("field 'camera.frame_rate' must be in [0.1, 240]"), std::string::npos) << camera;
  const std::string mocap = errorOf(kMinimalWorld + "motion_capture: {rate: 1e9}\n");
  EXPECT_NE(mocap.find("field 'motion_capture.rate' must be in [1, 1000]"), std::string::npos) << mocap;
}

TEST(WorldFile, RefusesATimeLimitOutsideItsRange) {  // F07: ended at t = 0
  const std::string e = errorOf(kMinimalWorld + "mission: {time_limit: 1e10}\n");
  EXPECT_NE(e.find("w.yaml:16: field 'mission.time_limit' must be in [1, 86400], got '1e10'"), std::string::npos) << e;
}

TEST(WorldFile, RefusesSizesThatWouldExhaustMemory) {  // F08a-e
  const std::string area = errorOf(replaced(kMinimalWorld, "max: [4, 3]", "max: [10000, 10000]"));
  EXPECT_NE(area.find("w.yaml:3: field 'area.max[0]' must be in [-1000, 1000], got '10000'"), std::string::npos) << area;
  const std::string marker = errorOf(replaced(kMinimalWorld, "size: 0.1}\n  - {id: 2", "size: 1e-6}\n  - {id: 2"));
  EXPECT_NE(marker.find("field 'markers[0].size' must be in [0.01, 1], got '1e-6'"), std::string::npos) << marker;
  const std::string width = errorOf(replaced(kMinimalWorld, "width: 320", "width: 2000000000"));
  EXPECT_NE(width.find("w.yaml:12: field 'camera.width' must be an integer in [16, 4096], got '2000000000'"), std::string::npos) << width;
  const std::string rays = errorOf(kMinimalWorld + "lidar: {rays: 1000000000}\n");
  EXPECT_NE(rays.find("field 'lidar.rays' must be an integer in [3, 100000]"), std::string::npos) << rays;
}

TEST(WorldFile, RefusesAWorldWhoseTwinNeedsMoreThanTheMemoryLimit) {
  // 100 m x 100 m inside the coordinate range: a floor texture of ~1.6e9 texels.
  std::string big = replaced(kMinimalWorld, "max: [4, 3]", "max: [100, 100]");
  const std::string e = errorOf(big);
  EXPECT_NE(e.find("w.yaml: field 'area': the twin would need about"), std::string::npos) << e;
  EXPECT_NE(e.find("more than the limit of 2 GiB"), std::string::npos) << e;
  const auto world = parseWorld(kMinimalWorld, "w.yaml");
  ASSERT_TRUE(world.ok());
  EXPECT_LT(estimatedWorldMemory(*world), kMaxWorldMemoryBytes / 10);
}

TEST(WorldFile, RefusesAVeryLongNameQuotingNoneOfIt) {  // F09: a 1 MB name took > 120 s
  const std::string e = errorOf(replaced(kMinimalWorld, "{name: ugv0,", "{name: " + std::string(1000000, 'n') + ","));
  EXPECT_EQ(e, "w.yaml:9: field 'ugvs[0].name' must be at most 64 characters, got 1000000");
}

TEST(WorldFile, RefusesADuplicatedKeyNamingBothLines) {  // F21: the second silently won
  const std::string e = errorOf(kMinimalWorld + "seed: 8\n");
  EXPECT_EQ(e, "w.yaml:16: field 'seed' is given twice (first on line 2)");
  const std::string nested = errorOf(replaced(kMinimalWorld, "  frame_rate: 15\n", "  frame_rate: 15\n  frame_rate: 30\n"));
  EXPECT_EQ(nested, "w.yaml:16: field 'camera.frame_rate' is given twice (first on line 15)");
}

TEST(WorldFile, QuotesAMultiLineValueOnOneLine) {  // F22
  const std::string e = errorOf(replaced(kMinimalWorld, "{type: rectangle,", "{type: \"line one\\nline two\",") );
  EXPECT_NE(e.find("got 'line one\\nline two'"), std::string::npos) << e;
}

TEST(WorldFile, RefusesASecondDocument) {
  const std::string e = errorOf(kMinimalWorld + "---\nseed: 9\n");
  EXPECT_EQ(e, "w.yaml:17: a second YAML document (after '---'); a file holds one");
}

TEST(WorldFile, RefusesAUavStartingBelowTheFloor) {
  const std::string e = errorOf(replaced(kMinimalWorld, "start: [0.5, 2.5, 0.0, 0.0]", "start: [0.5, 2.5, -5.0, 0.0]"));
  EXPECT_EQ(e, "w.yaml:7: field 'uav.start[2]' must be in [0, 100], got '-5.0'");
}

TEST(WorldFile, ReportsAKeyWithoutAValueAtItsOwnLine) {
  const std::string e = errorOf(replaced(kMinimalWorld, "camera:\n  width: 320\n  height: 240\n  intrinsics: {px: 320, py: 320, u0: 159.5, v0: 119.5}\n  frame_rate: 15\n", "camera:\nmotion_capture: {rate: 100}\n"));
  EXPECT_EQ(e, "w.yaml:11: field 'camera' must be a map, got nothing");
}

TEST(WorldFile, RefusesAMarkerIdBeyondAnyDictionaryWithoutWrapping) {
  const std::string e = errorOf(replaced(kMinimalWorld, "{id: 2,", "{id: 4294967298,"));
  EXPECT_NE(e.find("field 'markers[1].id' must be an integer in [0, 1023], got '4294967298'"), std::string::npos) << e;
}

TEST(WorldFile, RefusesAFifoOrDeviceInsteadOfReadingForEver) {  // F10
  const std::string fifo = (airground::test::processTempDir() / "world.fifo").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const auto from_fifo = loadWorldFile(fifo);
  ASSERT_FALSE(from_fifo.ok());
  EXPECT_EQ(from_fifo.error().message, fifo + ": is not a regular file (a fifo, device or socket)");
  const auto from_device = loadWorldFile("/dev/zero");
  ASSERT_FALSE(from_device.ok());
  EXPECT_EQ(from_device.error().message, "/dev/zero: is not a regular file (a fifo, device or socket)");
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

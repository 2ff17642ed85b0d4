// The world file's `calibration` section: the UAV's vision believes the camera and
// extrinsics files that `airground calib` writes, while the twin renders the true camera.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "airground/calib/extrinsics_file.h"
#include "airground/mission/camera_marker_locator.h"
#include "airground/mission/twin_camera.h"
#include "airground/mission/visp_conversions.h"
#include "airground/mission/world_file.h"
#include "airground/perception/camera_file.h"

#include "process_temp_dir.h"

namespace airground::mission {
namespace {

/// A fresh folder for this test's files.
std::filesystem::path freshFolder() {
  return airground::test::uniqueTempDir(::testing::UnitTest::GetInstance()->current_test_info()->name());
}

std::string defaultWorldText() {
  std::ifstream in(std::string(AIRGROUND_WORLDS_DIR) + "/default.yaml");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The camera file `airground calib intrinsics --model visp` writes, of the world's true
/// camera with its focal lengths scaled by focal_scale.
void writeCameraFile(const std::filesystem::path& path, const World& world, double focal_scale = 1.0) {
  perception::CameraModel model;
  const CameraSpec& c = world.camera;
  model.intrinsics.initPersProjWithDistortion(focal_scale * c.px, focal_scale * c.py, c.u0, c.v0, c.kud, c.kdu);
  model.width = static_cast<unsigned>(c.width);
  model.height = static_cast<unsigned>(c.height);
  ASSERT_TRUE(perception::writeVispCameraXml(path.string(), model).ok());
}

/// The extrinsics file `airground calib extrinsics` writes, of the world's true BTC.
void writeExtrinsicsFile(const std::filesystem::path& path, const World& world) {
  calib::CameraExtrinsics extrinsics;
  extrinsics.bTc = toVisp(world.camera.body_T_camera);
  ASSERT_TRUE(calib::writeExtrinsicsFile(path.string(), extrinsics).ok());
}

/// The default world with a calibration section, written into dir and read back.
World calibratedWorld(const std::filesystem::path& dir) {
  const std::filesystem::path path = dir / "world.yaml";
  std::ofstream(path) << defaultWorldText() << "\ncalibration: {camera: camera.xml, extrinsics: extrinsics.yaml}\n";
  auto world = loadWorldFile(path.string());
  EXPECT_TRUE(world.ok()) << world.error().message;
  return world.ok() ? *world : World{};
}

/// The default world as given inline, and the same world reading calibration files of its
/// camera (focal length times focal_scale) and of its true BTC, written into a fresh folder.
struct InlineAndCalibrated {
  World inline_world, calibrated;
};
InlineAndCalibrated defaultWorldWithCalibrationFiles(double focal_scale = 1.0) {
  const auto dir = freshFolder();
  InlineAndCalibrated worlds;
  worlds.inline_world = loadWorldFile(std::string(AIRGROUND_WORLDS_DIR) + "/default.yaml").value();
  writeCameraFile(dir / "camera.xml", worlds.inline_world, focal_scale);
  writeExtrinsicsFile(dir / "extrinsics.yaml", worlds.inline_world);
  worlds.calibrated = calibratedWorld(dir);
  return worlds;
}

/// Every marker of the world located from one hover pose beside it, with the twin's true
/// camera rendering and `locator_world`'s believed camera estimating.
std::vector<Eigen::Vector3d> locateEveryMarker(const World& truth, const World& locator_world) {
  auto twin = makeTwinCamera(truth);
  EXPECT_TRUE(twin.ok());
  auto locator = CameraMarkerLocator::create(locator_world);
  EXPECT_TRUE(locator.ok()) << locator.error().message;
  std::vector<Eigen::Vector3d> positions;
  for (const MarkerSpec& marker : truth.markers) {
    Eigen::Isometry3d i_T_b = Eigen::Isometry3d::Identity();
    i_T_b.translation() << marker.position + Eigen::Vector2d(0.1, -0.05), truth.uav.coverage_altitude;
    CameraFrame frame;
    twin->renderer(i_T_b * truth.camera.body_T_camera, Eigen::Vector3d::Zero(), 0, frame);
    const auto located = (*locator)->locate(frame, i_T_b);
    const auto it = std::find_if(located.begin(), located.end(), [&](const LocatedMarker& m) { return m.id == marker.id; });
    EXPECT_NE(it, located.end()) << "marker " << marker.id;
    positions.push_back(it == located.end() ? Eigen::Vector3d::Constant(1e9) : it->position);
  }
  return positions;
}

double meanError(const World& world, const std::vector<Eigen::Vector3d>& positions) {
  double sum = 0.0;
  for (std::size_t i = 0; i < positions.size(); ++i)
    sum += (positions[i] - Eigen::Vector3d(world.markers[i].position.x(), world.markers[i].position.y(), 0.0)).norm();
  return sum / static_cast<double>(positions.size());
}

TEST(WorldCalibration, ReadsTheCalibrationFilesRelativeToTheWorldFile) {
  const auto [inline_world, world] = defaultWorldWithCalibrationFiles();
  ASSERT_TRUE(world.calibration.has_value());
  EXPECT_EQ(world.calibration->camera_file, "camera.xml");
  ASSERT_TRUE(world.calibration->camera.has_value());
  EXPECT_EQ(world.calibration->camera->intrinsics.get_px(), inline_world.camera.px);
  ASSERT_TRUE(world.calibration->body_T_camera.has_value());
  EXPECT_TRUE(world.calibration->body_T_camera->isApprox(inline_world.camera.body_T_camera, 1e-15));
}

TEST(WorldCalibration, CalibrationFilesOfTheTrueCameraGiveTheInlineCamerasEstimates) {
  const auto [inline_world, world] = defaultWorldWithCalibrationFiles();
  const auto expected = locateEveryMarker(inline_world, inline_world);
  const auto calibrated = locateEveryMarker(world, world);
  ASSERT_EQ(calibrated.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i)
    EXPECT_LT((calibrated[i] - expected[i]).norm(), 1e-9) << "marker " << world.markers[i].id;
}

// A focal length 1% too long puts every marker 1% too far along its ray: below the floor
// and further from the truth than with the true camera.
TEST(WorldCalibration, ACameraFileWithAOnePercentFocalErrorGivesLargerEstimateErrors) {
  const auto [inline_world, world] = defaultWorldWithCalibrationFiles(1.01);
  const auto exact = locateEveryMarker(inline_world, inline_world);
  const auto miscalibrated = locateEveryMarker(world, world);
  ASSERT_EQ(miscalibrated.size(), exact.size());
  for (std::size_t i = 0; i < exact.size(); ++i)
    EXPECT_LT(miscalibrated[i].z(), exact[i].z()) << "marker " << world.markers[i].id;
  const double exact_error = meanError(inline_world, exact), miscalibrated_error = meanError(world, miscalibrated);
  std::printf("mean marker error: true camera %.2f mm, 1%% focal error %.2f mm\n", 1000 * exact_error,
              1000 * miscalibrated_error);
  EXPECT_GT(miscalibrated_error, exact_error);
}

// The smallest valid world (as world_file_test.cpp's) with a calibration section.
std::string minimalWorldWith(const std::string& calibration) {
  return R"(version: 1
seed: 7
area: {type: rectangle, min: [0, 0], max: [4, 3]}
markers:
  - {id: 1, position: [1.0, 1.0], size: 0.1}
uav: {start: [0.5, 2.5, 0.0, 0.0]}
ugvs:
  - {name: ugv0, start: [0.5, 0.5, 0.0]}
camera:
  width: 320
  height: 240
  intrinsics: {px: 320, py: 320, u0: 159.5, v0: 119.5}
  frame_rate: 15
calibration: )" + calibration + "\n";
}

/// The error of a world that must be refused: one line naming the world file.
std::string errorOf(const std::filesystem::path& world_path, const std::string& text) {
  const auto world = parseWorld(text, world_path.string());
  EXPECT_FALSE(world.ok());
  if (world.ok()) return "";
  const std::string& message = world.error().message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  EXPECT_EQ(message.rfind(world_path.string(), 0), 0u) << message;
  return message;
}

TEST(WorldCalibration, RefusesAMissingCalibrationFileNamingTheFieldAndTheFile) {
  const auto dir = freshFolder();
  const std::string message = errorOf(dir / "w.yaml", minimalWorldWith("{camera: absent.xml}"));
  EXPECT_NE(message.find("field 'calibration.camera'"), std::string::npos) << message;
  EXPECT_NE(message.find((dir / "absent.xml").string()), std::string::npos) << message;
}

TEST(WorldCalibration, RefusesAMalformedExtrinsicsFileNamingTheFieldAndTheFile) {
  const auto dir = freshFolder();
  std::ofstream(dir / "extrinsics.yaml") << "format: airground-extrinsics\nversion: 1\nBTC: {matrix: [1, 0, 0]}\n";
  const std::string message = errorOf(dir / "w.yaml", minimalWorldWith("{extrinsics: extrinsics.yaml}"));
  EXPECT_NE(message.find("field 'calibration.extrinsics'"), std::string::npos) << message;
  EXPECT_NE(message.find((dir / "extrinsics.yaml").string()), std::string::npos) << message;
  EXPECT_NE(message.find("BTC.matrix"), std::string::npos) << message;
}

TEST(WorldCalibration, RefusesAMalformedCameraFileNamingTheFieldAndTheFile) {
  const auto dir = freshFolder();
  std::ofstream(dir / "camera.xml") << "<?xml version=\"1.0\"?>\n<root><camera><name>c</name></camera></root>\n";
  const std::string message = errorOf(dir / "w.yaml", minimalWorldWith("{camera: camera.xml}"));
  EXPECT_NE(message.find("field 'calibration.camera'"), std::string::npos) << message;
  EXPECT_NE(message.find((dir / "camera.xml").string()), std::string::npos) << message;
}

TEST(WorldCalibration, RefusesACameraFileForAnotherImageSize) {
  const auto dir = freshFolder();
  World small = parseWorld(minimalWorldWith("{}").substr(0, minimalWorldWith("{}").find("calibration:")), "w.yaml").value();
  small.camera.width = 640;
  small.camera.height = 480;
  writeCameraFile(dir / "camera.xml", small);
  const std::string message = errorOf(dir / "w.yaml", minimalWorldWith("{camera: camera.xml}"));
  EXPECT_NE(message.find("field 'calibration.camera'"), std::string::npos) << message;
}

TEST(WorldCalibration, RefusesAnEmptyCalibrationSection) {
  const auto dir = freshFolder();
  const std::string message = errorOf(dir / "w.yaml", minimalWorldWith("{}"));
  EXPECT_NE(message.find("field 'calibration'"), std::string::npos) << message;
}

}  // namespace
}  // namespace airground::mission

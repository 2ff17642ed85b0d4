// The `airground calib` commands on synthetic data and on bad input, run in process.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>
#include <opencv2/core/persistence.hpp>
#include <opencv2/imgcodecs.hpp>

#include <visp3/core/vpXmlParserCamera.h>

#include "process_temp_dir.h"
#include "airground/calib/extrinsics_file.h"
#include "airground/perception/camera_file.h"
#include "calib_cli.h"
#include "perception_commands.h"
#include "calib_commands.h"

namespace airground::calib {
namespace {

namespace fs = std::filesystem;

/// Runs `airground <args...>` and returns its exit status (CLI parse errors count as 2).
int run(std::vector<std::string> args) {
  CLI::App app;
  CLI::App* bench = app.add_subcommand("bench");
  int exit_code = 0;
  addCalibCommands(app, *bench, exit_code);
  std::reverse(args.begin(), args.end());  // CLI11 takes the arguments reversed
  try {
    app.parse(args);
  } catch (const CLI::ParseError&) {
    return 2;
  }
  return exit_code;
}

/// run(), with what the command printed on stderr.
int runCapturingStderr(std::vector<std::string> args, std::string& stderr_text) {
  ::testing::internal::CaptureStderr();
  const int status = run(std::move(args));
  stderr_text = ::testing::internal::GetCapturedStderr();
  return status;
}

fs::path scratch(const std::string& name) {
  const fs::path dir = airground::test::processTempDir() / "airground_calib_commands" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

/// Four synthetic chessboard views (written once) and their file names.
const std::vector<std::string>& views() {
  static const std::vector<std::string> files = [] {
    const fs::path dir = scratch("views");
    EXPECT_EQ(run({"calib", "synth", "intrinsics", "--out", dir.string(), "--views", "4", "--seed", "5"}), 0);
    std::vector<std::string> names;
    for (int i = 0; i < 4; ++i) names.push_back((dir / ("view_0" + std::to_string(i) + ".png")).string());
    return names;
  }();
  return files;
}

std::vector<std::string> intrinsicsArgs(const std::vector<std::string>& images, const fs::path& out) {
  std::vector<std::string> args{"calib", "intrinsics"};
  args.insert(args.end(), images.begin(), images.end());
  for (const char* a : {"--pattern", "chessboard", "--cols", "22", "--rows", "17", "--square", "0.011", "--model", "opencv"}) {
    args.emplace_back(a);
  }
  args.insert(args.end(), {"--yaml", (out / "camera.yaml").string(), "--report", (out / "report.json").string()});
  return args;
}

TEST(CalibIntrinsicsCommand, ListsAnImageWithoutThePatternWithItsReasonAndSkipsIt) {
  const fs::path out = scratch("not_found");
  const std::string blank = (out / "blank.png").string();
  cv::imwrite(blank, cv::Mat(480, 640, CV_8UC1, cv::Scalar(128)));
  std::vector<std::string> images = views();
  images.push_back(blank);
  ASSERT_EQ(run(intrinsicsArgs(images, out)), 0);
  std::ifstream report(out / "report.json");
  const std::string text((std::istreambuf_iterator<char>(report)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("no chessboard of 22x17 inner corners found"), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "camera.yaml"));
}

TEST(CalibIntrinsicsCommand, FewerViewsThanNeededExitsNonZeroAndWritesNothing) {
  const fs::path out = scratch("too_few");
  const std::vector<std::string> two(views().begin(), views().begin() + 2);
  EXPECT_NE(run(intrinsicsArgs(two, out)), 0);
  EXPECT_FALSE(fs::exists(out / "camera.yaml"));
}

TEST(CalibIntrinsicsCommand, MissingImageIsNamedAndExitsNonZero) {
  const fs::path out = scratch("missing");
  std::vector<std::string> images = views();
  images.push_back((out / "no_such_image.png").string());
  std::string err;
  EXPECT_NE(runCapturingStderr(intrinsicsArgs(images, out), err), 0);
  EXPECT_NE(err.find((out / "no_such_image.png").string()), std::string::npos) << err;
}

TEST(CalibIntrinsicsCommand, AnnotateFolderThatCannotBeCreatedExitsNonZero) {
  const fs::path out = scratch("bad_annotate");
  std::ofstream(out / "a_file") << "not a folder";
  std::vector<std::string> args = intrinsicsArgs(views(), out);
  args.insert(args.end(), {"--annotate", (out / "a_file" / "annotated").string()});
  EXPECT_NE(run(args), 0);
  EXPECT_FALSE(fs::exists(out / "camera.yaml"));
}

/// run(), with what the command printed on stdout and stderr.
int runCapturingBoth(std::vector<std::string> args, std::string& stdout_text, std::string& stderr_text) {
  ::testing::internal::CaptureStdout();
  const int status = runCapturingStderr(std::move(args), stderr_text);
  stdout_text = ::testing::internal::GetCapturedStdout();
  return status;
}

// Each file the calibration would be written to is checked before any view is detected: a
// path in a folder that does not exist is one line naming it, and nothing is calibrated.
TEST(CalibIntrinsicsCommand, OutputThatCannotBeWrittenIsRefusedBeforeCalibrating) {
  const fs::path out = scratch("unwritable_output");
  const std::string missing = (out / "no_such_folder").string();
  for (const std::string option : {"--yaml", "--report"}) {
    std::vector<std::string> args = intrinsicsArgs(views(), out);
    const auto at = std::find(args.begin(), args.end(), option);
    ASSERT_NE(at, args.end());
    *(at + 1) = missing + "/file";
    std::string printed, err;
    EXPECT_EQ(runCapturingBoth(args, printed, err), 2) << option;
    EXPECT_NE(err.find(missing + "/file: cannot write: folder '" + missing + "' does not exist"), std::string::npos) << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    EXPECT_EQ(printed, "") << option;  // no view detected, nothing solved
    EXPECT_FALSE(fs::exists(out / "camera.yaml"));
  }
}

// calib extrinsics: a --truth that does not read, or an -o or --report that cannot be
// written, is refused before the solve (nothing printed on stdout) and writes nothing.
TEST(CalibExtrinsicsCommand, TruthOrOutputThatCannotBeUsedIsRefusedBeforeSolving) {
  const fs::path out = scratch("extrinsics_refused_first");
  ASSERT_EQ(run({"calib", "synth", "extrinsics", "--out", out.string(), "--pairs", "6", "--seed", "3"}), 0);
  const std::string pairs = (out / "pairs.yaml").string(), written = (out / "extrinsics.yaml").string();
  const std::string missing = (out / "no_such_folder" / "file.yaml").string();
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"-o", written, "--truth", (out / "no_such_truth.yaml").string()}, "--truth: " + (out / "no_such_truth.yaml").string()},
      {{"-o", missing}, missing + ": cannot write"},
      {{"-o", written, "--report", missing}, missing + ": cannot write"}};
  for (const auto& [extra, expected] : cases) {
    std::vector<std::string> args{"calib", "extrinsics", "--pairs", pairs};
    args.insert(args.end(), extra.begin(), extra.end());
    std::string printed, err;
    EXPECT_EQ(runCapturingBoth(args, printed, err), 2) << expected;
    EXPECT_NE(err.find(expected), std::string::npos) << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    EXPECT_EQ(printed.find("RMS residual"), std::string::npos) << printed;
    EXPECT_FALSE(fs::exists(written));
  }
}

TEST(CalibExtrinsicsCommand, ImagePairWithoutTheTargetIsSkippedWithItsReason) {
  const fs::path out = scratch("extrinsics_skipped");
  ASSERT_EQ(run({"calib", "synth", "extrinsics", "--out", out.string(), "--pairs", "6", "--seed", "4", "--images",
                 "--cols", "9", "--rows", "6", "--square", "0.03"}), 0);
  cv::imwrite((out / "images" / "pair_02.png").string(), cv::Mat(480, 640, CV_8UC1, cv::Scalar(128)));
  ASSERT_EQ(run({"calib", "extrinsics", "--pairs", (out / "pairs.yaml").string(), "-o", (out / "extrinsics.yaml").string(),
                 "--report", (out / "report.json").string()}), 0);
  std::ifstream report(out / "report.json");
  const std::string text((std::istreambuf_iterator<char>(report)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("pair 2: "), std::string::npos) << text;
  EXPECT_NE(text.find("no chessboard of 9x6 inner corners found"), std::string::npos) << text;
}

TEST(CalibIntrinsicsCommand, UnknownPatternExitsNonZero) {
  const fs::path out = scratch("bad_pattern");
  std::vector<std::string> args = intrinsicsArgs(views(), out);
  *std::find(args.begin(), args.end(), "chessboard") = "hexagons";
  EXPECT_NE(run(args), 0);
}

TEST(CalibIntrinsicsCommand, WritesCameraFilesThatVispAndOpenCvRead) {
  const fs::path out = scratch("round_trip");
  std::vector<std::string> args = intrinsicsArgs(views(), out);
  *std::find(args.begin(), args.end(), "opencv") = "both";
  args.insert(args.end(), {"-o", (out / "camera.xml").string()});
  ASSERT_EQ(run(args), 0);
  // ViSP XML, read back through vpXmlParserCamera.
  vpXmlParserCamera parser;
  vpCameraParameters cam;
  ASSERT_EQ(parser.parse(cam, (out / "camera.xml").string(), "camera", vpCameraParameters::perspectiveProjWithDistortion),
            vpXmlParserCamera::SEQUENCE_OK);
  EXPECT_EQ(parser.getWidth(), 640u);
  EXPECT_NEAR(cam.get_px(), 600.0, 6.0);
  // OpenCV YAML, read back through cv::FileStorage.
  cv::FileStorage first((out / "camera.yaml").string(), cv::FileStorage::READ);
  cv::Mat K, D;
  first["camera_matrix"] >> K;
  first["distortion_coefficients"] >> D;
  EXPECT_NEAR(K.at<double>(0, 0), 600.0, 6.0);
  EXPECT_EQ(D.total(), 5u);
}

TEST(CalibIntrinsicsCommand, OpenCvYamlHoldsTheGlobalRmsAsAvgReprojectionError) {
  const fs::path out = scratch("avg_reprojection_error");
  ASSERT_EQ(run(intrinsicsArgs(views(), out)), 0);
  std::ifstream report_file(out / "report.json");
  const nlohmann::json report = nlohmann::json::parse(report_file);
  cv::FileStorage yaml((out / "camera.yaml").string(), cv::FileStorage::READ);
  ASSERT_FALSE(yaml["avg_reprojection_error"].empty());
  EXPECT_EQ(static_cast<double>(yaml["avg_reprojection_error"]), report["calibrations"][0]["rms_px"].get<double>());
  // And the camera readers (detect --camera, the mission) still read the file.
  const auto camera = perception::readCameraFile((out / "camera.yaml").string());
  ASSERT_TRUE(camera.ok()) << camera.error().message;
  EXPECT_NEAR(camera->intrinsics.get_px(), 600.0, 6.0);
}

TEST(CameraFiles, OpenCvYamlRoundTripsBitForBit) {
  const fs::path out = scratch("camera_yaml");
  PinholeCamera camera;
  camera.K = cv::Matx33d(601.123456789012345, 0, 322.987654321098765, 0, 596.1111111111111, 238.2222222222222, 0, 0, 1);
  camera.distortion = {-0.1234567890123456, 0.0123456789012345, 1.1e-5, -2.2e-5, 0.3333333333333333};
  camera.image_size = {640, 480};
  ASSERT_TRUE(writeOpenCvCamera((out / "c.yaml").string(), camera).ok());
  const auto read = readCamera((out / "c.yaml").string());
  ASSERT_TRUE(read.ok()) << read.error().message;
  for (int i = 0; i < 9; ++i) EXPECT_EQ(read->K.val[i], camera.K.val[i]) << i;
  for (int i = 0; i < 5; ++i) EXPECT_EQ(read->distortion[i], camera.distortion[i]) << i;
  EXPECT_EQ(read->image_size, camera.image_size);
}

TEST(CameraFiles, VispXmlRoundTripsBitForBit) {
  const fs::path out = scratch("camera_xml");
  const vpCameraParameters cam(601.123456789012345, 596.1111111111111, 322.987654321098765, 238.2222222222222,
                               -0.1234567890123456, 0.1287654321098765);
  ASSERT_TRUE(writeVispCamera((out / "c.xml").string(), cam, {640, 480}, "camera").ok());
  // Read the way `airground detect --camera` and the mission read it.
  const auto model = perception::readCameraFile((out / "c.xml").string());
  ASSERT_TRUE(model.ok()) << model.error().message;
  const vpCameraParameters& read = model->intrinsics;
  EXPECT_EQ(model->width, 640u);
  EXPECT_EQ(read.get_px(), cam.get_px());
  EXPECT_EQ(read.get_py(), cam.get_py());
  EXPECT_EQ(read.get_u0(), cam.get_u0());
  EXPECT_EQ(read.get_v0(), cam.get_v0());
  EXPECT_EQ(read.get_kud(), cam.get_kud());
  EXPECT_EQ(read.get_kdu(), cam.get_kdu());
}

/// Runs `airground detect <args...>` (perception's command) and returns its exit status.
int runDetect(std::vector<std::string> args) {
  CLI::App app;
  CLI::App* bench = app.add_subcommand("bench");
  int exit_code = 0;
  perception::addPerceptionCommands(app, *bench, exit_code);
  std::reverse(args.begin(), args.end());
  try {
    app.parse(args);
  } catch (const CLI::ParseError&) {
    return 2;
  }
  return exit_code;
}

TEST(CalibIntrinsicsCommand, CameraFilesWrittenAreReadByDetect) {
  const fs::path out = scratch("detect");
  std::vector<std::string> args = intrinsicsArgs(views(), out);
  *std::find(args.begin(), args.end(), "opencv") = "both";
  args.insert(args.end(), {"-o", (out / "camera.xml").string()});
  ASSERT_EQ(run(args), 0);
  for (const char* file : {"camera.xml", "camera.yaml"}) {
    EXPECT_EQ(runDetect({"detect", views()[0], "--camera", (out / file).string(), "--marker-size", "0.1",
                         "--altitude", "0.5"}), 0) << file;
  }
  EXPECT_NE(runDetect({"detect", views()[0], "--camera", (out / "absent.xml").string(), "--marker-size", "0.1",
                       "--altitude", "0.5"}), 0);
}

TEST(CalibExtrinsicsCommand, RecoversTheSyntheticTruthAndWritesIt) {
  const fs::path out = scratch("extrinsics");
  ASSERT_EQ(run({"calib", "synth", "extrinsics", "--out", out.string(), "--pairs", "10", "--seed", "3"}), 0);
  ASSERT_EQ(run({"calib", "extrinsics", "--pairs", (out / "pairs.yaml").string(), "-o", (out / "extrinsics.yaml").string()}), 0);
  const auto estimate = readExtrinsicsFile((out / "extrinsics.yaml").string());
  const auto truth = readExtrinsicsFile((out / "extrinsics_truth.yaml").string());
  ASSERT_TRUE(estimate.ok() && truth.ok());
  const vpTranslationVector d = estimate->bTc.getTranslationVector() - truth->bTc.getTranslationVector();
  EXPECT_LT(d.frobeniusNorm(), 1e-4);
}

TEST(CalibExtrinsicsCommand, EstimatesTargetPosesFromImagePairs) {
  const fs::path out = scratch("extrinsics_images");
  ASSERT_EQ(run({"calib", "synth", "extrinsics", "--out", out.string(), "--pairs", "6", "--seed", "4", "--images",
                 "--cols", "9", "--rows", "6", "--square", "0.05"}), 0);
  ASSERT_EQ(run({"calib", "extrinsics", "--pairs", (out / "pairs.yaml").string(), "-o", (out / "extrinsics.yaml").string()}), 0);
  const auto estimate = readExtrinsicsFile((out / "extrinsics.yaml").string());
  const auto truth = readExtrinsicsFile((out / "extrinsics_truth.yaml").string());
  ASSERT_TRUE(estimate.ok() && truth.ok());
  const vpTranslationVector d = estimate->bTc.getTranslationVector() - truth->bTc.getTranslationVector();
  EXPECT_LT(d.frobeniusNorm(), 0.005);
}

TEST(CalibExtrinsicsCommand, DegenerateMotionExitsNonZeroWithoutWriting) {
  const fs::path out = scratch("degenerate");
  ASSERT_EQ(run({"calib", "synth", "extrinsics", "--out", out.string(), "--motion", "translation"}), 0);
  EXPECT_NE(run({"calib", "extrinsics", "--pairs", (out / "pairs.yaml").string(), "-o", (out / "extrinsics.yaml").string()}), 0);
  EXPECT_FALSE(fs::exists(out / "extrinsics.yaml"));
}

TEST(CalibExtrinsicsCommand, MalformedPoseFileIsOneLineNamingFileAndFieldAndWritesNothing) {
  const fs::path out = scratch("malformed");
  std::ofstream(out / "pairs.yaml") << "format: airground-pose-pairs\nversion: 1\npairs:\n  - ITB: {translation_m: [0, 0]}\n";
  std::string err;
  EXPECT_NE(runCapturingStderr({"calib", "extrinsics", "--pairs", (out / "pairs.yaml").string(), "-o", (out / "e.yaml").string()}, err), 0);
  EXPECT_NE(err.find((out / "pairs.yaml").string()), std::string::npos) << err;
  EXPECT_NE(err.find("translation_m"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_FALSE(fs::exists(out / "e.yaml"));
}

TEST(CalibExtrinsicsCommand, MissingPoseFileIsOneLineNamingIt) {
  std::string err;
  EXPECT_NE(runCapturingStderr({"calib", "extrinsics", "--pairs", "/nonexistent/pairs.yaml", "-o",
                                (airground::test::processTempDir() / "e.yaml").string()}, err), 0);
  EXPECT_NE(err.find("/nonexistent/pairs.yaml"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
}

/// One out-of-range numeric option of `calib synth` and the option the error must name.
struct BadSynthOption {
  std::vector<std::string> args;  ///< after `calib synth`, before --out
  std::string option;
};

/// The arguments, as a user would type them (gtest prints the parameter with the test).
void PrintTo(const BadSynthOption& option, std::ostream* os) {
  *os << "calib synth";
  for (const std::string& arg : option.args) *os << ' ' << arg;
}

class CalibSynthCommandBadNumber : public ::testing::TestWithParam<BadSynthOption> {};

TEST_P(CalibSynthCommandBadNumber, ExitsTwoWithOneLineNamingTheOptionAndWritesNothing) {
  const fs::path out = scratch("bad_number");
  std::vector<std::string> args{"calib", "synth"};
  args.insert(args.end(), GetParam().args.begin(), GetParam().args.end());
  args.insert(args.end(), {"--out", (out / "set").string()});
  std::string err;
  EXPECT_EQ(runCapturingStderr(args, err), 2);
  EXPECT_EQ(err.rfind("calib synth: " + GetParam().option, 0), 0u) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_FALSE(fs::exists(out / "set" / "view_00.png"));
  EXPECT_FALSE(fs::exists(out / "set" / "pairs.yaml"));
}

INSTANTIATE_TEST_SUITE_P(
    EveryNumericOption, CalibSynthCommandBadNumber,
    ::testing::Values(BadSynthOption{{"intrinsics", "--views", "0"}, "--views"},
                      BadSynthOption{{"intrinsics", "--views", "-2"}, "--views"},
                      BadSynthOption{{"intrinsics", "--corner-noise", "-1"}, "--corner-noise"},
                      BadSynthOption{{"intrinsics", "--corner-noise", "nan"}, "--corner-noise"},
                      BadSynthOption{{"intrinsics", "--pixel-noise", "-1"}, "--pixel-noise"},
                      BadSynthOption{{"intrinsics", "--blur", "-0.5"}, "--blur"},
                      BadSynthOption{{"intrinsics", "--square", "-0.01"}, "--square"},
                      BadSynthOption{{"intrinsics", "--cols", "1"}, "--cols"},
                      BadSynthOption{{"extrinsics", "--pairs", "0"}, "--pairs"},
                      BadSynthOption{{"extrinsics", "--translation-noise", "-0.001"}, "--translation-noise"},
                      BadSynthOption{{"extrinsics", "--rotation-noise", "-0.1"}, "--rotation-noise"},
                      BadSynthOption{{"extrinsics", "--pixel-noise", "-3"}, "--pixel-noise"},
                      BadSynthOption{{"extrinsics", "--blur", "inf"}, "--blur"}));

class CalibSynthExtrinsicsImages : public ::testing::TestWithParam<int> {};

TEST_P(CalibSynthExtrinsicsImages, EveryPairImageShowsTheTargetWithTheDefaults) {
  // The documented command: default board, 10 pairs; every pair frames the whole board.
  const fs::path out = scratch("extrinsics_images_seed" + std::to_string(GetParam()));
  ASSERT_EQ(run({"calib", "synth", "extrinsics", "--out", out.string(), "--images", "--seed", std::to_string(GetParam())}),
            0);
  ASSERT_EQ(run({"calib", "extrinsics", "--pairs", (out / "pairs.yaml").string(), "-o", (out / "extrinsics.yaml").string(),
                 "--report", (out / "report.json").string()}), 0);
  std::ifstream report_file(out / "report.json");
  const nlohmann::json report = nlohmann::json::parse(report_file);
  EXPECT_TRUE(report["skipped"].empty()) << report["skipped"].dump();
  EXPECT_EQ(report["pairs"].size(), 10u);
  const auto estimate = readExtrinsicsFile((out / "extrinsics.yaml").string());
  const auto truth = readExtrinsicsFile((out / "extrinsics_truth.yaml").string());
  ASSERT_TRUE(estimate.ok() && truth.ok());
  const vpTranslationVector d = estimate->bTc.getTranslationVector() - truth->bTc.getTranslationVector();
  EXPECT_LT(d.frobeniusNorm(), 0.005);
}

INSTANTIATE_TEST_SUITE_P(ThreeSeeds, CalibSynthExtrinsicsImages, ::testing::Values(1, 2, 3));

}  // namespace
}  // namespace airground::calib

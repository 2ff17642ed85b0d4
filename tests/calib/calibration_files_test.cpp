#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "process_temp_dir.h"
#include "airground/calib/extrinsics_file.h"
#include "airground/calib/pose_pairs_file.h"

namespace airground::calib {
namespace {

std::string tempPath(const std::string& name) {
  const auto dir = airground::test::processTempDir() / "airground_calib_test";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

std::string writeText(const std::string& name, const std::string& text) {
  const std::string path = tempPath(name);
  std::ofstream(path) << text;
  return path;
}

const vpHomogeneousMatrix kAwkwardPose(0.0812345678901234, -0.0234567890123456, -0.0613,
                                       0.1234567, -3.0123456, 0.0298765);

TEST(ExtrinsicsFile, RoundTripsTheMatrixBitForBit) {
  CameraExtrinsics written;
  written.bTc = kAwkwardPose;
  written.provenance = ExtrinsicsProvenance{"visp-hand-eye", 10, 0.0021, 0.13};
  const std::string path = tempPath("extrinsics.yaml");
  ASSERT_TRUE(writeExtrinsicsFile(path, written).ok());
  const auto read = readExtrinsicsFile(path);
  ASSERT_TRUE(read.ok()) << read.error().message;
  for (unsigned r = 0; r < 4; ++r) {
    for (unsigned c = 0; c < 4; ++c) EXPECT_EQ(read->bTc[r][c], written.bTc[r][c]) << r << "," << c;
  }
  ASSERT_TRUE(read->provenance.has_value());
  EXPECT_EQ(read->provenance->pairs, 10);
  EXPECT_EQ(read->provenance->rms_translation_m, 0.0021);
}

TEST(ExtrinsicsFile, AcceptsTranslationAndQuaternionWithoutMatrix) {
  const std::string path = writeText("extrinsics_quaternion.yaml",
                                     "format: airground-extrinsics\nversion: 1\nBTC:\n"
                                     "  translation_m: [0.1, 0.2, 0.3]\n  quaternion_wxyz: [0, 1, 0, 0]\n");
  const auto read = readExtrinsicsFile(path);
  ASSERT_TRUE(read.ok()) << read.error().message;
  EXPECT_DOUBLE_EQ(read->bTc[1][1], -1.0);
  EXPECT_DOUBLE_EQ(read->bTc[2][3], 0.3);
}

TEST(ExtrinsicsFile, MissingFileIsAnErrorNamingIt) {
  const auto read = readExtrinsicsFile("/nonexistent/extrinsics.yaml");
  ASSERT_FALSE(read.ok());
  EXPECT_NE(read.error().message.find("/nonexistent/extrinsics.yaml"), std::string::npos);
}

TEST(ExtrinsicsFile, NonUnitQuaternionIsAnErrorNamingTheField) {
  const std::string path = writeText("extrinsics_bad.yaml",
                                     "format: airground-extrinsics\nversion: 1\nBTC:\n"
                                     "  translation_m: [0.1, 0.2, 0.3]\n  quaternion_wxyz: [1, 1, 0, 0]\n");
  const auto read = readExtrinsicsFile(path);
  ASSERT_FALSE(read.ok());
  EXPECT_NE(read.error().message.find("BTC.quaternion_wxyz"), std::string::npos);
}

TEST(PosePairsFile, RoundTripsPosesAndResolvesImagePaths) {
  PosePairsFile written;
  written.camera = "camera.xml";
  written.target = PatternSpec{};
  written.pairs.push_back({"a", kAwkwardPose, kAwkwardPose.inverse(), ""});
  written.pairs.push_back({"b", kAwkwardPose, std::nullopt, "images/b.png"});
  const std::string path = tempPath("pairs.yaml");
  ASSERT_TRUE(writePosePairsFile(path, written).ok());
  const auto read = readPosePairsFile(path);
  ASSERT_TRUE(read.ok()) << read.error().message;
  ASSERT_EQ(read->pairs.size(), 2u);
  for (unsigned r = 0; r < 3; ++r) {
    for (unsigned c = 0; c < 4; ++c) EXPECT_EQ((*read->pairs[0].cTo)[r][c], kAwkwardPose.inverse()[r][c]);
  }
  EXPECT_EQ(read->pairs[1].image, tempPath("images/b.png"));
  EXPECT_EQ(read->camera, tempPath("camera.xml"));
}

TEST(PosePairsFile, MalformedPoseIsAnErrorNamingThePairAndField) {
  const std::string path = writeText("pairs_bad.yaml",
                                     "format: airground-pose-pairs\nversion: 1\npairs:\n"
                                     "  - ITB: {translation_m: [0, 0, 1], quaternion_wxyz: [1, 0, 0, 0]}\n"
                                     "    CTO: {translation_m: [0, 0], quaternion_wxyz: [1, 0, 0, 0]}\n");
  const auto read = readPosePairsFile(path);
  ASSERT_FALSE(read.ok());
  EXPECT_NE(read.error().message.find("pairs[0]"), std::string::npos) << read.error().message;
  EXPECT_NE(read.error().message.find("CTO.translation_m"), std::string::npos) << read.error().message;
}

TEST(PosePairsFile, NotYamlIsAnErrorWithTheLine) {
  const std::string path = writeText("pairs_garbage.yaml", "format: [unclosed\n");
  const auto read = readPosePairsFile(path);
  ASSERT_FALSE(read.ok());
  EXPECT_NE(read.error().message.find("not valid YAML"), std::string::npos);
}

/// The first ```yaml block after `heading` in docs/calibration.md.
std::string documentedYaml(const std::string& heading) {
  std::ifstream in(std::string(AIRGROUND_DOCS_DIR) + "/calibration.md");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t at = text.find(heading);
  if (at == std::string::npos) return "";
  const size_t begin = text.find("```yaml\n", at);
  if (begin == std::string::npos) return "";
  const size_t end = text.find("```", begin + 8);
  return text.substr(begin + 8, end - begin - 8);
}

TEST(PosePairsFile, TheDocumentedExampleIsRead) {
  const std::string yaml = documentedYaml("### Pose-pairs file (input)");
  ASSERT_FALSE(yaml.empty());
  const auto read = readPosePairsFile(writeText("documented_pairs.yaml", yaml));
  ASSERT_TRUE(read.ok()) << read.error().message;
  ASSERT_EQ(read->pairs.size(), 2u);
  EXPECT_TRUE(read->pairs[0].cTo.has_value());
  EXPECT_FALSE(read->pairs[1].image.empty());
}

TEST(ExtrinsicsFile, TheDocumentedExampleIsRead) {
  const std::string yaml = documentedYaml("### Extrinsics file (output)");
  ASSERT_FALSE(yaml.empty());
  const auto read = readExtrinsicsFile(writeText("documented_extrinsics.yaml", yaml));
  ASSERT_TRUE(read.ok()) << read.error().message;
}

// Issue 16: non-finite and absurd numbers, duplicated keys (F03, F17, F21).
TEST(ExtrinsicsFile, RefusesANanQuaternionNamingTheLine) {  // F17: NaN passed the unit-norm check
  const std::string path = writeText("extrinsics_nan.yaml",
                                     "format: airground-extrinsics\nversion: 1\nBTC:\n"
                                     "  translation_m: [0.1, 0.2, 0.3]\n  quaternion_wxyz: [.nan, 0, 0, 0]\n");
  const auto read = readExtrinsicsFile(path);
  ASSERT_FALSE(read.ok());
  EXPECT_EQ(read.error().message, path + ":5: field 'BTC.quaternion_wxyz[0]' must be a finite number, got '.nan'");
}

TEST(ExtrinsicsFile, RefusesANanTranslationNamingTheLine) {
  const std::string path = writeText("extrinsics_nan_t.yaml",
                                     "format: airground-extrinsics\nversion: 1\nBTC:\n"
                                     "  translation_m: [nan, 0.2, 0.3]\n  quaternion_wxyz: [1, 0, 0, 0]\n");
  const auto read = readExtrinsicsFile(path);
  ASSERT_FALSE(read.ok());
  EXPECT_EQ(read.error().message, path + ":4: field 'BTC.translation_m[0]' must be a finite number, got 'nan'");
}

TEST(ExtrinsicsFile, RefusesADuplicatedKey) {
  const std::string path = writeText("extrinsics_dup.yaml",
                                     "format: airground-extrinsics\nversion: 1\nBTC:\n"
                                     "  translation_m: [0.1, 0.2, 0.3]\n  quaternion_wxyz: [1, 0, 0, 0]\nversion: 2\n");
  const auto read = readExtrinsicsFile(path);
  ASSERT_FALSE(read.ok());
  EXPECT_EQ(read.error().message, path + ":6: field 'version' is given twice (first on line 2)");
}

TEST(ExtrinsicsFile, RefusesAFolderNamingIt) {  // F11: "basic_filebuf::underflow ... Is a directory"
  const std::string folder = tempPath("a_folder");
  std::filesystem::create_directories(folder);
  const auto read = readExtrinsicsFile(folder);
  ASSERT_FALSE(read.ok());
  EXPECT_EQ(read.error().message, folder + ": is a folder, not a file");
}

TEST(ExtrinsicsFile, ChecksThePeoplesFieldsNextToTheMatrix) {  // FINDINGS: {} or .nan next to a matrix passed
  const std::string path = writeText("extrinsics_matrix_nan.yaml",
                                     "format: airground-extrinsics\nversion: 1\nBTC:\n"
                                     "  matrix: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0]\n  translation_m: [.nan, 0, 0]\n");
  const auto read = readExtrinsicsFile(path);
  ASSERT_FALSE(read.ok());
  EXPECT_EQ(read.error().message, path + ":5: field 'BTC.translation_m[0]' must be a finite number, got '.nan'");
}

TEST(PosePairsFile, RefusesAHugeTranslationNamingThePairAndRange) {  // F03: GSL's SVD aborted
  const std::string path = writeText("pairs_huge.yaml",
                                     "format: airground-pose-pairs\nversion: 1\npairs:\n"
                                     "  - ITB: {translation_m: [1e300, 0, 1], quaternion_wxyz: [1, 0, 0, 0]}\n"
                                     "    CTO: {translation_m: [0, 0, 1], quaternion_wxyz: [1, 0, 0, 0]}\n");
  const auto read = readPosePairsFile(path);
  ASSERT_FALSE(read.ok());
  EXPECT_EQ(read.error().message, path + ":4: field 'pairs[0].ITB.translation_m[0]' must be in [-1000, 1000], got '1e300'");
}

TEST(PosePairsFile, RefusesANanQuaternion) {  // F17
  const std::string path = writeText("pairs_nan.yaml",
                                     "format: airground-pose-pairs\nversion: 1\npairs:\n"
                                     "  - ITB: {translation_m: [0, 0, 1], quaternion_wxyz: [1, 0, 0, 0]}\n"
                                     "    CTO: {translation_m: [0, 0, 1], quaternion_wxyz: [nan, nan, nan, nan]}\n");
  const auto read = readPosePairsFile(path);
  ASSERT_FALSE(read.ok());
  EXPECT_EQ(read.error().message, path + ":5: field 'pairs[0].CTO.quaternion_wxyz[0]' must be a finite number, got 'nan'");
}

TEST(PosePairsFile, RefusesMorePairsThanTheLimit) {
  std::string text = "format: airground-pose-pairs\nversion: 1\npairs:\n";
  for (std::size_t i = 0; i <= kMaxPosePairs; ++i)
    text += "  - {ITB: {translation_m: [0, 0, 1], quaternion_wxyz: [1, 0, 0, 0]}, CTO: {translation_m: [0, 0, 1], quaternion_wxyz: [1, 0, 0, 0]}}\n";
  const std::string path = writeText("pairs_many.yaml", text);
  const auto read = readPosePairsFile(path);
  ASSERT_FALSE(read.ok());
  EXPECT_EQ(read.error().message, path + ":4: field 'pairs' must be a list of 0 to " + std::to_string(kMaxPosePairs) +
                                      " elements, got " + std::to_string(kMaxPosePairs + 1));
}

}  // namespace
}  // namespace airground::calib

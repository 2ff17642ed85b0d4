#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

#include <opencv2/aruco.hpp>

#include "process_temp_dir.h"
#include "visp_images.h"
#include "airground/datasets/dataset_format.h"
#include "airground/datasets/dataset_loader.h"
#include "airground/render/synthetic_frames.h"

namespace airground::datasets {
namespace {
namespace fs = std::filesystem;

/// A fresh empty folder under the system temp dir, removed at the end of the test.
class TempDir {
public:
  TempDir() {
    path_ = airground::test::uniqueTempDir("dataset");
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  std::string str(const std::string& sub = "") const { return (path_ / sub).string(); }

private:
  fs::path path_;
};

/// Writes a small paper dataset of n frames into dir.
void writeDataset(const std::string& dir, int n) {
  auto gen = render::SyntheticFrameGenerator::create(render::presetParams(render::Preset::Paper), 5);
  ASSERT_TRUE(gen.ok());
  DatasetInfo info;
  info.camera = DatasetCamera{gen->camera(), 320, 240};
  info.dictionary = "4X4_50";
  info.marker_side_m = 0.1;
  info.made_by = {{"tool", "test"}};
  auto w = DatasetWriter::create(dir, info);
  ASSERT_TRUE(w.ok()) << w.error().message;
  for (int k = 0; k < n; ++k) {
    const render::RenderedFrame f = gen->frame(k).render();
    ASSERT_TRUE(w->add(f.image, f.truth).ok());
  }
  ASSERT_TRUE(w->finish().ok());
}

void replaceInFile(const std::string& path, const std::string& from, const std::string& to) {
  std::ifstream in(path);
  std::string s((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto pos = s.find(from);
  ASSERT_NE(pos, std::string::npos) << from;
  s.replace(pos, from.size(), to);
  std::ofstream(path) << s;
}

void expectSameMatrix(const vpHomogeneousMatrix& a, const vpHomogeneousMatrix& b) {
  for (unsigned r = 0; r < 4; ++r)
    for (unsigned c = 0; c < 4; ++c) EXPECT_EQ(a[r][c], b[r][c]);
}

TEST(DatasetFormat, WriteThenReadGivesBackTheSameTruthExactly) {
  TempDir tmp;
  writeDataset(tmp.str("d"), 3);
  auto gen = render::SyntheticFrameGenerator::create(render::presetParams(render::Preset::Paper), 5);
  auto d = readAirgroundDataset(tmp.str("d"));
  ASSERT_TRUE(d.ok()) << d.error().message;
  ASSERT_EQ(d->frames.size(), 3u);
  EXPECT_TRUE(d->skipped.empty());
  ASSERT_TRUE(d->info.camera);
  EXPECT_EQ(d->info.camera->intrinsics.get_px(), gen->camera().get_px());
  EXPECT_EQ(d->info.camera->intrinsics.get_u0(), gen->camera().get_u0());
  EXPECT_EQ(d->info.dictionary, "4X4_50");
  for (int k = 0; k < 3; ++k) {
    const FrameTruth expected = gen->frame(k).render().truth;
    const FrameTruth& got = *d->frames[k].truth;
    expectSameMatrix(got.iTc, expected.iTc);
    EXPECT_EQ(got.conditions.blur_sigma_px, expected.conditions.blur_sigma_px);
    EXPECT_EQ(got.conditions.noise_sigma, expected.conditions.noise_sigma);
    ASSERT_EQ(got.markers.size(), expected.markers.size());
    for (std::size_t m = 0; m < got.markers.size(); ++m) {
      EXPECT_EQ(got.markers[m].id, expected.markers[m].id);
      EXPECT_EQ(got.markers[m].side_m, expected.markers[m].side_m);
      EXPECT_EQ(got.markers[m].perturbations, expected.markers[m].perturbations);
      EXPECT_EQ(got.markers[m].fully_visible, expected.markers[m].fully_visible);
      for (int c = 0; c < 4; ++c) {
        EXPECT_EQ(got.markers[m].corners[c].get_u(), expected.markers[m].corners[c].get_u());
        EXPECT_EQ(got.markers[m].corners[c].get_v(), expected.markers[m].corners[c].get_v());
      }
      expectSameMatrix(got.markers[m].cTm, expected.markers[m].cTm);
      expectSameMatrix(got.markers[m].iTm, expected.markers[m].iTm);
    }
  }
}

TEST(DatasetFormat, DistortedCameraRoundTrips) {
  TempDir tmp;
  DatasetInfo info;
  vpCameraParameters cam;
  cam.initPersProjWithDistortion(300.125, 301.5, 160.25, 120.75, 0.0123456789, -0.0121);
  info.camera = DatasetCamera{cam, 320, 240};
  info.dictionary = "5X5_100";
  info.marker_side_m = 0.15;
  auto w = DatasetWriter::create(tmp.str("d"), info);
  ASSERT_TRUE(w.ok());
  ASSERT_TRUE(w->finish().ok());
  auto d = readAirgroundDataset(tmp.str("d"));
  ASSERT_TRUE(d.ok()) << d.error().message;
  const vpCameraParameters& got = d->info.camera->intrinsics;
  EXPECT_EQ(got.get_projModel(), vpCameraParameters::perspectiveProjWithDistortion);
  EXPECT_EQ(got.get_kud(), 0.0123456789);
  EXPECT_EQ(got.get_kdu(), -0.0121);
  EXPECT_EQ(got.get_py(), 301.5);
  EXPECT_EQ(d->info.marker_side_m, 0.15);
}

TEST(DatasetFormat, RefusesToOverwriteADataset) {
  TempDir tmp;
  writeDataset(tmp.str("d"), 1);
  auto again = DatasetWriter::create(tmp.str("d"), DatasetInfo{});
  ASSERT_FALSE(again.ok());
  EXPECT_NE(again.error().message.find("holds a dataset already"), std::string::npos);
}

TEST(DatasetFormat, AGenerateKilledHalfwayLeavesNoStagingFolderForTheNextOne) {
  TempDir tmp;
  // The staging folder of a process that is gone (a child that has exited and been reaped)
  // and one of a process still running (this test's parent).
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ASSERT_GT(child, 0);
  ASSERT_EQ(::waitpid(child, nullptr, 0), child);
  const fs::path dead = fs::path(tmp.str()) / (".d.partial-" + std::to_string(child));
  const fs::path alive = fs::path(tmp.str()) / (".d.partial-" + std::to_string(::getppid()));
  const fs::path other = fs::path(tmp.str()) / (".e.partial-" + std::to_string(child));
  for (const fs::path& p : {dead, alive, other}) fs::create_directories(p / "images");
  auto w = DatasetWriter::create(tmp.str("d"), DatasetInfo{});
  ASSERT_TRUE(w.ok()) << w.error().message;
  ASSERT_TRUE(w->finish().ok());
  EXPECT_FALSE(fs::exists(dead));
  EXPECT_TRUE(fs::exists(alive));  // another generate may still be writing it
  EXPECT_TRUE(fs::exists(other));  // another dataset's
  EXPECT_TRUE(fs::exists(fs::path(tmp.str()) / "d" / "dataset.yaml"));
}

TEST(DatasetFormat, MissingImageIsSkippedAndNamed) {
  TempDir tmp;
  writeDataset(tmp.str("d"), 3);
  fs::remove(tmp.str("d/images/000001.png"));
  auto d = readAirgroundDataset(tmp.str("d"));
  ASSERT_TRUE(d.ok());
  EXPECT_EQ(d->frames.size(), 2u);
  ASSERT_EQ(d->skipped.size(), 1u);
  EXPECT_NE(d->skipped[0].what.find("000001.png: missing"), std::string::npos) << d->skipped[0].what;
  EXPECT_NE(d->skipped[0].what.find("ground_truth.jsonl:2"), std::string::npos) << d->skipped[0].what;
}

TEST(DatasetFormat, MalformedGroundTruthLineIsSkippedWithFileAndLine) {
  TempDir tmp;
  writeDataset(tmp.str("d"), 3);
  replaceInFile(tmp.str("d/ground_truth.jsonl"), "\"frame\":2", "\"frame\":2,,");
  replaceInFile(tmp.str("d/ground_truth.jsonl"), "\"iTc\":[", "\"iTc\":[\"x\",");
  auto d = readAirgroundDataset(tmp.str("d"));
  ASSERT_TRUE(d.ok());
  EXPECT_EQ(d->frames.size(), 1u);
  ASSERT_EQ(d->skipped.size(), 2u);
  EXPECT_NE(d->skipped[0].what.find("ground_truth.jsonl:1: field 'iTc'"), std::string::npos) << d->skipped[0].what;
  EXPECT_NE(d->skipped[1].what.find("ground_truth.jsonl:3: not valid JSON"), std::string::npos) << d->skipped[1].what;
}

TEST(DatasetFormat, WrongFormatVersionIsAnErrorNamingFileAndLine) {
  TempDir tmp;
  writeDataset(tmp.str("d"), 1);
  replaceInFile(tmp.str("d/dataset.yaml"), "version: 1", "version: 7");
  auto d = readAirgroundDataset(tmp.str("d"));
  ASSERT_FALSE(d.ok());
  EXPECT_NE(d.error().message.find("dataset.yaml:3: format version 7 is not supported"), std::string::npos)
      << d.error().message;
}

TEST(DatasetFormat, UnknownDictionaryIsAnErrorNamingFileAndLine) {
  TempDir tmp;
  writeDataset(tmp.str("d"), 1);
  replaceInFile(tmp.str("d/dataset.yaml"), "dictionary: 4X4_50", "dictionary: 9X9_3");
  auto d = readAirgroundDataset(tmp.str("d"));
  ASSERT_FALSE(d.ok());
  EXPECT_NE(d.error().message.find("dataset.yaml:"), std::string::npos);
  EXPECT_NE(d.error().message.find("unknown dictionary '9X9_3'"), std::string::npos) << d.error().message;
}

TEST(DatasetFormat, ASectionThatIsNotAMapIsAnErrorNamingTheField) {
  TempDir tmp;
  writeDataset(tmp.str("d"), 1);
  replaceInFile(tmp.str("d/dataset.yaml"), "markers:\n  dictionary:", "markers: 3\nold_markers:\n  dictionary:");
  auto d = readAirgroundDataset(tmp.str("d"));
  ASSERT_FALSE(d.ok());
  EXPECT_NE(d.error().message.find("dataset.yaml:12: field 'markers' must be a map"), std::string::npos)
      << d.error().message;
}

/// Replaces `from` (a whole "key: value" line of dataset.yaml) by `to` and expects the reader
/// to refuse it with "dataset.yaml:<that line>: field '<field>' must ...".
void expectYamlFieldError(const std::string& from, const std::string& to, const std::string& field) {
  TempDir tmp;
  writeDataset(tmp.str("d"), 1);
  const std::string yaml = tmp.str("d/dataset.yaml");
  std::ifstream in(yaml);
  int line = 0;
  bool found = false;
  for (std::string l; !found && std::getline(in, l);) {
    ++line;
    found = l.find(from) != std::string::npos;
  }
  ASSERT_TRUE(found) << from;
  replaceInFile(yaml, from, to);
  auto d = readAirgroundDataset(tmp.str("d"));
  ASSERT_FALSE(d.ok()) << to;
  EXPECT_NE(d.error().message.find("dataset.yaml:" + std::to_string(line) + ": field '" + field + "' must "),
            std::string::npos)
      << d.error().message;
}

TEST(DatasetFormat, ZeroMarkerSideIsAnErrorNamingFileLineAndField) {
  expectYamlFieldError("side_m: 0.1", "side_m: 0", "markers.side_m");
}

TEST(DatasetFormat, NegativeMarkerSideIsAnErrorNamingFileLineAndField) {
  expectYamlFieldError("side_m: 0.1", "side_m: -0.1", "markers.side_m");
}

TEST(DatasetFormat, NonFiniteMarkerSideIsAnErrorNamingFileLineAndField) {
  expectYamlFieldError("side_m: 0.1", "side_m: .nan", "markers.side_m");
  expectYamlFieldError("side_m: 0.1", "side_m: .inf", "markers.side_m");
}

TEST(DatasetFormat, NonPositiveFocalLengthIsAnErrorNamingFileLineAndField) {
  expectYamlFieldError("px: 256", "px: 0", "camera.px");
  expectYamlFieldError("py: 256", "py: -256", "camera.py");
}

TEST(DatasetFormat, ATinyFocalLengthIsAnErrorNamingFileLineAndField) {  // F20: "Camera parameter px = 0"
  expectYamlFieldError("px: 256", "px: 1e-300", "camera.px");
}

TEST(DatasetFormat, ANegativeFrameCountIsAnErrorNamingFileLineAndField) {
  expectYamlFieldError("frames: 1", "frames: -3", "frames");
}

TEST(DatasetFormat, ADuplicatedKeyIsAnErrorNamingBothLines) {  // F21
  TempDir tmp;
  writeDataset(tmp.str("d"), 1);
  std::ofstream(tmp.str("d/dataset.yaml"), std::ios::app) << "frames: 7\n";
  auto d = readAirgroundDataset(tmp.str("d"));
  ASSERT_FALSE(d.ok());
  EXPECT_NE(d.error().message.find("field 'frames' is given twice (first on line"), std::string::npos) << d.error().message;
}

TEST(DatasetFormat, ADatasetYamlThatIsAFolderIsAnErrorNamingIt) {  // F11: "basic_filebuf::underflow"
  TempDir tmp;
  std::filesystem::create_directories(tmp.str("d/dataset.yaml"));
  auto d = readAirgroundDataset(tmp.str("d"));
  ASSERT_FALSE(d.ok());
  EXPECT_EQ(d.error().message, tmp.str("d/dataset.yaml") + ": is a folder, not a file");
}

TEST(DatasetFormat, ANonFiniteCameraIsNotWritten) {  // F26: px: "null" written, exit 0
  TempDir tmp;
  DatasetInfo info;
  info.dictionary = "4X4_50";
  info.marker_side_m = 0.1;
  DatasetCamera camera;
  camera.width = 320;
  camera.height = 240;
  camera.intrinsics.initPersProjWithoutDistortion(std::nan(""), 256, 160, 120);
  info.camera = camera;
  const Status written = writeDatasetYaml(tmp.str("dataset.yaml"), info, 0);
  ASSERT_FALSE(written.ok());
  EXPECT_NE(written.error().message.find("field 'camera.px': not a finite number"), std::string::npos) << written.error().message;
}

TEST(DatasetFormat, NonPositiveImageSizeIsAnErrorNamingFileLineAndField) {
  expectYamlFieldError("width: 320", "width: 0", "camera.width");
  expectYamlFieldError("height: 240", "height: -240", "camera.height");
}

TEST(DatasetFormat, UnknownDictionaryInAGroundTruthLineSkipsThatFrame) {
  TempDir tmp;
  writeDataset(tmp.str("d"), 2);
  replaceInFile(tmp.str("d/ground_truth.jsonl"), "\"dictionary\":\"4X4_50\"", "\"dictionary\":\"4X4_51\"");
  auto d = readAirgroundDataset(tmp.str("d"));
  ASSERT_TRUE(d.ok());
  EXPECT_EQ(d->frames.size(), 1u);
  ASSERT_EQ(d->skipped.size(), 1u);
  EXPECT_NE(d->skipped[0].what.find("ground_truth.jsonl:1: unknown dictionary '4X4_51'"), std::string::npos)
      << d->skipped[0].what;
}

TEST(DatasetLoader, ReadsTheViSPAprilTagBenchmark) {
  const std::string dir = airground::test::vispImagesPath("AprilTag/benchmark/640x480");
  AIRGROUND_REQUIRE_VISP_IMAGES(dir);
  auto d = loadDataset(dir);
  ASSERT_TRUE(d.ok()) << d.error().message;
  EXPECT_EQ(d->info.layout, "visp-apriltag-benchmark");
  ASSERT_GE(d->frames.size(), 4u);
  for (const DatasetFrame& f : d->frames) {
    ASSERT_TRUE(f.truth);
    ASSERT_EQ(f.truth->markers.size(), 5u);
    // The corners, reordered to TL, TR, BR, BL, are the projection of the tag's corners
    // under its pose (file and poses agree within 1.5 px, the circle families being the loosest).
    for (const MarkerTruth& m : f.truth->markers) {
      const double h = 0.5 * m.side_m;
      const double xm[4] = {-h, h, h, -h}, ym[4] = {h, h, -h, -h};
      for (int c = 0; c < 4; ++c) {
        const vpColVector X = m.cTm * vpColVector{xm[c], ym[c], 0.0, 1.0};
        // In this project's pixel convention the benchmark's principal point is (319.5, 239.5).
        EXPECT_NEAR(m.corners[c].get_u(), 319.5 + 700.0 * X[0] / X[2], 1.5) << f.image << " id " << m.id;
        EXPECT_NEAR(m.corners[c].get_v(), 239.5 + 700.0 * X[1] / X[2], 1.5) << f.image << " id " << m.id;
      }
    }
  }
}

TEST(DatasetLoader, PlainFolderOfImagesHasNoTruth) {
  TempDir tmp;
  writeDataset(tmp.str("d"), 2);
  auto d = loadDataset(tmp.str("d/images"));
  ASSERT_TRUE(d.ok());
  EXPECT_EQ(d->info.layout, "images");
  ASSERT_EQ(d->frames.size(), 2u);
  EXPECT_FALSE(d->frames[0].truth);
}

TEST(DatasetFormat, ACustomDictionaryFileIsCopiedSoTheFolderReadsOnItsOwn) {
  TempDir tmp;
  // A custom dictionary file: OpenCV's 5X5_50, written as OpenCV writes dictionaries.
  const std::string custom = tmp.str("my_dictionary.yml");
  {
    cv::Ptr<cv::FileStorage> fs = cv::makePtr<cv::FileStorage>(custom, cv::FileStorage::WRITE);
    cv::aruco::getPredefinedDictionary(cv::aruco::DICT_5X5_50)->writeDictionary(fs);
  }
  render::PresetParams params = render::presetParams(render::Preset::Clean);
  params.dictionary = custom;
  auto gen = render::SyntheticFrameGenerator::create(params, 5);
  ASSERT_TRUE(gen.ok()) << gen.error().message;
  DatasetInfo info;
  info.camera = DatasetCamera{gen->camera(), 320, 240};
  info.dictionary = custom;
  info.marker_side_m = 0.1;
  {
    auto w = DatasetWriter::create(tmp.str("d"), info);
    ASSERT_TRUE(w.ok()) << w.error().message;
    const render::RenderedFrame f = gen->frame(0).render();
    ASSERT_FALSE(f.truth.markers.empty());
    ASSERT_TRUE(w->add(f.image, f.truth).ok());
    ASSERT_TRUE(w->finish().ok());
  }
  fs::remove(custom);  // the dataset must not need the file it was made from
  auto d = readAirgroundDataset(tmp.str("d"));
  ASSERT_TRUE(d.ok()) << d.error().message;
  EXPECT_TRUE(d->skipped.empty()) << d->skipped.front().what;
  EXPECT_EQ(d->info.dictionary, tmp.str("d/my_dictionary.yml"));
  ASSERT_EQ(d->frames.size(), 1u);
  ASSERT_TRUE(d->frames[0].truth);
  for (const MarkerTruth& m : d->frames[0].truth->markers) EXPECT_EQ(m.dictionary, d->info.dictionary);
  std::ifstream yaml(tmp.str("d/dataset.yaml"));
  const std::string text((std::istreambuf_iterator<char>(yaml)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("dictionary: my_dictionary.yml"), std::string::npos) << text;
}

TEST(DatasetLoader, EmptyFolderIsAnErrorNamingWhatEachLayoutNeeds) {
  TempDir tmp;
  auto d = loadDataset(tmp.str());
  ASSERT_FALSE(d.ok());
  EXPECT_NE(d.error().message.find("no images"), std::string::npos);
  EXPECT_NE(d.error().message.find("no dataset.yaml"), std::string::npos) << d.error().message;
}

TEST(DatasetLoader, DatasetFolderWithoutItsYamlNamesTheYaml) {
  TempDir tmp;
  writeDataset(tmp.str("d"), 1);
  fs::remove(tmp.str("d/dataset.yaml"));
  auto d = loadDataset(tmp.str("d"));  // its images are one level down
  ASSERT_FALSE(d.ok());
  // A ground truth without its dataset.yaml: a generate or record that did not finish.
  EXPECT_EQ(d.error().message, tmp.str("d") + "/dataset.yaml: missing beside ground_truth.jsonl: an incomplete "
                                               "dataset (its generate or record did not finish)");
}

}  // namespace
}  // namespace airground::datasets

// The issue-2 acceptance figures of the robust detector on the datasets renderer's `paper`
// preset (airground::render::SyntheticFrameGenerator): fixed seed, a few hundred markers.

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>
#include <visp3/core/vpImageConvert.h>

#include "airground/render/synthetic_frames.h"
#include "airground/perception/marker_dictionary.h"
#include "airground/perception/opencv_aruco_detector.h"
#include "airground/perception/robust_marker_detector.h"
#include "detection_matching.h"
#include "dim_image.h"

namespace airground::perception {
namespace {

constexpr int kFrames = 120;
constexpr std::uint64_t kSeed = 2;

// The frame's truth as the matcher's scene: fully visible markers only.
test::Scene toScene(const render::RenderedFrame& frame) {
  test::Scene scene;
  for (const render::MarkerTruth& m : frame.truth.markers) {
    if (!m.fully_visible) continue;
    test::SceneMarker marker;
    marker.id = m.id;
    for (int i = 0; i < 4; ++i) {
      marker.corners[i] = cv::Point2f(static_cast<float>(m.corners[i].get_u()),
                                      static_cast<float>(m.corners[i].get_v()));
    }
    marker.side_px = cv::norm(marker.corners[1] - marker.corners[0]);
    marker.perturbed = m.has(render::perturbation::kStrokes);
    scene.markers.push_back(marker);
  }
  return scene;
}

class RobustDetectorOnPaperFrames : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    const render::PresetParams preset = render::presetParams(render::Preset::Paper);
    auto generator = render::SyntheticFrameGenerator::create(preset, kSeed);
    ASSERT_TRUE(generator.ok()) << generator.error().message;
    RobustMarkerDetectorParams params;
    params.dictionary = *predefinedDictionary(preset.dictionary);
    params.marker_side_m = preset.marker_side_m;
    params.focal_px = preset.focal_px;
    params.side_range_px = {
        expectedMarkerSidePx(preset.focal_px, preset.marker_side_m, preset.altitude_m.max),
        expectedMarkerSidePx(preset.focal_px, preset.marker_side_m, preset.altitude_m.min)};
    RobustMarkerDetector detector(params);
    for (int k = 0; k < kFrames; ++k) {
      const render::RenderedFrame frame = generator->frame(static_cast<std::uint64_t>(k)).render();
      detector.detect(frame.image);
      test::scoreFrame(toScene(frame), detector.detections(), score_);
    }
    std::printf("robust on paper frames: clean %d/%d, perturbed %d/%d, wrong %d, corner RMS %.3f px\n",
                score_.clean_found, score_.clean_markers, score_.perturbed_found,
                score_.perturbed_markers, score_.wrong, score_.cornerRms());
  }
  static test::DetectionScore score_;
};
test::DetectionScore RobustDetectorOnPaperFrames::score_;

TEST_F(RobustDetectorOnPaperFrames, FindsAtLeast99PercentOfCleanMarkers) {
  ASSERT_GE(score_.clean_markers, 100);
  EXPECT_GE(score_.cleanRecall(), 0.99);
}

// Issue 2 asks for 98%.
TEST_F(RobustDetectorOnPaperFrames, FindsAtLeast98PercentOfMarkersWithStrokes) {
  ASSERT_GE(score_.perturbed_markers, 100);
  EXPECT_GE(score_.perturbedRecall(), 0.98);
}

TEST_F(RobustDetectorOnPaperFrames, ReportsNoWrongIds) { EXPECT_EQ(score_.wrong, 0); }

TEST_F(RobustDetectorOnPaperFrames, LocatesCornersWithinAQuarterPixelRms) {
  ASSERT_GT(score_.corner_count, 0);
  EXPECT_LE(score_.cornerRms(), 0.25);
}

// A dim scene in the paper's mode: the preset's frames with their contrast cut to a tenth
// about mid-grey (black and white some 20 grey levels apart), the side a = f·d/z given from
// the camera's height, as the mission gives it. Every marker the classic detector (OpenCV,
// sizes unknown) reads there, the robust one reads too; with the size-aware pass's single
// threshold window for its classic pass, and the decoder's former 20-level contrast floor,
// it read 7 of the 82 markers OpenCV reads here (and 45 of the 633 clean markers of
// `dataset generate --preset paper --frames 500 --seed 1`).
TEST(RobustDetectorOnDimPaperFrames, ReadsEveryMarkerOpenCvReadsWithTheSideKnown) {
  const render::PresetParams preset = render::presetParams(render::Preset::Paper);
  auto generator = render::SyntheticFrameGenerator::create(preset, kSeed);
  ASSERT_TRUE(generator.ok()) << generator.error().message;
  RobustMarkerDetectorParams params;
  params.dictionary = *predefinedDictionary(preset.dictionary);
  RobustMarkerDetector robust(params);
  OpenCvArucoDetector classic(*predefinedDictionary(preset.dictionary));
  int classic_read = 0, robust_read = 0, wrong = 0;
  for (int k = 0; k < 60; ++k) {
    render::RenderedFrame frame = generator->frame(static_cast<std::uint64_t>(k)).render();
    airground::test::scaleContrastAboutMidGrey(frame.image, 0.1);
    const double a = expectedMarkerSidePx(preset.focal_px, preset.marker_side_m, frame.truth.iTc[2][3]);
    robust.detect(frame.image, a);
    classic.detect(frame.image);
    const std::vector<MarkerDetection>& r = robust.detections();
    for (const MarkerDetection& d : r) {
      wrong += std::none_of(frame.truth.markers.begin(), frame.truth.markers.end(),
                            [&](const render::MarkerTruth& m) { return m.id == d.id; });
    }
    robust_read += static_cast<int>(r.size());
    for (const MarkerDetection& c : classic.detections()) {
      const bool real = std::any_of(frame.truth.markers.begin(), frame.truth.markers.end(),
                                    [&](const render::MarkerTruth& m) { return m.id == c.id && m.fully_visible; });
      if (!real) continue;
      ++classic_read;
      EXPECT_TRUE(std::any_of(r.begin(), r.end(), [&](const MarkerDetection& d) { return d.id == c.id; }))
          << "frame " << k << ": robust (a = " << a << " px) misses id " << c.id << ", which OpenCV reads";
    }
  }
  std::printf("a tenth of the contrast, side known: OpenCV reads %d markers, robust %d\n", classic_read, robust_read);
  EXPECT_GE(classic_read, 60);  // the scene is dim, not blank: the test compares something
  EXPECT_EQ(wrong, 0);
}

}  // namespace
}  // namespace airground::perception

#include <gtest/gtest.h>

#include <algorithm>

#include <opencv2/aruco.hpp>

#include "airground/render/marker_cells.h"
#include "airground/render/scene_renderer.h"
#include "airground/render/synthetic_frames.h"

namespace airground::render {
namespace {

bool sameImage(const vpImage<unsigned char>& a, const vpImage<unsigned char>& b) {
  return a.getWidth() == b.getWidth() && a.getHeight() == b.getHeight() &&
         std::equal(a.bitmap, a.bitmap + a.getSize(), b.bitmap);
}

TEST(SyntheticFrames, PaperPresetMatchesTheReferenceExperiment) {
  auto gen = SyntheticFrameGenerator::create(presetParams(Preset::Paper), 1);
  ASSERT_TRUE(gen.ok());
  EXPECT_DOUBLE_EQ(gen->camera().get_px(), 256.0);
  int markers = 0, with_strokes = 0;
  for (std::uint64_t k = 0; k < 40; ++k) {
    const SyntheticFrame f = gen->frame(k);
    EXPECT_EQ(f.width, 320u);
    EXPECT_EQ(f.height, 240u);
    EXPECT_GE(f.iTc[2][3], 0.8);
    EXPECT_LE(f.iTc[2][3], 1.6);
    EXPECT_GE(f.optics.blur_sigma_px, 0.4);
    EXPECT_LE(f.optics.blur_sigma_px, 0.9);
    EXPECT_GE(f.optics.noise_sigma, 1.0);
    EXPECT_LE(f.optics.noise_sigma, 4.0);
    EXPECT_LT(f.iTc[2][2], -0.99);  // looks down: z_C·z_I = cos(tilt) with the sign flipped
    for (const SceneMarker& m : f.scene.markers) {
      ++markers;
      with_strokes += !m.strokes.empty();
      EXPECT_DOUBLE_EQ(m.side_m, 0.1);
      EXPECT_EQ(m.dictionary, "4X4_50");
      EXPECT_LE(m.strokes.size(), 3u);
    }
  }
  ASSERT_GT(markers, 40);
  EXPECT_NEAR(static_cast<double>(with_strokes) / markers, 0.5, 0.15);
}

TEST(SyntheticFrames, PaperMarkersAreFullyInView) {
  auto gen = SyntheticFrameGenerator::create(presetParams(Preset::Paper), 2);
  ASSERT_TRUE(gen.ok());
  for (std::uint64_t k = 0; k < 10; ++k) {
    const SyntheticFrame f = gen->frame(k);
    const FrameTruth t = SceneRenderer(f.scene).truth(f.iTc, f.cam, f.width, f.height);
    EXPECT_EQ(t.markers.size(), f.scene.markers.size());
    for (const MarkerTruth& m : t.markers) EXPECT_TRUE(m.fully_visible);
  }
}

TEST(SyntheticFrames, FrameDependsOnlyOnSeedAndIndex) {
  auto a = SyntheticFrameGenerator::create(presetParams(Preset::Stress), 9);
  auto b = SyntheticFrameGenerator::create(presetParams(Preset::Stress), 9);
  ASSERT_TRUE(a.ok() && b.ok());
  const SyntheticFrame fa = a->frame(4);
  (void)b->frame(3);
  const SyntheticFrame fb = b->frame(4);
  EXPECT_TRUE(sameImage(fa.render().image, fb.render().image));
  EXPECT_FALSE(sameImage(fa.render().image, a->frame(5).render().image));
}

TEST(SyntheticFrames, UnknownDictionaryIsAnError) {
  PresetParams p = presetParams(Preset::Paper);
  p.dictionary = "9X9_7";
  auto gen = SyntheticFrameGenerator::create(p, 1);
  ASSERT_FALSE(gen.ok());
  EXPECT_NE(gen.error().message.find("9X9_7"), std::string::npos);
}

TEST(SyntheticFrames, UnknownPresetIsAnError) {
  auto p = parsePreset("fancy");
  ASSERT_FALSE(p.ok());
  EXPECT_NE(p.error().message.find("fancy"), std::string::npos);
}

TEST(MarkerCells, AprilTagFamiliesAreDrawnAsAprilTagDrawsThem) {
  // OpenCV 4 draws its APRILTAG_* markers turned by 180°; perception's dictionaries turn them back.
  auto april = arucoMarkerCells("APRILTAG_16h5", 3);
  ASSERT_TRUE(april.ok());
  cv::Mat drawn;
  cv::aruco::getPredefinedDictionary(cv::aruco::DICT_APRILTAG_16h5)->drawMarker(3, 6, drawn, 1);
  cv::Mat turned;
  cv::rotate(drawn, turned, cv::ROTATE_180);
  EXPECT_EQ(cv::countNonZero(*april != turned), 0);
}

}  // namespace
}  // namespace airground::render

#include "airground/live/marker_frame_processor.h"

#include <gtest/gtest.h>

#include "airground/perception/frames.h"
#include "live_test_doubles.h"

namespace airground::live {
namespace {

/// The body at x = the frame's stamp, 3 m up: each frame sees the marker from another place.
class SlidingBodyPoses : public BodyPoseSource {
public:
  std::optional<vpHomogeneousMatrix> poseAt(double stamp_s) override {
    return vpHomogeneousMatrix(stamp_s, 0.0, 3.0, 0.0, 0.0, 0.0);
  }
  BodyPoseCounts counts() const override { return {}; }
  std::string name() const override { return "sliding"; }
};

Frame frameWithId(int id, double stamp_s) {
  Frame f;
  f.index = id;
  f.stamp_s = stamp_s;
  f.image.resize(6, 8, 0);
  f.image[0][0] = static_cast<unsigned char>(id);
  return f;
}

MarkerFrameProcessor processorWithPoses(BodyPoseSource* poses) {
  auto detector = std::make_unique<testing::PixelIdDetector>();
  detector->pose_z_m = 2.0;  // 2 m along the optical axis, which points down
  perception::MarkerLocalizerParams p;
  p.bTc = perception::downwardCameraInBody();
  return MarkerFrameProcessor(perception::MarkerLocalizer(std::move(detector), p), poses);
}

TEST(MarkerFrameProcessor, FusesEachIdOverTheFramesIntoItsRunningMeanAndSpread) {
  SlidingBodyPoses poses;
  MarkerFrameProcessor processor = processorWithPoses(&poses);
  processor.process(frameWithId(4, 1.0));
  processor.process(frameWithId(9, 5.0));
  const FrameReport report = processor.process(frameWithId(4, 1.2));
  ASSERT_EQ(report.markers.size(), 1u);
  const MarkerReport& m = report.markers[0];
  ASSERT_TRUE(m.iTm.has_value());
  EXPECT_NEAR((*m.iTm)[0][3], 1.2, 1e-12);
  ASSERT_TRUE(m.fused.has_value());
  EXPECT_EQ(m.fused->observations, 2u);
  EXPECT_NEAR(m.fused->position.x(), 1.1, 1e-12);
  EXPECT_NEAR(m.fused->position.z(), 1.0, 1e-12);
  EXPECT_NEAR(m.fused->spread_m, 0.1, 1e-9);
  EXPECT_EQ(processor.fusion().runningMeans().size(), 2u);
  EXPECT_TRUE(processor.fusion().observations().empty());  // memory stays flat

  const nlohmann::json j = toJson(report, 1.5)["detections"][0]["fused"];
  EXPECT_EQ(j.size(), 3u);
  EXPECT_NEAR(j["position"][0].get<double>(), 1.1, 1e-12);
  EXPECT_NEAR(j["spread_m"].get<double>(), 0.1, 1e-9);
  EXPECT_TRUE(j["observations"].is_number_unsigned());
  EXPECT_EQ(j["observations"], 2u);
}

TEST(MarkerFrameProcessor, WithoutBodyPosesReportsDetectionsAndPosesOnly) {
  MarkerFrameProcessor processor = processorWithPoses(nullptr);
  const FrameReport report = processor.process(frameWithId(4, 1.0));
  EXPECT_FALSE(report.iTb.has_value());
  ASSERT_EQ(report.markers.size(), 1u);
  EXPECT_TRUE(report.markers[0].detection.cMo.has_value());
  EXPECT_FALSE(report.markers[0].iTm.has_value());
  EXPECT_FALSE(report.markers[0].fused.has_value());
  const nlohmann::json j = toJson(report, 0.0)["detections"][0];
  EXPECT_TRUE(j.contains("cTm"));
  EXPECT_FALSE(j.contains("iTm"));
  EXPECT_FALSE(j.contains("fused"));
}

}  // namespace
}  // namespace airground::live

#include "airground/perception/marker_localizer.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <opencv2/aruco.hpp>
#include <visp3/core/vpImageConvert.h>
#include <visp3/core/vpPoint.h>
#include <visp3/core/vpRxyzVector.h>

#include "airground/perception/frames.h"
#include "airground/perception/marker_detector_factory.h"
#include "airground/perception/robust_marker_detector.h"
#include "synthetic_marker_image.h"
#include "synthetic_marker_scene.h"

namespace airground::perception {
namespace {

constexpr double kSideM = 0.10;
constexpr double kFocalPx = 256.0;

CameraModel testCamera() { return pinholeCamera(kFocalPx, kFocalPx, 159.5, 119.5, 320, 240); }

/// Reports the detections it is scripted with, and remembers the side each detect() was given.
class ScriptedDetector : public MarkerDetector {
public:
  std::vector<MarkerDetection> scripted;
  std::vector<std::optional<MarkerSideRange>> sides_given;

protected:
  std::vector<MarkerDetection> detectMarkers(const vpImage<unsigned char>&) override {
    sides_given.push_back(std::nullopt);
    return scripted;
  }
  std::vector<MarkerDetection> detectMarkersOfSides(const vpImage<unsigned char>&,
                                                    const MarkerSideRange& expected_sides_px) override {
    sides_given.push_back(expected_sides_px);
    return scripted;
  }
};

MarkerDetection squareAt(double u, double v, double side_px, int id = 3) {
  MarkerDetection d;
  d.id = id;
  d.corners = {vpImagePoint(v, u), vpImagePoint(v, u + side_px), vpImagePoint(v + side_px, u + side_px),
               vpImagePoint(v + side_px, u)};
  return d;
}

std::array<vpImagePoint, 4> project(const vpHomogeneousMatrix& cMo, const CameraModel& camera) {
  std::array<vpImagePoint, 4> corners;
  const auto object = markerCornersInMarkerFrame(kSideM);
  for (std::size_t i = 0; i < 4; ++i) {
    vpPoint p(object[i][0], object[i][1], object[i][2]);
    p.track(cMo);
    corners[i] = normalizedToPixel(camera, p.get_x(), p.get_y());
  }
  return corners;
}

vpImage<unsigned char> blankImage() { return vpImage<unsigned char>(240, 320, 128); }

struct Scripted {
  MarkerLocalizer localizer;
  ScriptedDetector* detector;  // owned by the localizer
};

Scripted scriptedLocalizer(MarkerLocalizerParams params, std::vector<MarkerDetection> detections = {}) {
  auto detector = std::make_unique<ScriptedDetector>();
  detector->scripted = std::move(detections);
  ScriptedDetector* raw = detector.get();
  auto localizer = MarkerLocalizer::create(std::move(detector), std::move(params));
  EXPECT_TRUE(localizer.ok()) << localizer.error().message;
  return {std::move(*localizer), raw};
}

MarkerLocalizerParams posingParams() {
  MarkerLocalizerParams p;
  p.camera = testCamera();
  p.marker_side_m = kSideM;
  return p;
}

void expectSides(const std::optional<MarkerSideRange>& sides, double min_px, double max_px) {
  ASSERT_TRUE(sides.has_value());
  EXPECT_DOUBLE_EQ(sides->min_px, min_px);
  EXPECT_DOUBLE_EQ(sides->max_px, max_px);
}

TEST(MarkerLocalizer, ExpectedSideIsFocalTimesSideOverCameraHeight) {
  const Scripted s = scriptedLocalizer(posingParams());
  FrameContext frame;
  EXPECT_FALSE(s.localizer.expectedSides(frame).has_value());
  frame.camera_height_m = 1.28;
  expectSides(s.localizer.expectedSides(frame), 20.0, 20.0);  // 256 · 0.1 / 1.28
  frame.expected_side_range_px = MarkerSideRange{15.0, 30.0};  // a range wins over the height
  expectSides(s.localizer.expectedSides(frame), 15.0, 30.0);
  frame.expected_side_px = 31.0;  // and a given in pixels over both
  expectSides(s.localizer.expectedSides(frame), 31.0, 31.0);
  frame = FrameContext{};
  frame.camera_height_m = -1.0;  // no height, no a
  EXPECT_FALSE(s.localizer.expectedSides(frame).has_value());
  frame.expected_side_range_px = MarkerSideRange{30.0, 15.0};  // no range either
  EXPECT_FALSE(s.localizer.expectedSides(frame).has_value());
}

TEST(MarkerLocalizer, ExpectedSideUsesTheMeanFocalLengthOrTheOneGiven) {
  MarkerLocalizerParams p = posingParams();
  p.camera = pinholeCamera(250, 262, 159.5, 119.5, 320, 240);
  FrameContext frame;
  frame.camera_height_m = 2.0;
  expectSides(scriptedLocalizer(p).localizer.expectedSides(frame), 256.0 * kSideM / 2.0, 256.0 * kSideM / 2.0);
  p.focal_px = 300.0;
  expectSides(scriptedLocalizer(p).localizer.expectedSides(frame), 300.0 * kSideM / 2.0, 300.0 * kSideM / 2.0);
}

TEST(MarkerLocalizer, GivesTheOneDetectorEachFramesSide) {
  Scripted s = scriptedLocalizer(posingParams());
  const MarkerDetector* detector = &s.localizer.detector();
  const vpImage<unsigned char> I = blankImage();
  for (double z : {1.0, 2.0, 0.5}) {
    FrameContext frame;
    frame.camera_height_m = z;
    s.localizer.localize(I, frame);
  }
  FrameContext tilted;
  tilted.expected_side_range_px = MarkerSideRange{18.0, 33.0};
  s.localizer.localize(I, tilted);
  s.localizer.localize(I, FrameContext{});
  EXPECT_EQ(&s.localizer.detector(), detector);  // the same detector throughout, never rebuilt
  ASSERT_EQ(s.detector->sides_given.size(), 5u);
  expectSides(s.detector->sides_given[0], 25.6, 25.6);
  expectSides(s.detector->sides_given[1], 12.8, 12.8);
  expectSides(s.detector->sides_given[2], 51.2, 51.2);
  expectSides(s.detector->sides_given[3], 18.0, 33.0);
  EXPECT_FALSE(s.detector->sides_given[4].has_value());
}

// The robust detector given a at each call reads exactly what a detector built for that
// altitude reads, frame after frame, with the altitude changing.
TEST(MarkerLocalizer, PerCallSideFindsWhatADetectorBuiltForThatSideFinds) {
  const auto dictionary = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50);
  RobustMarkerDetectorParams built_params;
  built_params.dictionary = dictionary;
  built_params.marker_side_m = kSideM;
  built_params.focal_px = kFocalPx;
  built_params.altitude_m = 1.0;  // what the per-call detector is built with, then never used
  MarkerLocalizerParams params = posingParams();
  auto localizer = MarkerLocalizer::create(std::make_unique<RobustMarkerDetector>(built_params), params);
  ASSERT_TRUE(localizer.ok()) << localizer.error().message;

  std::mt19937_64 rng(11);
  int compared = 0;
  for (double z : {0.8, 1.3, 0.9, 1.7, 1.1}) {
    test::SceneOptions options;
    options.focal_px = kFocalPx;
    options.marker_side_m = kSideM;
    options.depth_min_m = options.depth_max_m = z;
    const test::Scene scene = test::renderScene(*dictionary, options, rng);
    vpImage<unsigned char> I;
    vpImageConvert::convert(scene.image, I);

    RobustMarkerDetectorParams for_z = built_params;
    for_z.altitude_m = z;
    RobustMarkerDetector built(for_z);
    built.detect(I);
    FrameContext frame;
    frame.camera_height_m = z;
    const std::vector<MarkerDetection> per_call = localizer->detect(I, frame);
    ASSERT_EQ(per_call.size(), built.detections().size()) << "z = " << z;
    for (std::size_t k = 0; k < per_call.size(); ++k) {
      EXPECT_EQ(per_call[k].id, built.detections()[k].id);
      EXPECT_EQ(per_call[k].bit_errors, built.detections()[k].bit_errors);
      for (int c = 0; c < 4; ++c) EXPECT_EQ(per_call[k].corners[c], built.detections()[k].corners[c]);
    }
    compared += static_cast<int>(per_call.size());

    // A range of sides given with the frame (a tilted view) reads what a detector built
    // for that range reads.
    const double a = kFocalPx * kSideM / z;
    RobustMarkerDetectorParams for_range = built_params;
    for_range.altitude_m.reset();
    for_range.side_range_px = MarkerSideRange{0.7 * a, 1.6 * a};
    RobustMarkerDetector built_range(for_range);
    built_range.detect(I);
    FrameContext ranged;
    ranged.expected_side_range_px = for_range.side_range_px;
    const std::vector<MarkerDetection> per_call_range = localizer->detect(I, ranged);
    ASSERT_EQ(per_call_range.size(), built_range.detections().size()) << "z = " << z;
    for (std::size_t k = 0; k < per_call_range.size(); ++k) {
      EXPECT_EQ(per_call_range[k].id, built_range.detections()[k].id);
      for (int c = 0; c < 4; ++c) EXPECT_EQ(per_call_range[k].corners[c], built_range.detections()[k].corners[c]);
    }
  }
  EXPECT_GE(compared, 10);  // the frames hold markers to compare
}

TEST(MarkerLocalizer, BaselineDetectorsTakeTheSideAsANoOp) {
  const auto dictionary = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50);
  const test::DrawnMarkers drawn = test::drawMarkerGrid(*dictionary, {1, 2, 3}, 40, 320, 120);
  DetectorChoice opencv;
  opencv.detector = "opencv";
  opencv.dictionary = "4X4_50";
  auto detector = makeMarkerDetector(opencv);
  ASSERT_TRUE(detector.ok());
  auto localizer = MarkerLocalizer::create(std::move(*detector), posingParams());
  ASSERT_TRUE(localizer.ok());
  const std::vector<MarkerDetection> without = localizer->detect(drawn.image, FrameContext{});
  FrameContext frame;
  frame.expected_side_px = 12.0;  // far from the 40 px drawn: the baseline does not care
  const std::vector<LocalizedMarker> with = localizer->localize(drawn.image, frame);
  ASSERT_EQ(without.size(), 3u);
  ASSERT_EQ(with.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(with[k].detection.id, without[k].id);
    for (int c = 0; c < 4; ++c) EXPECT_EQ(with[k].detection.corners[c], without[k].corners[c]);
    EXPECT_TRUE(with[k].detection.cMo.has_value());  // posed by the localizer
  }
}

TEST(MarkerLocalizer, DropsAMarkerWhoseMarginTheImageBorderCuts) {
  MarkerLocalizerParams p = posingParams();
  p.margin_over_side = 0.25;  // 5 px of margin around a 20 px square
  const std::vector<MarkerDetection> detections = {squareAt(4.0, 100.0, 20.0, 1), squareAt(6.0, 100.0, 20.0, 2),
                                                   squareAt(150.0, 216.0, 20.0, 3)};
  Scripted s = scriptedLocalizer(p, detections);
  const auto kept = s.localizer.localize(blankImage(), FrameContext{});
  // id 1: 4 px to the left border; id 3: 3 px to the bottom one (239 − 236).
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_EQ(kept[0].detection.id, 2);
  p.margin_inside_image = 0.5;  // half the margin inside is enough
  const auto half = scriptedLocalizer(p, detections).localizer.localize(blankImage(), FrameContext{});
  EXPECT_EQ(half.size(), 3u);
  p.margin_inside_image = 0.0;
  EXPECT_EQ(scriptedLocalizer(p, detections).localizer.localize(blankImage(), FrameContext{}).size(), 3u);
  p.margin_inside_image = 1.0;
  p.margin_over_side = 0.0;  // margin unknown: no gate
  EXPECT_EQ(scriptedLocalizer(p, detections).localizer.localize(blankImage(), FrameContext{}).size(), 3u);
}

TEST(MarkerLocalizer, PlacesAMarkerInTheInertialFrameThroughBodyAndCamera) {
  const CameraModel camera = testCamera();
  // The body 1.2 m up, yawed 30°, pitched a little; the camera looking down 5 cm ahead of it.
  const vpHomogeneousMatrix iTb(vpTranslationVector(2.0, -1.0, 1.2), vpRotationMatrix(vpRxyzVector(0.0, 0.05, 0.52)));
  const vpHomogeneousMatrix bTc = downwardCameraInBody(vpTranslationVector(0.05, 0.0, -0.03));
  // A marker on the floor, turned 100° about its normal, 0.2 m off the point below the body.
  const vpHomogeneousMatrix iTm(vpTranslationVector(2.1, -0.9, 0.0), vpRotationMatrix(vpRxyzVector(0.0, 0.0, 1.75)));
  const vpHomogeneousMatrix cTm = (iTb * bTc).inverse() * iTm;
  MarkerDetection d;
  d.id = 7;
  d.corners = project(cTm, camera);
  MarkerLocalizerParams p = posingParams();
  p.bTc = bTc;
  Scripted s = scriptedLocalizer(p, {d});
  FrameContext frame;
  frame.iTb = iTb;
  const auto located = s.localizer.localize(blankImage(), frame);
  ASSERT_EQ(located.size(), 1u);
  const LocalizedMarker& m = located[0];
  ASSERT_TRUE(m.detection.cMo.has_value());
  ASSERT_TRUE(m.iTm.has_value());
  for (unsigned r = 0; r < 3; ++r)
    for (unsigned c = 0; c < 4; ++c) {
      EXPECT_NEAR((*m.detection.cMo)[r][c], cTm[r][c], 1e-6) << r << "," << c;
      EXPECT_NEAR((*m.iTm)[r][c], iTm[r][c], 1e-6) << r << "," << c;
    }
  EXPECT_LT(m.detection.reprojection_error_px, 1e-6);
  double u = 0.0, v = 0.0;
  for (const vpImagePoint& c : d.corners) u += c.get_u() / 4, v += c.get_v() / 4;
  EXPECT_NEAR(m.distance_to_image_centre_px, std::hypot(u - 159.5, v - 119.5), 1e-9);
  const MarkerObservation o = m.observation();
  EXPECT_NEAR((o.position - Eigen::Vector3d(2.1, -0.9, 0.0)).norm(), 0.0, 1e-6);
  EXPECT_DOUBLE_EQ(o.distance_to_image_centre_px, m.distance_to_image_centre_px);

  // No body pose, or no BTC: posed, but not placed.
  EXPECT_FALSE(s.localizer.localize(blankImage(), FrameContext{})[0].iTm.has_value());
  EXPECT_FALSE(scriptedLocalizer(posingParams(), {d}).localizer.localize(blankImage(), frame)[0].iTm.has_value());
}

TEST(MarkerLocalizer, WithoutACameraKeepsTheDetectorsOwnPose) {
  MarkerDetection d = squareAt(100, 100, 20);
  d.cMo = vpHomogeneousMatrix(0.0, 0.0, 2.0, 0.0, 0.0, 0.0);  // 2 m along the optical axis
  MarkerLocalizerParams p;
  p.bTc = downwardCameraInBody();
  Scripted s = scriptedLocalizer(p, {d});
  FrameContext frame;
  frame.iTb = vpHomogeneousMatrix(1.0, 2.0, 3.0, 0.0, 0.0, 0.0);
  const auto located = s.localizer.localize(blankImage(), frame);
  ASSERT_EQ(located.size(), 1u);
  ASSERT_TRUE(located[0].iTm.has_value());
  EXPECT_NEAR((*located[0].iTm)[0][3], 1.0, 1e-12);
  EXPECT_NEAR((*located[0].iTm)[1][3], 2.0, 1e-12);
  EXPECT_NEAR((*located[0].iTm)[2][3], 1.0, 1e-12);  // 3 m up, 2 m down
  EXPECT_EQ(located[0].distance_to_image_centre_px, 0.0);
}

TEST(MarkerLocalizer, PlaceUsesTheSideItIsGiven) {
  const CameraModel camera = testCamera();
  const vpHomogeneousMatrix cTm(vpTranslationVector(0.05, 0.02, 1.0), vpRotationMatrix(vpRxyzVector(M_PI, 0.0, 0.0)));
  MarkerDetection d;
  d.corners = project(cTm, camera);  // a 0.1 m marker at 1 m
  const Scripted s = scriptedLocalizer(posingParams());
  const LocalizedMarker half = s.localizer.place(d, 0.05, FrameContext{});  // taken for 5 cm: half as far
  ASSERT_TRUE(half.detection.cMo.has_value());
  EXPECT_NEAR((*half.detection.cMo)[2][3], 0.5, 1e-6);
  MarkerDetection degenerate = d;
  degenerate.corners.fill(vpImagePoint(10, 10));
  degenerate.cMo = cTm;
  EXPECT_FALSE(s.localizer.place(degenerate, kSideM, FrameContext{}).detection.cMo.has_value());
}

TEST(MarkerLocalizer, CreateNamesTheBadParameter) {
  auto make = [](MarkerLocalizerParams p) {
    auto made = MarkerLocalizer::create(std::make_unique<ScriptedDetector>(), std::move(p));
    return made.ok() ? std::string() : made.error().message;
  };
  MarkerLocalizerParams p = posingParams();
  EXPECT_EQ(make(p), "");
  p.marker_side_m = -0.1;
  EXPECT_NE(make(p).find("marker_side_m"), std::string::npos);
  p = posingParams();
  p.margin_inside_image = std::nan("");
  EXPECT_NE(make(p).find("margin_inside_image"), std::string::npos);
  p = posingParams();
  p.focal_px = 0.0;
  EXPECT_NE(make(p).find("focal_px"), std::string::npos);
  auto none = MarkerLocalizer::create(nullptr, posingParams());
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.error().message.find("no detector"), std::string::npos);
}

}  // namespace
}  // namespace airground::perception

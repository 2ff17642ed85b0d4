#include "airground/perception/opencv_aruco_detector.h"

#include <gtest/gtest.h>
#include <opencv2/aruco.hpp>

#include "airground/perception/marker_dictionary.h"
#include "synthetic_marker_image.h"

namespace airground::perception {
namespace {

TEST(OpenCvArucoDetector, FindsDrawnMarkersWithTheirIdsAndCornersInOurOrder) {
  const auto dictionary = predefinedDictionary("4X4_50");
  ASSERT_TRUE(dictionary);
  const test::DrawnMarkers drawn = test::drawMarkerGrid(**dictionary, {3, 17, 42}, 60, 320, 240);
  OpenCvArucoDetector detector(*dictionary);
  ASSERT_TRUE(detector.detect(drawn.image));
  ASSERT_EQ(detector.detections().size(), 3u);
  ASSERT_EQ(detector.getNbObjects(), 3u);
  for (const MarkerDetection& d : detector.detections()) {
    const auto truth = drawn.corners.find(d.id);
    ASSERT_NE(truth, drawn.corners.end()) << "wrong id " << d.id;
    for (size_t c = 0; c < 4; ++c) {
      // Drawn on pixel boundaries: OpenCV's unrefined corners are within a pixel.
      EXPECT_NEAR(d.corners[c].get_u(), truth->second[c].get_u(), 1.0) << d.id << " corner " << c;
      EXPECT_NEAR(d.corners[c].get_v(), truth->second[c].get_v(), 1.0) << d.id << " corner " << c;
    }
  }
  EXPECT_EQ(detector.getMessage(0).rfind("id ", 0), 0u);
}

TEST(OpenCvArucoDetector, EmptyImageGivesNoDetection) {
  const auto dictionary = predefinedDictionary("4X4_50");
  ASSERT_TRUE(dictionary);
  OpenCvArucoDetector detector(*dictionary);
  vpImage<unsigned char> I(240, 320, 128);
  EXPECT_FALSE(detector.detect(I));
  EXPECT_EQ(detector.getNbObjects(), 0u);
}

TEST(OpenCvArucoDetector, PoseEstimationFillsDetectionsWhenSet) {
  const auto dictionary = predefinedDictionary("4X4_50");
  ASSERT_TRUE(dictionary);
  const test::DrawnMarkers drawn = test::drawMarkerGrid(**dictionary, {5}, 64, 320, 240);
  OpenCvArucoDetector detector(*dictionary);
  // A camera 1 m above the drawing with f = 640 px sees a 0.1 m marker as 64 px.
  detector.setPoseEstimation(pinholeCamera(640, 640, 159.5, 119.5, 320, 240), 0.1);
  ASSERT_TRUE(detector.detect(drawn.image));
  const MarkerDetection& d = detector.detections().front();
  ASSERT_TRUE(d.cMo);
  EXPECT_NEAR((*d.cMo)[2][3], 1.0, 0.03);
  EXPECT_NEAR((*d.cMo)[2][2], -1.0, 0.02);  // the marker faces the camera
  EXPECT_LT(d.reprojection_error_px, 1.0);
  detector.clearPoseEstimation();
  ASSERT_TRUE(detector.detect(drawn.image));
  EXPECT_FALSE(detector.detections().front().cMo);
}

}  // namespace
}  // namespace airground::perception

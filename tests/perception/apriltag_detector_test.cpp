// AprilTagMarkerDetector on ViSP's own real and rendered AprilTag images (Debian package
// visp-images-data), with the ground truth and tolerances of ViSP's test
// (modules/detection/test/apriltag-with-dataset/testAprilTag.cpp): corners within 0.5 px,
// poses within its per-tag thresholds. Our pose is marker_pose's (IPPE + VVS), not ViSP's.

#include "airground/perception/apriltag_detector.h"

#include <fstream>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <visp3/core/vpIoTools.h>
#include <visp3/core/vpPoseVector.h>
#include <visp3/io/vpImageIo.h>

#include "airground/perception/marker_pose.h"
#include "visp_images.h"

namespace airground::perception {
namespace {

using airground::test::vispImagesPath;
#define REQUIRE_VISP_DATA(path) AIRGROUND_REQUIRE_VISP_IMAGES(path)

// ViSP's order is ours reversed (BL, BR, TR, TL).
const vpImagePoint& vispCorner(const MarkerDetection& d, size_t k) { return d.corners[3 - k]; }

TEST(AprilTagFamily, AcceptsViSPAndOpenCvSpellings) {
  EXPECT_EQ(*aprilTagFamily("36h11"), vpDetectorAprilTag::TAG_36h11);
  EXPECT_EQ(*aprilTagFamily("tag25h9"), vpDetectorAprilTag::TAG_25h9);
  EXPECT_EQ(*aprilTagFamily("TAG_CIRCLE21h7"), vpDetectorAprilTag::TAG_CIRCLE21h7);
  const auto bad = aprilTagFamily("37h11");
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("'37h11'"), std::string::npos);
}

TEST(AprilTagFamily, BigFamiliesAreReadWhereViSPHasThemAndOtherwiseSaySo) {
  const auto big = aprilTagFamily("standard41h12");
#if defined(VISP_HAVE_APRILTAG_BIG_FAMILY)
  ASSERT_TRUE(big);
  EXPECT_EQ(*big, vpDetectorAprilTag::TAG_STANDARD41h12);
#else
  ASSERT_FALSE(big);
  EXPECT_NE(big.error().message.find("VISP_HAVE_APRILTAG_BIG_FAMILY"), std::string::npos) << big.error().message;
#endif
}

TEST(AprilTagMarkerDetector, RealImageMatchesViSPsRegressionGroundTruth) {
  const std::string image_path = vispImagesPath("AprilTag/AprilTag.pgm");
  REQUIRE_VISP_DATA(image_path);
  vpImage<unsigned char> I;
  vpImageIo::read(I, image_path);

  std::map<int, std::array<vpImagePoint, 4>> corners_truth;
  {
    std::ifstream file(vispImagesPath("AprilTag/ground_truth_detection.txt"));
    std::string message;
    double v[4], u[4];
    while (file >> message >> v[0] >> u[0] >> v[1] >> u[1] >> v[2] >> u[2] >> v[3] >> u[3]) {
      const int id = std::stoi(message.substr(message.rfind('_') + 1));
      // ViSP's truth is in AprilTag's pixel convention: shifted to ours, as the detector's corners.
      for (size_t k = 0; k < 4; ++k)
        corners_truth[id][k] = vpImagePoint(v[k] - kAprilTagPixelCentre, u[k] - kAprilTagPixelCentre);
    }
  }
  std::map<int, vpPoseVector> poses_truth;
  {
    std::ifstream file(vispImagesPath("AprilTag/ground_truth_pose.txt"));
    std::string message;
    double p[6];
    while (file >> message >> p[0] >> p[1] >> p[2] >> p[3] >> p[4] >> p[5]) {
      poses_truth[std::stoi(message.substr(message.rfind('_') + 1))] =
          vpPoseVector(p[0], p[1], p[2], p[3], p[4], p[5]);
    }
  }
  ASSERT_FALSE(corners_truth.empty());

  AprilTagMarkerDetector detector(vpDetectorAprilTag::TAG_36h11);
  detector.setPoseEstimation(pinholeCamera(615.1674805, 615.1675415, 312.1889954, 243.4373779),
                             0.053);
  ASSERT_TRUE(detector.detect(I));
  EXPECT_EQ(detector.detections().size(), corners_truth.size());
  for (const MarkerDetection& d : detector.detections()) {
    ASSERT_TRUE(corners_truth.count(d.id)) << "unexpected id " << d.id;
    for (size_t k = 0; k < 4; ++k) {
      EXPECT_NEAR(vispCorner(d, k).get_u(), corners_truth[d.id][k].get_u(), 0.5) << d.id;
      EXPECT_NEAR(vispCorner(d, k).get_v(), corners_truth[d.id][k].get_v(), 0.5) << d.id;
    }
    ASSERT_TRUE(d.cMo);
    const vpPoseVector pose(*d.cMo);
    double worst = 0.0;
    for (unsigned k = 0; k < 6; ++k) worst = std::max(worst, std::abs(pose[k] - poses_truth[d.id][k]));
    std::printf("AprilTag.pgm id %d: largest pose-vector difference %.5f (ViSP's tolerance 0.005)\n",
                d.id, worst);
    for (unsigned k = 0; k < 6; ++k)
      EXPECT_NEAR(pose[k], poses_truth[d.id][k], 0.005) << "id " << d.id << " component " << k;
  }
}

struct BenchmarkFamily {
  vpDetectorAprilTag::vpAprilTagFamily family;
  const char* file_stem;  ///< tag36_11
  double size_scale;      ///< inner-code side over outer side, as ViSP's test
};

/// The family's image, by its file stem (gtest prints the parameter with the test).
void PrintTo(const BenchmarkFamily& f, std::ostream* os) { *os << f.file_stem; }

class AprilTagBenchmark : public ::testing::TestWithParam<BenchmarkFamily> {};

TEST_P(AprilTagBenchmark, RenderedTagsMeetViSPsPoseAndCornerTolerances) {
  const BenchmarkFamily& f = GetParam();
  const std::string dir = "AprilTag/benchmark/640x480/";
  const std::string image_path = vispImagesPath(dir + f.file_stem + "_640x480.png");
  REQUIRE_VISP_DATA(image_path);
  vpImage<unsigned char> I;
  vpImageIo::read(I, image_path);

  std::map<int, vpHomogeneousMatrix> poses_truth;
  for (int id = 0; id < 5; ++id) {
    std::ifstream file(vispImagesPath(dir + "cMo_" + std::to_string(id) + ".txt"));
    poses_truth[id].load(file);
  }
  std::map<int, std::array<vpImagePoint, 4>> corners_truth;
  {
    std::ifstream file(vispImagesPath(dir + "corners_" + f.file_stem + ".txt"));
    int id = 0;
    double x[4], y[4];
    while (file >> id >> x[0] >> y[0] >> x[1] >> y[1] >> x[2] >> y[2] >> x[3] >> y[3]) {
      for (size_t k = 0; k < 4; ++k)
        corners_truth[id][k] = vpImagePoint(y[k] - kAprilTagPixelCentre, x[k] - kAprilTagPixelCentre);
    }
  }
  // ViSP's thresholds per tag id: RMS translation error (m) and RMS θu error (rad).
  const std::map<int, double> translation_thresh = {{0, 0.025}, {1, 0.09}, {2, 0.05},
                                                    {3, 0.13},  {4, 0.09}};
  const std::map<int, double> rotation_thresh = {{0, 0.04}, {1, 0.075}, {2, 0.07},
                                                 {3, 0.18}, {4, 0.13}};
  const CameraModel camera = pinholeCamera(700.0, 700.0, 320.0 - kAprilTagPixelCentre, 240.0 - kAprilTagPixelCentre, 640, 480);  // our pixel convention

  AprilTagMarkerDetector detector(f.family);
  ASSERT_TRUE(detector.detect(I));
  ASSERT_EQ(detector.detections().size(), 5u);
  std::set<int> ids;
  for (const MarkerDetection& d : detector.detections()) {
    ASSERT_TRUE(d.id >= 0 && d.id < 5) << d.id;
    ids.insert(d.id);
    for (size_t k = 0; k < 4; ++k) {
      EXPECT_NEAR(vispCorner(d, k).get_u(), corners_truth[d.id][k].get_u(), 0.5) << d.id;
      EXPECT_NEAR(vispCorner(d, k).get_v(), corners_truth[d.id][k].get_v(), 0.5) << d.id;
    }
    // Tags 3 and 4 are half the size of the others.
    const double side = 0.25 * (d.id >= 3 ? 0.5 : 1.0) * f.size_scale;
    const auto pose = estimateMarkerPose(d.corners, side, camera);
    ASSERT_TRUE(pose) << pose.error().message;
    const vpPoseVector p(pose->cMo);
    const vpPoseVector t(poses_truth[d.id]);
    double e_t = 0.0, e_r = 0.0;
    for (unsigned k = 0; k < 3; ++k) {
      e_t += (p[k] - t[k]) * (p[k] - t[k]) / 3.0;
      e_r += (p[k + 3] - t[k + 3]) * (p[k + 3] - t[k + 3]) / 3.0;
    }
    std::printf("%s id %d: translation error %.4f m (ViSP's threshold %.3f), rotation error "
                "%.4f rad (%.3f)\n",
                f.file_stem, d.id, std::sqrt(e_t), translation_thresh.at(d.id), std::sqrt(e_r),
                rotation_thresh.at(d.id));
    EXPECT_LT(std::sqrt(e_t), translation_thresh.at(d.id)) << "id " << d.id;
    EXPECT_LT(std::sqrt(e_r), rotation_thresh.at(d.id)) << "id " << d.id;
  }
  EXPECT_EQ(ids.size(), 5u);
}

// The families ViSP's Debian build has (no big families: VISP_HAVE_APRILTAG_BIG_FAMILY unset).
INSTANTIATE_TEST_SUITE_P(
    ViSPImages, AprilTagBenchmark,
    ::testing::Values(BenchmarkFamily{vpDetectorAprilTag::TAG_16h5, "tag16_05", 6.0 / 8},
                      BenchmarkFamily{vpDetectorAprilTag::TAG_25h9, "tag25_09", 7.0 / 9},
                      BenchmarkFamily{vpDetectorAprilTag::TAG_36h11, "tag36_11", 8.0 / 10},
                      BenchmarkFamily{vpDetectorAprilTag::TAG_CIRCLE21h7, "tag21_07", 5.0 / 9}),
    [](const ::testing::TestParamInfo<BenchmarkFamily>& info) {
      return std::string(info.param.file_stem);
    });

}  // namespace
}  // namespace airground::perception

// The robust detector on real photos, against the classic one: on every photo, every marker
// OpenCV's cv::aruco::detectMarkers finds, the robust detector finds too, with corners within
// 1 px of OpenCV's; on ViSP's AprilTag benchmark (rendered from real tag images, with ground
// truth), its corners are within 0.5 px of the truth. The photos come from Debian's data and
// documentation packages (visp-images-data, opencv-doc), which scripts/install-deps.sh
// installs; a missing photo fails the test rather than skipping it.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include <visp3/core/vpImageConvert.h>
#include <visp3/core/vpIoTools.h>

#include "airground/perception/apriltag_detector.h"
#include "airground/perception/image_file.h"
#include "airground/perception/marker_detector_factory.h"
#include "airground/perception/marker_dictionary.h"
#include "airground/perception/robust_marker_detector.h"
#include "dim_image.h"
#include "visp_images.h"

namespace airground::perception {
namespace {

constexpr const char* kOpenCvDocImages = "/usr/share/doc/opencv-doc/opencv4/html/";

struct Photo {
  std::string path;        ///< absolute
  std::string dictionary;  ///< as --dict takes it
};

std::vector<MarkerDetection> detectWith(const std::string& detector, const Photo& photo,
                                        const vpImage<unsigned char>& I) {
  DetectorChoice choice;
  choice.detector = detector;
  choice.dictionary = photo.dictionary;
  auto made = makeMarkerDetector(choice);
  EXPECT_TRUE(made.ok()) << made.error().message;
  if (!made.ok()) return {};
  (*made)->detect(I);
  return (*made)->detections();
}

// Largest distance between corresponding corners, in pixels.
double largestCornerDistance(const MarkerDetection& a, const std::array<vpImagePoint, 4>& b) {
  double worst = 0.0;
  for (int k = 0; k < 4; ++k) worst = std::max(worst, vpImagePoint::distance(a.corners[k], b[k]));
  return worst;
}

// RMS distance between corresponding corners, in pixels.
double cornerRmsDistance(const MarkerDetection& a, const std::array<vpImagePoint, 4>& b) {
  double sum = 0.0;
  for (int k = 0; k < 4; ++k) sum += vpImagePoint::sqrDistance(a.corners[k], b[k]);
  return std::sqrt(sum / 4.0);
}

/// compare_corners: the robust corners must agree with OpenCV's to 1 px RMS per marker. Off
/// where the photo has ground truth: there the robust corners are checked against the
/// truth (0.5 px), and OpenCV's own error is what a comparison with them would measure.
void expectRobustFindsWhatOpenCvFindsIn(const Photo& photo, const vpImage<unsigned char>& image, int at_least,
                                        bool compare_corners = true) {
  const std::vector<MarkerDetection> classic = detectWith("opencv", photo, image);
  const std::vector<MarkerDetection> robust = detectWith("robust", photo, image);
  // The photo holds what it is here for: a test on a photo OpenCV reads nothing in checks nothing.
  EXPECT_GE(static_cast<int>(classic.size()), at_least) << photo.path;
  for (const MarkerDetection& c : classic) {
    const auto same = std::find_if(robust.begin(), robust.end(), [&](const MarkerDetection& r) {
      return r.id == c.id && largestCornerDistance(r, c.corners) < 0.5 * vpImagePoint::distance(c.corners[0], c.corners[2]);
    });
    ASSERT_NE(same, robust.end()) << photo.path << ": robust misses id " << c.id;
    // OpenCV's corners are contour pixels (no refinement), each up to about a pixel off
    // the edges' true corner (0.6 px inside on the paper preset); the robust ones are fitted
    // edges: they agree to 1 px RMS per marker.
    const double rms = cornerRmsDistance(*same, c.corners);
    std::printf("%s id %d: corner RMS distance robust-opencv %.2f px (largest %.2f)\n", photo.path.c_str(), c.id,
                rms, largestCornerDistance(*same, c.corners));
    if (compare_corners) {
      EXPECT_LT(rms, 1.0) << photo.path << " id " << c.id;
    }
  }
  // No id the classic detector did not read, either: in these photos OpenCV reads every
  // marker there is, so another id would be a false positive.
  for (const MarkerDetection& r : robust) {
    EXPECT_TRUE(std::any_of(classic.begin(), classic.end(), [&](const MarkerDetection& c) { return c.id == r.id; }))
        << photo.path << ": robust reads id " << r.id << ", which OpenCV does not";
  }
}

vpImage<unsigned char> readPhoto(const Photo& photo) {
  EXPECT_TRUE(vpIoTools::checkFilename(photo.path))
      << photo.path << " not found: install the package scripts/install-deps.sh names";
  auto image = readGreyImage(photo.path);
  EXPECT_TRUE(image.ok()) << image.error().message;
  return image.ok() ? *image : vpImage<unsigned char>();
}

void expectRobustFindsWhatOpenCvFinds(const Photo& photo, int at_least, bool compare_corners = true) {
  const vpImage<unsigned char> image = readPhoto(photo);
  ASSERT_GT(image.getSize(), 0u);
  expectRobustFindsWhatOpenCvFindsIn(photo, image, at_least, compare_corners);
}

TEST(RealPhotos, ObliqueSheetOfSixMarkersFromOpenCvsTutorial) {
  expectRobustFindsWhatOpenCvFinds({std::string(kOpenCvDocImages) + "singlemarkersoriginal.jpg", "6X6_250"}, 6);
}

// Reading a small marker on its sharpened cell means (MarkerDecoderParams) stands on a model
// of the blur. These photos hold no marker of the dictionary (a plot's legend, two
// screenshots, a wooden board, a ChArUco board on a screen), yet in each the sharpened cells
// of a candidate read as a code: without checking the model against the cells as sampled
// (max_sharpened_fit_residual, min_sharpened_mixing), the robust detector reads a false
// marker in every one.
TEST(RealPhotos, SharpenedReadsOfSmallCodesDoNotMakeMarkersOfNoise) {
  const std::string examples = "/usr/share/doc/opencv-doc/examples/data/";
  const std::vector<Photo> photos{{std::string(kOpenCvDocImages) + "plane_viz.png", "4X4_50"},
                                  {std::string(kOpenCvDocImages) + "xcode_hello_ios_frameworks_add_dependencies.png", "4X4_50"},
                                  {std::string(kOpenCvDocImages) + "android_package_7zip.png", "ARUCO_ORIGINAL"},
                                  {std::string(kOpenCvDocImages) + "screen_charuco.jpg", "ARUCO_ORIGINAL"},
                                  {examples + "board.jpg", "ARUCO_ORIGINAL"}};
  for (const Photo& photo : photos) {
    const vpImage<unsigned char> image = readPhoto(photo);
    ASSERT_GT(image.getSize(), 0u);
    for (const MarkerDetection& d : detectWith("robust", photo, image)) {
      ADD_FAILURE() << photo.path << ": robust reads " << photo.dictionary << " id " << d.id;
    }
    // The same detector without the check: the photo does make the sharpening read.
    auto dictionary = predefinedDictionary(photo.dictionary);
    ASSERT_TRUE(dictionary.ok());
    RobustMarkerDetectorParams unchecked;
    unchecked.dictionary = *dictionary;
    unchecked.decoder.max_sharpened_fit_residual = std::numeric_limits<double>::infinity();
    unchecked.decoder.min_sharpened_mixing = -std::numeric_limits<double>::infinity();
    cv::Mat grey;
    vpImageConvert::convert(image, grey);
    EXPECT_FALSE(RobustMarkerDetector(unchecked).detectOnGrey(grey).empty()) << photo.path;
  }
}

TEST(RealPhotos, LargeCleanPrintOfSixMarkersFromOpenCvsTutorial) {
  // 2200×1700, markers of about 400 px: beyond any fixed side range.
  expectRobustFindsWhatOpenCvFinds({std::string(kOpenCvDocImages) + "singlemarkerssource.png", "6X6_250"}, 6);
}

// A dim or hazy scene: the photos with their contrast cut to a tenth about mid-grey
// (g' = 128 + (g - 128) / 10), where the tutorial sheet's black and white are some 20 grey
// levels apart. The classic pipeline's thresholds (7 levels under the local mean) and its
// decoder (the cells' standard deviation at least 5 levels) still read its markers there;
// the robust one must read them too. OpenCV's corners, contour pixels, wander at that
// contrast (up to 1.2 px RMS from the robust ones): the robust corners are compared with
// their own at full contrast instead.
TEST(RealPhotos, RobustFindsWhatOpenCvFindsWithTheContrastCutToATenth) {
  const std::vector<std::pair<Photo, int>> photos = {
      {{std::string(kOpenCvDocImages) + "singlemarkersoriginal.jpg", "6X6_250"}, 6},
      {{std::string(kOpenCvDocImages) + "board.jpg", "6X6_250"}, 30}};
  for (const auto& [photo, at_least] : photos) {
    const vpImage<unsigned char> full = readPhoto(photo);
    ASSERT_GT(full.getSize(), 0u);
    vpImage<unsigned char> dim = full;
    airground::test::scaleContrastAboutMidGrey(dim, 0.1);
    expectRobustFindsWhatOpenCvFindsIn(photo, dim, at_least, false);
    const std::vector<MarkerDetection> at_full = detectWith("robust", photo, full);
    for (const MarkerDetection& d : detectWith("robust", photo, dim)) {
      const auto same = std::find_if(at_full.begin(), at_full.end(), [&](const MarkerDetection& f) { return f.id == d.id; });
      ASSERT_NE(same, at_full.end()) << photo.path << ": id " << d.id << " read only at low contrast";
      const double rms = cornerRmsDistance(d, same->corners);
      std::printf("%s id %d: corner RMS distance, a tenth of the contrast to full contrast, %.2f px\n",
                  photo.path.c_str(), d.id, rms);
      EXPECT_LT(rms, 1.0) << photo.path << " id " << d.id;
    }
  }
}

// ViSP's AprilTag images: tags 17-60° from the line of sight. The 640×480 benchmark and
// AprilTag.pgm have ground truth (checked below), the 1920×1080 benchmark has none.
TEST(ViSPAprilTagImages, RobustFindsEveryTagOpenCvFindsAt640x480) {
  const std::string path = airground::test::vispImagesPath("AprilTag/benchmark/640x480/tag36_11_640x480.png");
  AIRGROUND_REQUIRE_VISP_IMAGES(path);
  expectRobustFindsWhatOpenCvFinds({path, "APRILTAG_36h11"}, 5, false);
}

TEST(ViSPAprilTagImages, RobustFindsEveryTagOpenCvFindsAt1920x1080WithCornersWithin1Px) {
  const std::string path = airground::test::vispImagesPath("AprilTag/benchmark/1920x1080/tag36_11_1920x1080.png");
  AIRGROUND_REQUIRE_VISP_IMAGES(path);
  expectRobustFindsWhatOpenCvFinds({path, "APRILTAG_36h11"}, 5);
}

TEST(ViSPAprilTagImages, RobustFindsEveryTagOpenCvFindsInTheRealPhoto) {
  const std::string path = airground::test::vispImagesPath("AprilTag/AprilTag.pgm");
  AIRGROUND_REQUIRE_VISP_IMAGES(path);
  expectRobustFindsWhatOpenCvFinds({path, "APRILTAG_36h11"}, 10, false);
}

// The paper's baseline [9] as the ArUco of 2014 ran it (aruco2014: one 7-pixel threshold
// window) is a working classic detector on real photos, not a crippled one: it reads every
// marker OpenCV 4.6's defaults read in the tutorial photos and ViSP's real AprilTag photo.
TEST(RealPhotos, TheAruco2014BaselineReadsEveryMarkerOpenCvReads) {
  const std::vector<std::pair<Photo, int>> photos = {
      {{std::string(kOpenCvDocImages) + "singlemarkersoriginal.jpg", "6X6_250"}, 6},
      {{std::string(kOpenCvDocImages) + "board.jpg", "6X6_250"}, 30},
      {{airground::test::vispImagesPath("AprilTag/AprilTag.pgm"), "APRILTAG_36h11"}, 10}};
  for (const auto& [photo, at_least] : photos) {
    ASSERT_TRUE(vpIoTools::checkFilename(photo.path)) << photo.path << " not found";
    auto image = readGreyImage(photo.path);
    ASSERT_TRUE(image.ok()) << image.error().message;
    const std::vector<MarkerDetection> classic = detectWith("opencv", photo, *image);
    const std::vector<MarkerDetection> baseline = detectWith("aruco2014", photo, *image);
    EXPECT_GE(static_cast<int>(classic.size()), at_least) << photo.path;
    for (const MarkerDetection& c : classic)
      EXPECT_TRUE(std::any_of(baseline.begin(), baseline.end(), [&](const MarkerDetection& b) { return b.id == c.id; }))
          << photo.path << ": aruco2014 misses id " << c.id;
  }
}

// The robust corners against ViSP's truth, as a set: the two conventions start at different
// corners (OpenCV's AprilTag dictionaries read the code turned against AprilTag's own).
void expectCornersNearTruth(const std::vector<MarkerDetection>& robust,
                            const std::map<int, std::array<vpImagePoint, 4>>& truth, double limit_px) {
  ASSERT_FALSE(truth.empty());
  int matched = 0;
  for (const auto& [tag, corners] : truth) {
    const auto d = std::find_if(robust.begin(), robust.end(), [&](const MarkerDetection& r) { return r.id == tag; });
    if (d == robust.end()) {
      ADD_FAILURE() << "tag " << tag << " not found";
      continue;
    }
    double worst = 0.0;
    for (const vpImagePoint& t : corners) {
      double nearest = 1e30;
      for (const vpImagePoint& c : d->corners) nearest = std::min(nearest, vpImagePoint::distance(c, t));
      worst = std::max(worst, nearest);
    }
    std::printf("tag %d: largest corner distance to the truth %.3f px\n", tag, worst);
    EXPECT_LT(worst, limit_px) << "tag " << tag;
    ++matched;
  }
  EXPECT_EQ(matched, static_cast<int>(truth.size()));
}

TEST(ViSPAprilTagImages, RobustCornersWithinHalfAPixelOfTheTruthInTheRealPhoto) {
  const std::string path = airground::test::vispImagesPath("AprilTag/AprilTag.pgm");
  AIRGROUND_REQUIRE_VISP_IMAGES(path);
  // ground_truth_detection.txt: "Tag_N v0 u0 v1 u1 v2 u2 v3 u3" per tag, AprilTag's convention.
  std::map<int, std::array<vpImagePoint, 4>> truth;
  std::ifstream file(airground::test::vispImagesPath("AprilTag/ground_truth_detection.txt"));
  std::string message;
  double v[4], u[4];
  while (file >> message >> v[0] >> u[0] >> v[1] >> u[1] >> v[2] >> u[2] >> v[3] >> u[3]) {
    const int id = std::stoi(message.substr(message.rfind('_') + 1));
    for (int k = 0; k < 4; ++k) truth[id][k] = vpImagePoint(v[k] - kAprilTagPixelCentre, u[k] - kAprilTagPixelCentre);
  }
  const Photo photo{path, "APRILTAG_36h11"};
  auto image = readGreyImage(photo.path);
  ASSERT_TRUE(image.ok()) << image.error().message;
  expectCornersNearTruth(detectWith("robust", photo, *image), truth, 0.5);
}

TEST(ViSPAprilTagImages, RobustCornersWithinHalfAPixelOfTheTruthAt640x480) {
  const std::string dir = airground::test::vispImagesPath("AprilTag/benchmark/640x480");
  AIRGROUND_REQUIRE_VISP_IMAGES(dir);
  // corners_tag36_11.txt: per tag, its id and four corners (u v), in AprilTag's convention.
  std::map<int, std::array<vpImagePoint, 4>> truth;
  std::ifstream file(dir + "/corners_tag36_11.txt");
  int id = 0;
  while (file >> id) {
    double u = 0.0, v = 0.0;
    for (int k = 0; k < 4 && file >> u >> v; ++k)
      truth[id][k] = vpImagePoint(v - kAprilTagPixelCentre, u - kAprilTagPixelCentre);
  }
  const Photo photo{dir + "/tag36_11_640x480.png", "APRILTAG_36h11"};
  auto image = readGreyImage(photo.path);
  ASSERT_TRUE(image.ok()) << image.error().message;
  expectCornersNearTruth(detectWith("robust", photo, *image), truth, 0.5);
}

}  // namespace
}  // namespace airground::perception

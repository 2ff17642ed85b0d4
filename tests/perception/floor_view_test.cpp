#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include <visp3/core/vpImagePoint.h>
#include <visp3/core/vpMeterPixelConversion.h>
#include <visp3/core/vpPixelMeterConversion.h>
#include <visp3/core/vpRxyzVector.h>

#include "airground/perception/floor_view.h"

namespace airground::perception {
namespace {

// A camera at (x, y, h) looking down (C's z = −I's z), then pitched about its x axis.
vpHomogeneousMatrix cameraOverFloor(double h, double pitch_deg) {
  const vpRotationMatrix down(vpRxyzVector(M_PI, 0.0, 0.0));
  const vpRotationMatrix pitch(vpRxyzVector(pitch_deg * M_PI / 180.0, 0.0, 0.0));
  return vpHomogeneousMatrix(vpTranslationVector(0.3, -0.2, h), down * pitch);
}

TEST(FloorView, LookingStraightDownEveryPixelIsAtTheHeight) {
  const vpCameraParameters cam(256.0, 256.0, 159.5, 119.5);
  const vpHomogeneousMatrix iTc = cameraOverFloor(1.2, 0.0);
  for (double u : {0.0, 100.0, 319.0})
    for (double v : {0.0, 200.0}) {
      const auto z = floorDepthAt(cam, iTc, u, v);
      ASSERT_TRUE(z.has_value());
      EXPECT_NEAR(*z, 1.2, 1e-12);
    }
  // The paper's a = f·d/z, a single side.
  const auto range = floorSideRange(cam, iTc, 0.1, {320, 240});
  ASSERT_TRUE(range.has_value());
  EXPECT_NEAR(range->min_px, 256.0 * 0.1 / 1.2, 1e-9);
  EXPECT_NEAR(range->max_px, 256.0 * 0.1 / 1.2, 1e-9);
}

TEST(FloorView, DepthIsThatOfTheFloorPointThePixelSees) {
  const vpCameraParameters cam(300.0, 310.0, 160.0, 120.0);
  const vpHomogeneousMatrix iTc = cameraOverFloor(1.5, 25.0);
  const vpHomogeneousMatrix cTi = iTc.inverse();
  // Floor points projected into the image: their depth comes back.
  for (double X : {-0.4, 0.0, 0.5})
    for (double Y : {-0.6, 0.1}) {
      const vpColVector p = cTi * vpColVector{X, Y, 0.0, 1.0};
      double u = 0.0, v = 0.0;
      vpMeterPixelConversion::convertPoint(cam, p[0] / p[2], p[1] / p[2], u, v);
      const auto z = floorDepthAt(cam, iTc, u, v);
      ASSERT_TRUE(z.has_value());
      EXPECT_NEAR(*z, p[2], 1e-9);
    }
}

TEST(FloorView, ATiltedCameraSeesARangeOfSidesAroundTheStraightDownOne) {
  const vpCameraParameters cam(256.0, 256.0, 159.5, 119.5);
  const auto range = floorSideRange(cam, cameraOverFloor(1.0, 25.0), 0.1, {320, 240});
  ASSERT_TRUE(range.has_value());
  // The far image edge sees the floor farther than the height, the near edge nearer.
  EXPECT_LT(range->min_px, 25.6 * 0.8);
  EXPECT_GT(range->max_px, 25.6);
}

// Mean image side of a square of side d lying on the floor, centred at (X, Y), turned by
// `turn` about the floor's normal.
double meanSideOnFloor(const vpCameraParameters& cam, const vpHomogeneousMatrix& iTc, double X, double Y,
                       double d, double turn) {
  const vpHomogeneousMatrix cTi = iTc.inverse();
  std::vector<vpImagePoint> corners;
  for (int k = 0; k < 4; ++k) {
    const double a = turn + k * M_PI / 2.0 + M_PI / 4.0;
    const vpColVector p_i{X + d / std::sqrt(2.0) * std::cos(a), Y + d / std::sqrt(2.0) * std::sin(a), 0.0, 1.0};
    const vpColVector p_c = cTi * p_i;
    vpImagePoint ip;
    vpMeterPixelConversion::convertPoint(cam, p_c[0] / p_c[2], p_c[1] / p_c[2], ip);
    corners.push_back(ip);
  }
  double perimeter = 0.0;
  for (int k = 0; k < 4; ++k) perimeter += vpImagePoint::distance(corners[k], corners[(k + 1) % 4]);
  return perimeter / 4.0;
}

TEST(FloorView, TheRangeHoldsEveryMarkerOnTheFloorInViewForeshortenedAtAnyTurn) {
  const vpCameraParameters cam(256.0, 256.0, 159.5, 119.5);
  const vpHomogeneousMatrix iTc = cameraOverFloor(1.0, 35.0);
  const auto range = floorSideRange(cam, iTc, 0.1, {320, 240});
  ASSERT_TRUE(range.has_value());
  double z_max = 0.0;
  for (double u : {0.0, 319.0})
    for (double v : {0.0, 239.0}) z_max = std::max(z_max, *floorDepthAt(cam, iTc, u, v));
  double smallest = 1e9, largest = 0.0;
  for (double u = 0.0; u <= 319.0; u += 319.0 / 8)
    for (double v = 0.0; v <= 239.0; v += 239.0 / 8) {
      // The floor point the pixel sees.
      double x = 0.0, y = 0.0;
      vpPixelMeterConversion::convertPoint(cam, u, v, x, y);
      const double Z = *floorDepthAt(cam, iTc, u, v);
      const vpColVector p_i = iTc * vpColVector{x * Z, y * Z, Z, 1.0};
      for (double turn = 0.0; turn < M_PI / 2.0; turn += M_PI / 24.0) {
        const double side = meanSideOnFloor(cam, iTc, p_i[0], p_i[1], 0.1, turn);
        smallest = std::min(smallest, side);
        largest = std::max(largest, side);
        EXPECT_GE(side, range->min_px * 0.995) << u << "," << v << " turn " << turn;
        EXPECT_LE(side, range->max_px * 1.005) << u << "," << v << " turn " << turn;
      }
    }
  // Tight: the range's ends are sides some marker in view has.
  EXPECT_NEAR(smallest, range->min_px, 0.01 * range->min_px);
  EXPECT_NEAR(largest, range->max_px, 0.01 * range->max_px);
  // The depths alone miss the foreshortening: the farthest marker, turned along the slope,
  // is smaller than f·d/Z_max.
  EXPECT_LT(smallest, 0.97 * 256.0 * 0.1 / z_max);
}

TEST(FloorView, PixelsAboveTheHorizonOrACameraUnderTheFloorSeeNoFloor) {
  const vpCameraParameters cam(256.0, 256.0, 159.5, 119.5);
  // Pitched by 80°: the top rows (24° above the axis) look above the horizon.
  EXPECT_FALSE(floorDepthAt(cam, cameraOverFloor(1.0, 80.0), 159.5, 0.0).has_value());
  EXPECT_TRUE(floorDepthAt(cam, cameraOverFloor(1.0, 80.0), 159.5, 239.0).has_value());
  EXPECT_FALSE(floorSideRange(cam, cameraOverFloor(-0.5, 0.0), 0.1, {320, 240}).has_value());
}

}  // namespace
}  // namespace airground::perception

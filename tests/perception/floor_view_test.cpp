#include <gtest/gtest.h>

#include <cmath>

#include <visp3/core/vpMeterPixelConversion.h>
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

TEST(FloorView, PixelsAboveTheHorizonOrACameraUnderTheFloorSeeNoFloor) {
  const vpCameraParameters cam(256.0, 256.0, 159.5, 119.5);
  // Pitched by 80°: the top rows (24° above the axis) look above the horizon.
  EXPECT_FALSE(floorDepthAt(cam, cameraOverFloor(1.0, 80.0), 159.5, 0.0).has_value());
  EXPECT_TRUE(floorDepthAt(cam, cameraOverFloor(1.0, 80.0), 159.5, 239.0).has_value());
  EXPECT_FALSE(floorSideRange(cam, cameraOverFloor(-0.5, 0.0), 0.1, {320, 240}).has_value());
}

}  // namespace
}  // namespace airground::perception

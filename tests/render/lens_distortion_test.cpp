#include <gtest/gtest.h>

#include "airground/render/lens_distortion.h"
#include "airground/render/synthetic_frames.h"

namespace airground::render {
namespace {

constexpr unsigned kWidth = 320, kHeight = 240;
constexpr double kF = 256.0, kU0 = 159.5, kV0 = 119.5;

// kud over the presets' range (stress: 0.05) and its barrel-distortion mirror.
const double kKuds[] = {-0.05, -0.02, 0.02, 0.05};

TEST(LensDistortion, FittedKduRoundTripIsWellBelowATwentiethOfAPixelOverTheImage) {
  for (double kud : kKuds) {
    const auto e = distortionRoundTrip(cameraWithFittedKdu(kF, kF, kU0, kV0, kud, kWidth, kHeight), kWidth, kHeight);
    EXPECT_LT(e.rms_px, 0.05) << "kud " << kud;
  }
}

TEST(LensDistortion, FittedKduInvertsKudBetterThanFirstOrderKdu) {
  for (double kud : kKuds) {
    const auto fitted = distortionRoundTrip(cameraWithFittedKdu(kF, kF, kU0, kV0, kud, kWidth, kHeight), kWidth, kHeight);
    const auto first_order = distortionRoundTrip(vpCameraParameters(kF, kF, kU0, kV0, kud, -kud), kWidth, kHeight);
    EXPECT_LT(fitted.rms_px, 0.5 * first_order.rms_px) << "kud " << kud;
    EXPECT_LT(fitted.max_px, first_order.max_px) << "kud " << kud;
  }
}

TEST(LensDistortion, NoKudGivesAPinholeCamera) {
  EXPECT_EQ(fitInverseKdu(kF, kF, kU0, kV0, 0.0, kWidth, kHeight), 0.0);
  EXPECT_EQ(cameraWithFittedKdu(kF, kF, kU0, kV0, 0.0, kWidth, kHeight).get_projModel(),
            vpCameraParameters::perspectiveProjWithoutDistortion);
}

TEST(LensDistortion, StressPresetCameraCarriesTheFittedKdu) {
  const PresetParams p = presetParams(Preset::Stress);
  ASSERT_NE(p.kud, 0.0);
  const vpCameraParameters cam = presetCamera(p);
  EXPECT_EQ(cam.get_kud(), p.kud);
  EXPECT_EQ(cam.get_kdu(), fitInverseKdu(p.focal_px, p.focal_px, cam.get_u0(), cam.get_v0(), p.kud, p.width, p.height));
  EXPECT_NE(cam.get_kdu(), -p.kud);
}

}  // namespace
}  // namespace airground::render

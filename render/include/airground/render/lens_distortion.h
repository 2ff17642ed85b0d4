#pragma once
// ViSP's radial distortion has two independent coefficients: kud maps undistorted metres to
// distorted pixels (vpMeterPixelConversion: u = u0 + px·x·(1 + kud·r²), r² = x² + y²) and
// kdu maps distorted pixels back to metres (vpPixelMeterConversion:
// x = (u − u0)/px · (1 + kdu·r_d²)). Neither is the exact inverse of the other. The renderer
// distorts with kud and inverts it exactly (pixelToRay); whoever undistorts detections
// through ViSP uses kdu, so a dataset's kdu must be the best inverse of its kud, not the
// first-order kdu = −kud (≈ 0.5 px off at the corners of 320×240, f = 256, kud = 0.05).

#include <visp3/core/vpCameraParameters.h>

namespace airground::render {

/// The kdu that best inverts `kud` over a width×height image: least squares, over the
/// image's pixels (every `step`-th one when the image is large), of the gap between ViSP's
/// kdu undistortion and the exact inverse of kud (Newton), in normalised coordinates.
/// Returns 0 when kud is 0.
double fitInverseKdu(double px, double py, double u0, double v0, double kud, unsigned width,
                     unsigned height);

/// A camera with ViSP's kud/kdu model whose kdu is fitInverseKdu(kud); without distortion
/// when kud is 0.
vpCameraParameters cameraWithFittedKdu(double px, double py, double u0, double v0, double kud,
                                       unsigned width, unsigned height);

/// How far ViSP's round trip distort(undistort(p)) — kdu then kud — lands from each pixel p
/// of a width×height image.
struct DistortionRoundTrip {
  double rms_px = 0.0, max_px = 0.0;
};
DistortionRoundTrip distortionRoundTrip(const vpCameraParameters& cam, unsigned width,
                                        unsigned height);

}  // namespace airground::render

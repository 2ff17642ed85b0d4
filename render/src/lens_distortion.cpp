#include "airground/render/lens_distortion.h"

#include <algorithm>
#include <cmath>

#include <visp3/core/vpMeterPixelConversion.h>
#include <visp3/core/vpPixelMeterConversion.h>

#include "airground/render/scene_renderer.h"

namespace airground::render {
namespace {

/// Pixel stride that keeps the fit to about 10^5 samples on large images.
unsigned sampleStep(unsigned width, unsigned height) {
  const double n = static_cast<double>(width) * height;
  return std::max(1u, static_cast<unsigned>(std::ceil(std::sqrt(n / 1e5))));
}

}  // namespace

double fitInverseKdu(double px, double py, double u0, double v0, double kud, unsigned width,
                     unsigned height) {
  if (kud == 0.0) return 0.0;
  const vpCameraParameters cam(px, py, u0, v0, kud, 0.0);
  // ViSP undistorts x = xd·(1 + kdu·rd²): linear in kdu, so the least-squares kdu is
  // Σ (x − xd)·xd·rd² / Σ xd²·rd⁴ over both coordinates of every sample.
  double num = 0.0, den = 0.0;
  const unsigned step = sampleStep(width, height);
  for (unsigned r = 0; r < height; r += step)
    for (unsigned c = 0; c < width; c += step) {
      const double xd = (c - u0) / px, yd = (r - v0) / py, rd2 = xd * xd + yd * yd;
      double x, y;
      pixelToRay(cam, c, r, x, y);
      num += ((x - xd) * xd + (y - yd) * yd) * rd2;
      den += (xd * xd + yd * yd) * rd2 * rd2;
    }
  return den > 0.0 ? num / den : -kud;
}

vpCameraParameters cameraWithFittedKdu(double px, double py, double u0, double v0, double kud,
                                       unsigned width, unsigned height) {
  if (kud == 0.0) return vpCameraParameters(px, py, u0, v0);
  return vpCameraParameters(px, py, u0, v0, kud, fitInverseKdu(px, py, u0, v0, kud, width, height));
}

DistortionRoundTrip distortionRoundTrip(const vpCameraParameters& cam, unsigned width,
                                        unsigned height) {
  DistortionRoundTrip e;
  double sum = 0.0;
  std::size_t n = 0;
  const unsigned step = sampleStep(width, height);
  for (unsigned r = 0; r < height; r += step)
    for (unsigned c = 0; c < width; c += step) {
      double x = 0.0, y = 0.0, u = 0.0, v = 0.0;
      vpPixelMeterConversion::convertPoint(cam, static_cast<double>(c), static_cast<double>(r), x, y);
      vpMeterPixelConversion::convertPoint(cam, x, y, u, v);
      const double d = std::hypot(u - c, v - r);
      sum += d * d;
      e.max_px = std::max(e.max_px, d);
      ++n;
    }
  e.rms_px = n ? std::sqrt(sum / n) : 0.0;
  return e;
}

}  // namespace airground::render

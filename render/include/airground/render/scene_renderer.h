#pragma once
// SceneRenderer: an exact projective camera over a Scene. The floor (texture, blobs, marker
// papers, strokes, shadows) is rasterised once, at construction, into a texture with mip
// levels; each frame maps every pixel's undistorted ray to its floor-plane intersection and
// samples the texture there with a trilinear (mip) filter sized to the pixel's footprint.
// Obstacles are ray-cast on top (2×2 supersampled). Then the optics: motion blur (the
// exposure rendered at several poses and averaged), illumination gradient and vignetting,
// defocus (Gaussian) blur, noise, quantisation.
//
// Exactness: the ground-truth corners are the projections of the markers' 3D corners
// through the same camera model the pixels' rays come from (ViSP's model, with kud
// distortion inverted exactly for the rays), so the rendered edges sit where the ground
// truth says. Deterministic: the noise comes from Optics::seed only.
//
// Usage:
//   SceneRenderer renderer(scene);
//   RenderedFrame f = renderer.render(iTc, cam, 320, 240, optics);
//   // f.image is a vpImage<unsigned char>, f.truth the ground truth.

#include <cstdint>
#include <memory>

#include <opencv2/core.hpp>
#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpImage.h>

#include "airground/render/ground_truth.h"
#include "airground/render/scene.h"

namespace airground::render {

/// The per-frame optics and exposure.
struct Optics {
  double blur_sigma_px = 0.0;   ///< defocus blur, Gaussian standard deviation (pixels)
  double noise_sigma = 0.0;     ///< additive Gaussian noise (grey levels)
  std::uint64_t seed = 0;       ///< seed of the noise (pixel i's deviate depends on seed and i only)
  /// Camera motion during the exposure, centred on the given pose: linear velocity in I
  /// (m/s) and angular velocity in C (rad/s).
  cv::Vec3d velocity_i{0.0, 0.0, 0.0};
  cv::Vec3d angular_velocity_c{0.0, 0.0, 0.0};
  double exposure_s = 0.0;
  /// Rolling shutter: the time the sensor takes to read its rows, first to last (s). Row v
  /// is exposed (v/(h − 1) − ½)·rolling_shutter_s after the given pose's instant (the
  /// middle row's), the camera moving with the velocities above; 0: a global shutter. The
  /// image is rendered in bands of rows, each at its own pose, about a quarter of a pixel
  /// of the floor's image motion apart (at most RenderParams::max_shutter_bands bands).
  /// The truth (FrameTruth) stays the projection at the given pose: the markers' corners
  /// are where a global shutter would see them.
  double rolling_shutter_s = 0.0;
  /// Illumination: gain 1 + gradient·(projection of (u−u0, v−v0) on the direction)/width,
  /// and vignetting 1 − vignetting·r², r the distance to the principal point over the
  /// half-diagonal.
  double illumination_gradient = 0.0;
  double illumination_angle = 0.0;  ///< direction of the gradient in the image (radians)
  double vignetting = 0.0;
  double exposure_gain = 1.0;       ///< global brightness factor
};

struct RenderParams {
  /// Added to the mip level chosen from the pixel footprint: 0 filters over about one
  /// pixel footprint, negative is sharper (more aliasing), positive softer.
  double mip_bias = -0.5;
  /// n×n samples per pixel on the floor, each filtered over 1/n of the footprint. 1 is the
  /// fast path (the simulated camera); 2 gives edges within a few hundredths of a pixel of
  /// the projection also on oblique views (datasets).
  int supersampling = 1;
  /// The floor pass's AVX2 path on CPUs that have it; false: the scalar reference (the same
  /// image, within rounding).
  bool vectorised = true;
  int max_motion_samples = 24;     ///< cap on the poses averaged for motion blur
  int max_shutter_bands = 240;     ///< cap on the bands of rows of a rolling shutter
  double motion_samples_per_px = 2.0;  ///< poses per pixel of image motion
  int obstacle_supersampling = 2;  ///< n×n rays per pixel on obstacles
  /// The obstacle pass classifies blocks of pixels against the prisms' front faces first
  /// (undistorted cameras): a block no prism reaches keeps the floor, a block one face
  /// covers takes its grey, and only the rest cast their rays. false: every pixel in a
  /// prism's image box casts them (the reference; the same image and truth, bit for bit).
  bool obstacle_tiles = true;
  /// A marker counts as in view when one corner is within this many pixels of the image.
  double in_view_margin_px = 0.0;
};

struct RenderedFrame {
  vpImage<unsigned char> image;
  FrameTruth truth;
};

class SceneRenderer {
public:
  explicit SceneRenderer(Scene scene, RenderParams params = {});
  ~SceneRenderer();
  SceneRenderer(SceneRenderer&&) noexcept;
  SceneRenderer& operator=(SceneRenderer&&) noexcept;

  /// Renders the camera at pose iTc (pose of C in I) with intrinsics cam (with or without
  /// kud distortion) into a width×height grey image, and its ground truth.
  RenderedFrame render(const vpHomogeneousMatrix& iTc, const vpCameraParameters& cam,
                       unsigned width, unsigned height, const Optics& optics = {}) const;

  /// Same, writing into an existing image (no allocation when the size is unchanged).
  void render(const vpHomogeneousMatrix& iTc, const vpCameraParameters& cam, unsigned width,
              unsigned height, const Optics& optics, vpImage<unsigned char>& image,
              FrameTruth& truth) const;

  /// Ground truth only (no pixels), e.g. to choose poses.
  FrameTruth truth(const vpHomogeneousMatrix& iTc, const vpCameraParameters& cam,
                   unsigned width, unsigned height, const Optics& optics = {}) const;

  const Scene& scene() const;

  /// Whether this CPU runs the floor pass's vectorised (AVX2) path (RenderParams::vectorised).
  static bool vectorisedFloorAvailable();

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Projects a point given in the camera frame (metres) to pixels with ViSP's camera model
/// (kud distortion when the model has it). Returns false when the point is behind the camera.
bool projectToPixel(const vpCameraParameters& cam, double xc, double yc, double zc, double& u,
                    double& v);

/// The normalised undistorted coordinates (x, y) of the ray through pixel (u, v): the exact
/// inverse of projectToPixel (Newton on the radial model).
void pixelToRay(const vpCameraParameters& cam, double u, double v, double& x, double& y);

}  // namespace airground::render

#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <visp3/core/vpMeterPixelConversion.h>
#include <visp3/core/vpRotationMatrix.h>
#include <visp3/core/vpRxyzVector.h>
#include <visp3/core/vpTranslationVector.h>

#include "airground/render/marker_cells.h"
#include "airground/render/scene_renderer.h"
#include "airground/render/synthetic_frames.h"
#include "sensor_noise.h"  // internal to the renderer: its two paths compared here

namespace airground::render {
namespace {

bool sameImage(const vpImage<unsigned char>& a, const vpImage<unsigned char>& b) {
  return a.getWidth() == b.getWidth() && a.getHeight() == b.getHeight() &&
         std::equal(a.bitmap, a.bitmap + a.getSize(), b.bitmap);
}

constexpr unsigned kW = 320, kH = 240;

vpCameraParameters camera(double kud = 0.0) {
  return kud == 0.0 ? vpCameraParameters(256, 256, 159.5, 119.5)
                    : vpCameraParameters(256, 256, 159.5, 119.5, kud, -kud);
}

/// A camera at height z above (x, y) looking down, with yaw and a small roll/pitch.
vpHomogeneousMatrix downwardCamera(double x, double y, double z, double yaw = 0.0,
                                   double roll = 0.0, double pitch = 0.0) {
  const vpRotationMatrix R = vpRotationMatrix(vpRxyzVector(0, 0, yaw)) *
                             vpRotationMatrix(vpRxyzVector(M_PI, 0, 0)) *
                             vpRotationMatrix(vpRxyzVector(roll, pitch, 0));
  return vpHomogeneousMatrix(vpTranslationVector(x, y, z), R);
}

/// A flat floor with one 10 cm 4X4_50 marker at the origin.
Scene oneMarkerScene(double yaw = 0.3, int id = 7) {
  Scene s;
  s.floor.octaves.clear();
  s.floor.base_grey = 120;
  s.floor.outside_grey = 120;
  SceneMarker m;
  m.id = id;
  m.cells = *arucoMarkerCells("4X4_50", id);
  m.yaw = yaw;
  s.markers.push_back(m);
  return s;
}

/// Bilinear interpolation of an image at (u, v).
double bilinear(const vpImage<unsigned char>& I, double u, double v) {
  const int c = static_cast<int>(std::floor(u)), r = static_cast<int>(std::floor(v));
  const double fu = u - c, fv = v - r;
  auto at = [&](int rr, int cc) { return static_cast<double>(I[rr][cc]); };
  return (at(r, c) * (1 - fu) + at(r, c + 1) * fu) * (1 - fv) +
         (at(r + 1, c) * (1 - fu) + at(r + 1, c + 1) * fu) * fv;
}

TEST(SceneRenderer, GroundTruthCornersMatchViSPAndOpenCVProjections) {
  for (Preset preset : {Preset::Paper, Preset::Stress}) {
    auto gen = SyntheticFrameGenerator::create(presetParams(preset), 11);
    ASSERT_TRUE(gen.ok());
    const vpCameraParameters& cam = gen->camera();
    const cv::Matx33d K(cam.get_px(), 0, cam.get_u0(), 0, cam.get_py(), cam.get_v0(), 0, 0, 1);
    const double k1 = cam.get_projModel() == vpCameraParameters::perspectiveProjWithDistortion
                          ? cam.get_kud() : 0.0;
    const std::vector<double> dist{k1, 0, 0, 0, 0};
    int checked = 0;
    for (std::uint64_t k = 0; k < 10; ++k) {
      const SyntheticFrame f = gen->frame(k);
      const FrameTruth truth = SceneRenderer(f.scene).truth(f.iTc, f.cam, f.width, f.height);
      for (const MarkerTruth& m : truth.markers) {
        const auto corners = markerCornersInMarkerFrame(m.side_m);
        // Independent projection 1: ViSP.
        for (int i = 0; i < 4; ++i) {
          const vpColVector Xc = m.cTm * vpColVector{corners[i].x, corners[i].y, 0.0, 1.0};
          double u, v;
          vpMeterPixelConversion::convertPoint(cam, Xc[0] / Xc[2], Xc[1] / Xc[2], u, v);
          EXPECT_NEAR(m.corners[i].get_u(), u, 0.05);
          EXPECT_NEAR(m.corners[i].get_v(), v, 0.05);
        }
        // Independent projection 2: OpenCV from iTc and iTm.
        const vpHomogeneousMatrix cTm = f.iTc.inverse() * m.iTm;
        cv::Matx33d R;
        cv::Vec3d t;
        for (int r = 0; r < 3; ++r) {
          for (int c = 0; c < 3; ++c) R(r, c) = cTm[r][c];
          t[r] = cTm[r][3];
        }
        cv::Vec3d rvec;
        cv::Rodrigues(R, rvec);
        std::vector<cv::Point3d> object(corners.begin(), corners.end());
        std::vector<cv::Point2d> image;
        cv::projectPoints(object, rvec, t, K, dist, image);
        for (int i = 0; i < 4; ++i) {
          EXPECT_NEAR(m.corners[i].get_u(), image[i].x, 0.05);
          EXPECT_NEAR(m.corners[i].get_v(), image[i].y, 0.05);
        }
        ++checked;
      }
    }
    EXPECT_GT(checked, 10);
  }
}

TEST(SceneRenderer, PixelToRayInvertsTheDistortedProjection) {
  const vpCameraParameters cam = camera(0.12);
  for (double u : {0.0, 40.3, 159.5, 300.0, 319.0})
    for (double v : {0.0, 77.7, 239.0}) {
      double x, y, uu, vv;
      pixelToRay(cam, u, v, x, y);
      ASSERT_TRUE(projectToPixel(cam, x, y, 1.0, uu, vv));
      EXPECT_NEAR(uu, u, 1e-9);
      EXPECT_NEAR(vv, v, 1e-9);
    }
}

/// Sub-pixel position, along the image normal, of the 50% crossing between the margin's
/// white and the border's black, measured against the projected edge; returns the largest
/// offset over points along the four outer edges.
double worstEdgeOffset(const SceneRenderer& renderer, const vpHomogeneousMatrix& iTc,
                       const vpCameraParameters& cam) {
  // A realistic defocus smooths the profile, so that interpolating it between pixel centres
  // does not bias the crossing; a Gaussian does not move the edge.
  Optics optics;
  optics.blur_sigma_px = 0.6;
  const RenderedFrame f = renderer.render(iTc, cam, kW, kH, optics);
  const SceneMarker& m = renderer.scene().markers[0];
  const vpHomogeneousMatrix cTm = iTc.inverse() * m.iTm();
  auto project = [&](double x, double y) {
    const vpColVector p = cTm * vpColVector{x, y, 0.0, 1.0};
    double u, v;
    projectToPixel(cam, p[0], p[1], p[2], u, v);
    return cv::Point2d(u, v);
  };
  const double h = 0.5 * m.side_m;
  double worst = 0.0;
  const cv::Point2d outward[4] = {{0, 1}, {1, 0}, {0, -1}, {-1, 0}};
  for (const cv::Point2d& n : outward) {
    for (double s : {-0.3, -0.1, 0.1, 0.3}) {  // along the edge, in units of the side
      const cv::Point2d along(-n.y, n.x);
      const cv::Point2d on = n * h + along * (s * m.side_m);
      const cv::Point2d p = project(on.x, on.y);
      cv::Point2d dir = project(on.x + n.x * 1e-4, on.y + n.y * 1e-4) - p;
      dir /= cv::norm(dir);
      // Edge position from the area under the normalised profile: for a step at e seen
      // through any symmetric blur, the integral of the white fraction over [-L, L] is
      // L - e (less sensitive to interpolation between pixel centres than a crossing).
      constexpr double L = 2.5, dt = 0.01;
      double white = 0.0;
      for (double t = -L + 0.5 * dt; t < L; t += dt)
        white += (bilinear(f.image, p.x + dir.x * t, p.y + dir.y * t) - m.ink_grey) /
                 (m.paper_grey - m.ink_grey) * dt;
      worst = std::max(worst, std::abs(L - white));
    }
  }
  return worst;
}

TEST(SceneRenderer, MarkerEdgesSitWhereTheProjectionPutsThem) {
  const SceneRenderer renderer(oneMarkerScene(0.3));
  EXPECT_LT(worstEdgeOffset(renderer, downwardCamera(0.01, -0.02, 0.8, 0.1), camera()), 0.05);
  EXPECT_LT(worstEdgeOffset(renderer, downwardCamera(0.03, 0.01, 1.0, -0.7, 0.05, -0.04), camera()),
            0.05);
}

/// oneMarkerScene's marker turned by tilt about the in-plane axis at angle axis, resting on
/// the floor by its lowest point.
Scene tiltedMarkerScene(double tilt, double axis, double yaw = 0.3) {
  Scene s = oneMarkerScene(yaw);
  SceneMarker& m = s.markers[0];
  m.tilt = tilt;
  m.tilt_axis = axis;
  m.z = m.restingHeight();
  return s;
}

TEST(SceneRenderer, ATiltedMarkerRestsOnTheFloorByItsLowestPoint) {
  const SceneMarker m = tiltedMarkerScene(0.35, 0.4).markers[0];
  const vpHomogeneousMatrix iTm = m.iTm();
  double lowest = 1e9, highest = -1e9;
  const double h = m.paperHalfSideM();
  for (double a : {-h, h})
    for (double b : {-h, h}) {
      const vpColVector X = iTm * vpColVector{a, b, 0.0, 1.0};
      lowest = std::min(lowest, X[2]);
      highest = std::max(highest, X[2]);
    }
  EXPECT_NEAR(lowest, 0.0, 1e-12);
  EXPECT_GT(highest, 0.03);  // 2·h·sin(0.35)·(|cos 0.4| + |sin 0.4|) ≈ 0.067 m
  // z_M is turned by the tilt from the floor's normal.
  EXPECT_NEAR(std::acos(iTm[2][2]), 0.35, 1e-12);
  EXPECT_NEAR(iTm[0][3], m.x, 1e-15);
  EXPECT_NEAR(iTm[1][3], m.y, 1e-15);
}

TEST(SceneRenderer, TiltedMarkerEdgesSitWhereTheProjectionPutsThem) {
  // The paper as a plane of its own (always drawn with 2×2 sub-rays per pixel): its edges
  // where the tilted pose projects them, from above and from the side.
  const SceneRenderer renderer(tiltedMarkerScene(0.35, 0.4));
  EXPECT_LT(worstEdgeOffset(renderer, downwardCamera(0.01, -0.02, 0.8, 0.1), camera()), 0.05);
  EXPECT_LT(worstEdgeOffset(renderer, downwardCamera(0.03, 0.01, 1.0, -0.7, 0.05, -0.04), camera()), 0.05);
  // Drawn flat instead, the same edges are pixels away from the tilted projection.
  Scene flat = tiltedMarkerScene(0.35, 0.4);
  const SceneRenderer tilted_truth(flat);
  flat.markers[0].tilt = flat.markers[0].z = 0.0;
  const SceneRenderer flat_pixels(flat);
  const vpHomogeneousMatrix iTc = downwardCamera(0.01, -0.02, 0.8, 0.1);
  const RenderedFrame a = tilted_truth.render(iTc, camera(), kW, kH), b = flat_pixels.render(iTc, camera(), kW, kH);
  EXPECT_FALSE(sameImage(a.image, b.image));
}

TEST(SceneRenderer, SupersampledMarkerEdgesFollowTheLensDistortion) {
  RenderParams rp;
  rp.supersampling = 2;
  const SceneRenderer renderer(oneMarkerScene(-0.4), rp);
  // Off-centre, where kud moves the edges by pixels.
  EXPECT_LT(worstEdgeOffset(renderer, downwardCamera(0.25, 0.18, 0.8, 0.2), camera(0.15)), 0.05);
}

TEST(SceneRenderer, RenderingIsDeterministicForASeed) {
  auto gen = SyntheticFrameGenerator::create(presetParams(Preset::Stress), 3);
  ASSERT_TRUE(gen.ok());
  const SyntheticFrame f = gen->frame(5);
  const RenderedFrame a = f.render(), b = f.render();
  EXPECT_TRUE(sameImage(a.image, b.image));
  Optics other = f.optics;
  other.seed += 1;
  other.noise_sigma = 3.0;
  const RenderedFrame c = SceneRenderer(f.scene).render(f.iTc, f.cam, f.width, f.height, other);
  EXPECT_FALSE(sameImage(a.image, c.image));
}

TEST(SceneRenderer, VectorisedFloorPassRendersTheReferenceImage) {
  if (!SceneRenderer::vectorisedFloorAvailable()) GTEST_SKIP() << "this CPU has no AVX2";
  int frames = 0;
  for (Preset preset : {Preset::Paper, Preset::Stress}) {
    auto gen = SyntheticFrameGenerator::create(presetParams(preset), 19);
    ASSERT_TRUE(gen.ok());
    for (std::uint64_t k = 0; k < 4; ++k) {
      const SyntheticFrame f = gen->frame(k);
      for (int supersampling : {1, 2}) {
        RenderParams reference = f.render_params, vectorised = f.render_params;
        reference.supersampling = vectorised.supersampling = supersampling;
        reference.vectorised = false;
        vectorised.vectorised = true;
        const RenderedFrame a = SceneRenderer(f.scene, reference).render(f.iTc, f.cam, f.width, f.height, f.optics);
        const RenderedFrame b = SceneRenderer(f.scene, vectorised).render(f.iTc, f.cam, f.width, f.height, f.optics);
        ASSERT_EQ(a.image.getSize(), b.image.getSize());
        // The same float operations in the same order: equal up to a rounding at the 8-bit
        // quantisation, in a few pixels at most.
        int differing = 0, worst = 0;
        for (unsigned i = 0; i < a.image.getSize(); ++i) {
          const int d = std::abs(static_cast<int>(a.image.bitmap[i]) - static_cast<int>(b.image.bitmap[i]));
          differing += d != 0;
          worst = std::max(worst, d);
        }
        EXPECT_LE(worst, 1) << presetName(preset) << " frame " << k << " ss " << supersampling;
        EXPECT_LE(differing, static_cast<int>(a.image.getSize() / 1000))
            << presetName(preset) << " frame " << k << " ss " << supersampling;
        ++frames;
      }
    }
  }
  EXPECT_EQ(frames, 16);
}

TEST(SceneRenderer, NoiseHasTheRequestedStandardDeviation) {
  Scene s = oneMarkerScene();
  s.markers.clear();
  Optics optics;
  optics.noise_sigma = 3.0;
  optics.seed = 42;
  const RenderedFrame f = SceneRenderer(s).render(downwardCamera(0, 0, 1), camera(), kW, kH, optics);
  double sum = 0, sum2 = 0;
  for (unsigned i = 0; i < f.image.getSize(); ++i) {
    const double d = f.image.bitmap[i] - 120.0;
    sum += d;
    sum2 += d * d;
  }
  const double n = f.image.getSize();
  EXPECT_NEAR(sum / n, 0.0, 0.1);
  EXPECT_NEAR(std::sqrt(sum2 / n - (sum / n) * (sum / n)), 3.0, 0.1);  // 8-bit rounding adds 1/12
}

TEST(SceneRenderer, MotionBlurLengthIsTheImageDisplacementDuringExposure) {
  Optics optics;
  optics.velocity_i = cv::Vec3d(1.0, 0.0, 0.0);
  optics.exposure_s = 0.01;
  const FrameTruth t = SceneRenderer(oneMarkerScene())
                           .truth(downwardCamera(0, 0, 1.0), camera(), kW, kH, optics);
  EXPECT_NEAR(t.conditions.motion_blur_px, 256.0 * 1.0 * 0.01 / 1.0, 0.01);
  ASSERT_EQ(t.markers.size(), 1u);
  EXPECT_TRUE(t.markers[0].has(perturbation::kMotionBlur));
}

TEST(SceneRenderer, MotionBlurSmearsAlongTheMotionOnly) {
  const SceneRenderer renderer(oneMarkerScene(0.0));
  Optics optics;
  optics.velocity_i = cv::Vec3d(1.0, 0.0, 0.0);  // image u direction for this camera
  optics.exposure_s = 0.02;                       // 5 px at 1 m
  const vpHomogeneousMatrix iTc = downwardCamera(0, 0, 1.0);
  const RenderedFrame still = renderer.render(iTc, camera(), kW, kH);
  const RenderedFrame moving = renderer.render(iTc, camera(), kW, kH, optics);
  // Motion along u blurs the vertical edges (the u-gradient drops) and leaves the
  // horizontal ones much as they are.
  auto gradient = [](const vpImage<unsigned char>& I, int dx, int dy) {
    cv::Mat m(static_cast<int>(I.getHeight()), static_cast<int>(I.getWidth()), CV_8U, I.bitmap);
    cv::Mat g;
    cv::Sobel(m, g, CV_32F, dx, dy);
    return cv::sum(g.mul(g))[0];  // sum of squares: a blurred step has a lower one
  };
  EXPECT_LT(gradient(moving.image, 1, 0), 0.6 * gradient(still.image, 1, 0));
  EXPECT_GT(gradient(moving.image, 0, 1), 0.85 * gradient(still.image, 0, 1));
}

/// u of the first crossing, left to right, of the grey half-way between paper and ink on
/// row v (linear between pixel centres); NaN when none.
double firstCrossing(const vpImage<unsigned char>& I, int v, double level) {
  for (unsigned c = 0; c + 1 < I.getWidth(); ++c) {
    const double a = I[v][c], b = I[v][c + 1];
    if (a >= level && b < level) return c + (a - level) / (a - b);
  }
  return std::nan("");
}

TEST(SceneRenderer, RollingShutterShearsTheImageOfAMovingCamera) {
  Scene scene = oneMarkerScene(0.0);
  scene.markers[0].side_m = 0.4;  // 102 px at 1 m: its left edge spans rows 68–171
  const SceneRenderer renderer(scene);
  const vpHomogeneousMatrix iTc = downwardCamera(0, 0, 1.0);
  Optics optics;
  optics.blur_sigma_px = 0.6;
  Optics rolling = optics;
  rolling.velocity_i = cv::Vec3d(1.0, 0.0, 0.0);  // along the image's u
  rolling.rolling_shutter_s = 0.05;               // 256 px/m · 1 m/s · 0.05 s = 12.8 px over the rows
  const RenderedFrame global = renderer.render(iTc, camera(), kW, kH, optics);
  const RenderedFrame sheared = renderer.render(iTc, camera(), kW, kH, rolling);
  EXPECT_NEAR(sheared.truth.conditions.rolling_shutter_px, 12.8, 0.01);
  const double level = 0.5 * (scene.markers[0].paper_grey + scene.markers[0].ink_grey);
  // Row v is seen at t = (v/239 − ½)·0.05 s, the camera then at x = t·1 m/s: the floor
  // moves by −256·x px in the image.
  for (int v : {80, 100, 119, 140, 160}) {
    const double ug = firstCrossing(global.image, v, level), ur = firstCrossing(sheared.image, v, level);
    ASSERT_TRUE(std::isfinite(ug) && std::isfinite(ur)) << "row " << v;
    const double t = (v / 239.0 - 0.5) * 0.05;
    // A band of rows spans a quarter of a pixel of motion: a row is within an eighth of a
    // pixel of its own instant's image, plus the crossing's interpolation.
    EXPECT_NEAR(ur - ug, -256.0 * t, 0.2) << "row " << v;
  }
  // Still, the rolling shutter changes nothing.
  Optics still = optics;
  still.rolling_shutter_s = 0.05;
  EXPECT_TRUE(sameImage(renderer.render(iTc, camera(), kW, kH, still).image, global.image));
}

TEST(SceneRenderer, MarkerCutByTheImageEdgeIsTruncated) {
  const FrameTruth t =
      SceneRenderer(oneMarkerScene()).truth(downwardCamera(0.6, 0.0, 1.0), camera(), kW, kH);
  ASSERT_EQ(t.markers.size(), 1u);
  EXPECT_FALSE(t.markers[0].fully_visible);
  EXPECT_TRUE(t.markers[0].has(perturbation::kTruncated));
}

TEST(SceneRenderer, MarkerOutOfViewHasNoTruth) {
  EXPECT_TRUE(SceneRenderer(oneMarkerScene())
                  .truth(downwardCamera(2.0, 0.0, 1.0), camera(), kW, kH)
                  .markers.empty());
}

TEST(SceneRenderer, PlateOverHalfTheMarkerOccludesHalfOfIt) {
  Scene s = oneMarkerScene(0.0);
  Obstacle plate;  // covers x > 0 of the marker, floating 20 cm above the floor
  plate.footprint = {{0.0, -0.2}, {0.3, -0.2}, {0.3, 0.2}, {0.0, 0.2}};
  plate.z_bottom = 0.2;
  plate.z_top = 0.21;
  plate.grey = 200;
  s.obstacles.push_back(plate);
  s.light.obstacles_cast_shadows = false;
  // Camera straight above the plate's edge: the plate hides the floor with x > 0.
  const RenderedFrame f = SceneRenderer(s).render(downwardCamera(0.0, 0.0, 1.0), camera(), kW, kH);
  ASSERT_EQ(f.truth.markers.size(), 1u);
  const MarkerTruth& m = f.truth.markers[0];
  EXPECT_TRUE(m.has(perturbation::kOcclusion));
  EXPECT_FALSE(m.fully_visible);
  EXPECT_NEAR(m.occluded_fraction, 0.5, 0.05);
  EXPECT_EQ(f.image[120][200], 200);  // the plate's top grey
}

/// Prisms of every kind the twin makes: a box, a 32-sided cylinder, a triangle, one behind
/// another from some views, around markers they hide in part.
Scene obstacleScene() {
  Scene s = oneMarkerScene(0.2);
  SceneMarker second = s.markers.front();
  second.id = 3;
  second.cells = *arucoMarkerCells("4X4_50", 3);
  second.x = 0.35;
  second.y = 0.1;
  s.markers.push_back(second);
  Obstacle box;
  box.footprint = {{0.02, -0.4}, {0.17, -0.4}, {0.17, 0.5}, {0.02, 0.5}};
  box.z_top = 0.4;
  Obstacle cylinder;
  for (int k = 0; k < 32; ++k)
    cylinder.footprint.emplace_back(-0.3 + 0.15 * std::cos(2 * M_PI * k / 32), 0.25 + 0.15 * std::sin(2 * M_PI * k / 32));
  cylinder.z_top = 0.4;
  cylinder.grey = 140;
  Obstacle triangle;
  triangle.footprint = {{0.3, -0.3}, {0.6, -0.4}, {0.5, 0.1}};
  triangle.z_top = 0.3;
  triangle.grey = 60;
  Obstacle plate;  // floating: seen from below too
  plate.footprint = {{-0.5, -0.5}, {-0.2, -0.5}, {-0.2, -0.3}, {-0.5, -0.3}};
  plate.z_bottom = 0.5;
  plate.z_top = 0.52;
  s.obstacles = {box, cylinder, triangle, plate};
  return s;
}

TEST(SceneRenderer, ObstacleTilesRenderWhatCastingEveryRayGives) {
  const Scene s = obstacleScene();
  RenderParams reference;
  reference.obstacle_tiles = false;
  const SceneRenderer tiled(s), every_ray(s, reference);
  Optics optics;
  optics.noise_sigma = 2.0;
  optics.seed = 5;
  optics.blur_sigma_px = 0.5;
  int frames = 0, occluded = 0;
  // Above, oblique, low between the prisms (below the plate, level with the tops), far.
  for (const vpHomogeneousMatrix& iTc :
       {downwardCamera(0.0, 0.0, 1.0), downwardCamera(0.1, 0.05, 1.0, 0.7), downwardCamera(-0.1, 0.2, 0.8, 1.9, 0.5, -0.3),
        downwardCamera(0.25, -0.1, 0.45, -0.4, 0.9, 0.2), downwardCamera(-0.35, -0.4, 0.35, 2.5, 1.1, 0.0),
        downwardCamera(0.0, 0.0, 3.0, 0.1)}) {
    const RenderedFrame a = tiled.render(iTc, camera(), kW, kH, optics);
    const RenderedFrame b = every_ray.render(iTc, camera(), kW, kH, optics);
    EXPECT_TRUE(sameImage(a.image, b.image)) << "pose " << frames;
    ASSERT_EQ(a.truth.markers.size(), b.truth.markers.size());
    for (std::size_t k = 0; k < a.truth.markers.size(); ++k) {
      EXPECT_EQ(a.truth.markers[k].occluded_fraction, b.truth.markers[k].occluded_fraction) << "pose " << frames;
      occluded += a.truth.markers[k].occluded_fraction > 0.0;
    }
    ++frames;
  }
  EXPECT_GT(occluded, 0);  // the comparison covered the occlusion truth
  // A rolling shutter: the tiles start at each band's first row (odd ones too).
  Optics rolling = optics;
  rolling.velocity_i = cv::Vec3d(0.7, -0.4, 0.1);
  rolling.rolling_shutter_s = 0.03;
  for (const vpHomogeneousMatrix& iTc : {downwardCamera(0.1, 0.05, 1.0, 0.7), downwardCamera(0.25, -0.1, 0.45, -0.4, 0.9, 0.2)}) {
    const RenderedFrame a = tiled.render(iTc, camera(), kW, kH, rolling);
    const RenderedFrame b = every_ray.render(iTc, camera(), kW, kH, rolling);
    EXPECT_GT(a.truth.conditions.rolling_shutter_px, 2.0);  // many bands
    EXPECT_TRUE(sameImage(a.image, b.image)) << "rolling shutter";
    ASSERT_EQ(a.truth.markers.size(), b.truth.markers.size());
    for (std::size_t k = 0; k < a.truth.markers.size(); ++k)
      EXPECT_EQ(a.truth.markers[k].occluded_fraction, b.truth.markers[k].occluded_fraction) << "rolling shutter";
  }
  // With distortion the tiles step aside (every pixel casts): still the same image.
  const RenderedFrame a = tiled.render(downwardCamera(0.0, 0.0, 1.0), camera(0.2), kW, kH, optics);
  const RenderedFrame b = every_ray.render(downwardCamera(0.0, 0.0, 1.0), camera(0.2), kW, kH, optics);
  EXPECT_TRUE(sameImage(a.image, b.image));
}

TEST(SensorNoise, VectorisedPathGivesTheReferenceDeviates) {
  cv::Mat a = cv::Mat::zeros(241, 323, CV_32F), b = a.clone();  // not a multiple of 8
  addGaussianNoise(a, 2.0, 77, false);
  addGaussianNoise(b, 2.0, 77, true);
  EXPECT_EQ(cv::countNonZero(a != b), 0);
}

TEST(SensorNoise, IsGaussianWhiteAndSeeded) {
  cv::Mat n = cv::Mat::zeros(480, 640, CV_32F);
  addGaussianNoise(n, 3.0, 11, true);
  double sum = 0, sum2 = 0, sum4 = 0, lag_u = 0, lag_v = 0;
  for (int r = 0; r < n.rows; ++r)
    for (int c = 0; c < n.cols; ++c) {
      const double x = n.at<float>(r, c);
      sum += x, sum2 += x * x, sum4 += x * x * x * x;
      if (c + 1 < n.cols) lag_u += x * n.at<float>(r, c + 1);
      if (r + 1 < n.rows) lag_v += x * n.at<float>(r + 1, c);
    }
  const double count = static_cast<double>(n.total()), var = sum2 / count;
  EXPECT_NEAR(sum / count, 0.0, 0.03);              // 5 standard errors: 5·3/√307200
  EXPECT_NEAR(std::sqrt(var), 3.0, 0.03);
  EXPECT_NEAR(sum4 / count / (var * var), 3.0, 0.1);  // a normal's kurtosis (tails cut at 3.7σ: 2.96)
  EXPECT_LT(std::abs(lag_u / count / var), 0.01);   // neighbours uncorrelated
  EXPECT_LT(std::abs(lag_v / count / var), 0.01);
  cv::Mat other = cv::Mat::zeros(480, 640, CV_32F), again = other.clone();
  addGaussianNoise(other, 3.0, 12, true);
  addGaussianNoise(again, 3.0, 11, true);
  EXPECT_EQ(cv::countNonZero(again != n), 0);
  double cross = 0;
  for (int r = 0; r < n.rows; ++r)
    for (int c = 0; c < n.cols; ++c) cross += n.at<float>(r, c) * other.at<float>(r, c);
  EXPECT_LT(std::abs(cross / count / var), 0.01);  // seeds 11 and 12: independent
}

TEST(SceneRenderer, ShadowDarkensTheMarkerAndIsReported) {
  Scene s = oneMarkerScene(0.0);
  ShadowPatch shadow;
  shadow.radius_a = shadow.radius_b = 0.3;
  shadow.darkness = 0.5;
  shadow.softness_m = 0.01;
  s.shadows.push_back(shadow);
  const RenderedFrame lit = SceneRenderer(oneMarkerScene(0.0)).render(downwardCamera(0, 0, 1), camera(), kW, kH);
  const RenderedFrame dark = SceneRenderer(s).render(downwardCamera(0, 0, 1), camera(), kW, kH);
  ASSERT_EQ(dark.truth.markers.size(), 1u);
  EXPECT_TRUE(dark.truth.markers[0].has(perturbation::kShadow));
  EXPECT_FALSE(lit.truth.markers[0].has(perturbation::kShadow));
  // A pixel of the white margin (1.25 modules outside the border on the +x side).
  const int u = static_cast<int>(std::lround(159.5 + 256 * (0.05 + 1.25 * 0.1 / 6)));
  EXPECT_NEAR(dark.image[120][u], 0.5 * lit.image[120][u], 2.0);
}

}  // namespace
}  // namespace airground::render

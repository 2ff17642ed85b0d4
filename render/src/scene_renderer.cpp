#include "airground/render/scene_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <mutex>

#include <opencv2/imgproc.hpp>
#include <visp3/core/vpRotationMatrix.h>
#include <visp3/core/vpThetaUVector.h>
#include <visp3/core/vpTranslationVector.h>

#include "camera_rays.h"
#include "floor_pass.h"
#include "floor_texture.h"
#include "sensor_noise.h"

namespace airground::render {

bool projectToPixel(const vpCameraParameters& cam, double xc, double yc, double zc, double& u,
                    double& v) {
  if (zc <= 1e-9) return false;
  const double x = xc / zc, y = yc / zc;
  double k = 1.0;
  if (cam.get_projModel() == vpCameraParameters::perspectiveProjWithDistortion)
    k = 1.0 + cam.get_kud() * (x * x + y * y);  // ViSP's model: u = u0 + px·x·(1 + kud·r²)
  u = cam.get_u0() + cam.get_px() * x * k;
  v = cam.get_v0() + cam.get_py() * y * k;
  return true;
}

void pixelToRay(const vpCameraParameters& cam, double u, double v, double& x, double& y) {
  const double xd = (u - cam.get_u0()) / cam.get_px(), yd = (v - cam.get_v0()) / cam.get_py();
  const double kud = cam.get_projModel() == vpCameraParameters::perspectiveProjWithDistortion
                         ? cam.get_kud()
                         : 0.0;
  const double rd = std::hypot(xd, yd);
  if (kud == 0.0 || rd == 0.0) {
    x = xd;
    y = yd;
    return;
  }
  // Solve r + kud·r³ = rd for the undistorted radius r (Newton from r = rd).
  double r = rd;
  for (int i = 0; i < 30; ++i) {
    const double g = r + kud * r * r * r - rd, dg = 1.0 + 3.0 * kud * r * r;
    const double step = g / dg;
    r -= step;
    if (std::abs(step) < 1e-15) break;
  }
  x = xd * r / rd;
  y = yd * r / rd;
}

namespace {

struct Plane {
  cv::Vec3d n;  // outward normal
  double c;     // inside: n·p ≤ c
};

/// A prism as the intersection of half-spaces (for Cyrus–Beck ray clipping).
struct Prism {
  std::vector<Plane> planes;  // [0] top, [1] bottom, then the sides
  std::vector<cv::Point3d> vertices;
  std::vector<float> shade;   // grey of the face of each plane
  double z_bottom = 0.0, z_top = 0.0;
  cv::Point2d centre;         // of the footprint's vertices (inside it: it is convex)
  double inner_radius = 0.0;  // the footprint holds the disc of this radius about centre
  double outer_radius = 0.0;  // and lies in the disc of this one
};

Prism makePrism(const Obstacle& o, const Light& light) {
  Prism p;
  cv::Vec3d l(light.direction.x, light.direction.y, light.direction.z);
  l /= std::max(1e-12, cv::norm(l));
  p.planes.push_back({cv::Vec3d(0, 0, 1), o.z_top});
  p.planes.push_back({cv::Vec3d(0, 0, -1), -o.z_bottom});
  auto lambert = [&](const cv::Vec3d& n) {
    return static_cast<float>(o.grey * (0.45 + 0.55 * std::max(0.0, -n.dot(l))));
  };
  p.shade.push_back(static_cast<float>(o.grey));  // the top face is the reference grey
  p.shade.push_back(static_cast<float>(o.grey * 0.3));
  const std::size_t n = o.footprint.size();
  for (std::size_t i = 0; i < n; ++i) {
    const cv::Point2d a = o.footprint[i], b = o.footprint[(i + 1) % n];
    cv::Vec3d normal(b.y - a.y, -(b.x - a.x), 0.0);  // outward for a counter-clockwise polygon
    const double len = cv::norm(normal);
    if (len < 1e-12) continue;
    normal /= len;
    p.planes.push_back({normal, normal.dot(cv::Vec3d(a.x, a.y, 0.0))});
    p.shade.push_back(lambert(normal) * static_cast<float>(0.8));
    p.vertices.emplace_back(a.x, a.y, o.z_bottom);
    p.vertices.emplace_back(a.x, a.y, o.z_top);
  }
  p.z_bottom = o.z_bottom;
  p.z_top = o.z_top;
  for (const cv::Point2d& v : o.footprint) p.centre += v / static_cast<double>(n);
  p.inner_radius = std::numeric_limits<double>::infinity();
  for (std::size_t i = 2; i < p.planes.size(); ++i)
    p.inner_radius = std::min(p.inner_radius, p.planes[i].c - p.planes[i].n.dot(cv::Vec3d(p.centre.x, p.centre.y, 0.0)));
  for (const cv::Point2d& v : o.footprint) p.outer_radius = std::max(p.outer_radius, cv::norm(v - p.centre));
  return p;
}

/// Distance along the ray to the prism, or +inf; face receives the plane hit.
double intersect(const Prism& p, const cv::Vec3d& o, const cv::Vec3d& d, int& face) {
  double t_in = 0.0, t_out = std::numeric_limits<double>::infinity();
  face = -1;
  for (std::size_t i = 0; i < p.planes.size(); ++i) {
    const double nd = p.planes[i].n.dot(d), dist = p.planes[i].c - p.planes[i].n.dot(o);
    if (std::abs(nd) < 1e-15) {
      if (dist < 0) return std::numeric_limits<double>::infinity();
      continue;
    }
    const double t = dist / nd;
    if (nd < 0) {
      if (t > t_in) {
        t_in = t;
        face = static_cast<int>(i);
      }
    } else {
      t_out = std::min(t_out, t);
    }
    if (t_in > t_out) return std::numeric_limits<double>::infinity();
  }
  return face < 0 ? std::numeric_limits<double>::infinity() : t_in;
}

/// How far the point (x, y) lies inside the prism's footprint (negative: outside).
double insideBy(const Prism& p, double x, double y) {
  double inside = std::numeric_limits<double>::infinity();
  for (std::size_t i = 2; i < p.planes.size(); ++i)
    inside = std::min(inside, p.planes[i].c - (p.planes[i].n[0] * x + p.planes[i].n[1] * y));
  return inside;
}

/// intersect() with two exact shortcuts first: a ray from above that crosses the top inside
/// the footprint enters through the top face, and a ray that misses the prism's bounding
/// cylinder misses it.
double hit(const Prism& p, const cv::Vec3d& o, const cv::Vec3d& d, int& face) {
  if (std::abs(d[2]) < 1e-12) return intersect(p, o, d, face);
  constexpr double kMargin = 1e-9;  // metres: keeps the shortcuts off the boundaries
  const double tb = (p.z_top - o[2]) / d[2];  // intersect()'s t on the top plane
  if (o[2] > p.z_top && d[2] < 0.0) {
    const double x = o[0] + tb * d[0], y = o[1] + tb * d[1];
    const cv::Point2d top(x - p.centre.x, y - p.centre.y);
    const double r = p.inner_radius - kMargin;
    if ((r > 0.0 && top.dot(top) < r * r) || insideBy(p, x, y) > kMargin) {
      face = 0;
      return tb;
    }
  }
  const double ta = (p.z_bottom - o[2]) / d[2];
  const double t_hi = std::max(ta, tb), t_lo = std::max(0.0, std::min(ta, tb));
  face = -1;
  if (t_hi < 0.0) return std::numeric_limits<double>::infinity();  // the heights are behind
  // The ray between the two heights, on the floor plane, against the bounding disc.
  const cv::Point2d a(o[0] + t_lo * d[0] - p.centre.x, o[1] + t_lo * d[1] - p.centre.y);
  const cv::Point2d b(o[0] + t_hi * d[0] - p.centre.x, o[1] + t_hi * d[1] - p.centre.y);
  const cv::Point2d ab = b - a;
  const double len2 = ab.dot(ab);
  const double s = len2 > 0.0 ? std::clamp(-a.dot(ab) / len2, 0.0, 1.0) : 0.0;
  const cv::Point2d closest = a + s * ab;
  const double r = p.outer_radius + kMargin;
  if (closest.dot(closest) > r * r) return std::numeric_limits<double>::infinity();
  return intersect(p, o, d, face);
}

/// Whether every sub-ray of a pixel (ray (x, y) in C, offsets up to `reach` pixels along its
/// steps (xu, yu) and (xv, yv)) crosses the top of prism p inside its footprint, p being the
/// only prism there and the camera above it: then each of them hits the top face (hit()'s
/// shortcut). The sub-rays' spread on the top is bounded to first order, doubled.
bool seesOnlyTop(const Prism& p, std::size_t prisms_here, const cv::Matx33d& R, const cv::Vec3d& C,
                 double x, double y, double xu, double yu, double xv, double yv, double reach) {
  if (prisms_here != 1 || C[2] <= p.z_top) return false;
  const cv::Vec3d d = R * cv::Vec3d(x, y, 1.0);
  if (d[2] > -1e-12) return false;
  const double t = (p.z_top - C[2]) / d[2];
  const double qx = C[0] + t * d[0], qy = C[1] + t * d[1];
  // A change e of the ray direction moves its top point by t·(e − (e_z/d_z)·d).
  auto spread = [&](double ex, double ey) {
    const cv::Vec3d e = R * cv::Vec3d(ex, ey, 0.0);
    return t * (cv::norm(e) + std::abs(e[2] / d[2]) * cv::norm(d));
  };
  const double margin = 2.0 * reach * (spread(xu, yu) + spread(xv, yv)) + 1e-9;
  const cv::Point2d q(qx - p.centre.x, qy - p.centre.y);
  const double r = p.inner_radius - margin;
  return (r > 0.0 && q.dot(q) < r * r) || insideBy(p, qx, qy) > margin;
}

/// Pixels [u_min, u_max] × [v_min, v_max] of the image (inclusive).
struct PixelBox {
  int u_min, v_min, u_max, v_max;
  bool empty() const { return u_min > u_max || v_min > v_max; }
  bool contains(int u, int v) const { return u >= u_min && u <= u_max && v >= v_min && v <= v_max; }
};

/// The image box of the part of a prism in front of the camera (iRc^T = Rt, centre C): the
/// projections of that part's vertices (the prism's vertices in front of the near plane and
/// its edges' crossings of it), grown for the lens distortion, clipped to the image.
PixelBox imageBox(const Prism& p, const cv::Matx33d& Rt, const cv::Vec3d& C, const CameraRays& rays) {
  constexpr double kNear = 1e-3;  // metres in front of the camera
  const int w = static_cast<int>(rays.width), h = static_cast<int>(rays.height);
  std::vector<cv::Vec3d> pc;
  for (const cv::Point3d& X : p.vertices) pc.push_back(Rt * (cv::Vec3d(X.x, X.y, X.z) - C));
  double u_min = std::numeric_limits<double>::infinity(), v_min = u_min, u_max = -u_min, v_max = -u_min;
  auto add = [&](const cv::Vec3d& q) {
    const double u = rays.u0 + rays.px * q[0] / q[2], v = rays.v0 + rays.py * q[1] / q[2];
    u_min = std::min(u_min, u), u_max = std::max(u_max, u);
    v_min = std::min(v_min, v), v_max = std::max(v_max, v);
  };
  auto edge = [&](const cv::Vec3d& a, const cv::Vec3d& b) {
    if ((a[2] - kNear) * (b[2] - kNear) < 0.0) add(a + (b - a) * ((kNear - a[2]) / (b[2] - a[2])));
  };
  // vertices holds (bottom, top) per footprint corner: vertical edges, bottom and top rings.
  const std::size_t n = pc.size() / 2;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t next = (k + 1) % n;
    for (std::size_t level = 0; level < 2; ++level) {
      if (pc[2 * k + level][2] >= kNear) add(pc[2 * k + level]);
      edge(pc[2 * k + level], pc[2 * next + level]);
    }
    edge(pc[2 * k], pc[2 * k + 1]);
  }
  if (!(u_min <= u_max)) return {0, 0, -1, -1};  // wholly behind the camera
  // Distortion bends the box: grow it with the largest radial displacement.
  const double pad = 2.0 + std::ceil(std::abs(rays.kud) * (w + h));
  auto clip = [](double value, int hi) { return static_cast<int>(std::clamp(value, -1.0, static_cast<double>(hi))); };
  return {std::max(0, clip(std::floor(u_min - pad), w)), std::max(0, clip(std::floor(v_min - pad), h)),
          std::min(w - 1, clip(std::ceil(u_max + pad), w)), std::min(h - 1, clip(std::ceil(v_max + pad), h))};
}

/// A convex polygon of the image as half-planes a·u + b·v ≤ c, (a, b) of unit length (so a
/// margin is in pixels), and its bounding box.
struct ImagePolygon {
  std::vector<cv::Vec3d> edges;
  double u_min, v_min, u_max, v_max;
  float shade = 0.0f;  // the grey of the prism's face it is the image of

  /// From the vertices in order (either orientation); empty edges when degenerate (a face
  /// seen edge-on has no inside).
  explicit ImagePolygon(const std::vector<cv::Point2d>& q) {
    double area2 = 0.0;
    for (std::size_t i = 0; i < q.size(); ++i) {
      const cv::Point2d& a = q[i];
      const cv::Point2d& b = q[(i + 1) % q.size()];
      area2 += a.x * b.y - b.x * a.y;
    }
    u_min = v_min = std::numeric_limits<double>::infinity();
    u_max = v_max = -u_min;
    for (const cv::Point2d& p : q)
      u_min = std::min(u_min, p.x), v_min = std::min(v_min, p.y), u_max = std::max(u_max, p.x), v_max = std::max(v_max, p.y);
    if (std::abs(area2) < 1e-9) return;
    const double s = area2 > 0.0 ? 1.0 : -1.0;
    for (std::size_t i = 0; i < q.size(); ++i) {
      const cv::Point2d& a = q[i];
      const cv::Point2d& b = q[(i + 1) % q.size()];
      const double len = std::hypot(b.x - a.x, b.y - a.y);
      if (len < 1e-12) continue;
      const double ea = s * (b.y - a.y) / len, eb = -s * (b.x - a.x) / len;
      edges.emplace_back(ea, eb, ea * a.x + eb * a.y);
    }
  }

  /// Whether the rectangle [u0, u1] × [v0, v1] lies inside by more than margin (a convex
  /// polygon holds a rectangle when it holds its corners).
  bool holds(double u0, double v0, double u1, double v1, double margin) const {
    if (edges.empty()) return false;
    for (const cv::Vec3d& e : edges)
      for (double u : {u0, u1})
        for (double v : {v0, v1})
          if (e[0] * u + e[1] * v > e[2] - margin) return false;
    return true;
  }

  /// holds() of the point (u, v).
  bool holds(double u, double v, double margin) const {
    if (edges.empty() || u < u_min || u > u_max || v < v_min || v > v_max) return false;
    for (const cv::Vec3d& e : edges)
      if (e[0] * u + e[1] * v > e[2] - margin) return false;
    return true;
  }

  /// misses() of the point (u, v).
  bool misses(double u, double v, double margin) const {
    if (u < u_min - margin || u > u_max + margin || v < v_min - margin || v > v_max + margin) return true;
    if (edges.empty()) return false;
    for (const cv::Vec3d& e : edges)
      if (e[0] * u + e[1] * v > e[2] + margin) return true;
    return false;
  }

  /// Whether the rectangle lies outside by more than margin: separated along an axis of the
  /// rectangle or an edge normal of the polygon (the separating axis theorem: exact for two
  /// convex polygons).
  bool misses(double u0, double v0, double u1, double v1, double margin) const {
    if (u1 < u_min - margin || u0 > u_max + margin || v1 < v_min - margin || v0 > v_max + margin) return true;
    if (edges.empty()) return false;  // degenerate: only its box can tell
    for (const cv::Vec3d& e : edges) {
      const double nearest = std::min(e[0] * u0, e[0] * u1) + std::min(e[1] * v0, e[1] * v1);
      if (nearest > e[2] + margin) return true;
    }
    return false;
  }
};

/// The front faces of a prism seen by an undistorted camera (iRc^T = Rt, centre C), as image
/// polygons: a ray from outside a convex prism enters it through the front face whose image
/// holds the ray's pixel, so the front faces' images tile the prism's silhouette. Empty when
/// that does not hold or cannot be told exactly here (a vertex near or behind the camera, the
/// camera inside the prism, lens distortion: then the pixels cast their rays).
std::vector<ImagePolygon> frontFaces(const Prism& p, const cv::Matx33d& Rt, const cv::Vec3d& C,
                                     const CameraRays& rays) {
  constexpr double kNear = 1e-3;  // metres in front of the camera
  if (rays.distorted()) return {};
  std::vector<cv::Point2d> q;  // vertices' images: (bottom, top) per footprint corner
  for (const cv::Point3d& X : p.vertices) {
    const cv::Vec3d c = Rt * (cv::Vec3d(X.x, X.y, X.z) - C);
    if (c[2] < kNear) return {};
    q.emplace_back(rays.u0 + rays.px * c[0] / c[2], rays.v0 + rays.py * c[1] / c[2]);
  }
  const std::size_t n = q.size() / 2;
  std::vector<ImagePolygon> faces;
  auto ring = [&](std::size_t level) {
    std::vector<cv::Point2d> r;
    for (std::size_t k = 0; k < n; ++k) r.push_back(q[2 * k + level]);
    return r;
  };
  for (std::size_t i = 0; i < p.planes.size(); ++i) {
    if (p.planes[i].n.dot(C) <= p.planes[i].c) continue;  // the camera is not outside this face
    ImagePolygon face = i == 0 ? ImagePolygon(ring(1))
                        : i == 1 ? ImagePolygon(ring(0))
                                 : ImagePolygon({q[2 * (i - 2)], q[2 * ((i - 1) % n)],
                                                 q[2 * ((i - 1) % n) + 1], q[2 * (i - 2) + 1]});
    face.shade = p.shade[i];
    faces.push_back(std::move(face));
  }
  return faces;
}

struct Pose {
  cv::Matx33d R;  // iRc
  cv::Vec3d C;    // camera centre in I
};

Pose toPose(const vpHomogeneousMatrix& iTc) {
  Pose p;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) p.R(r, c) = iTc[r][c];
    p.C[r] = iTc[r][3];
  }
  return p;
}

/// The camera pose tau seconds after mid-exposure (constant linear and angular velocity).
vpHomogeneousMatrix poseDuringExposure(const vpHomogeneousMatrix& iTc, const Optics& optics,
                                       double tau) {
  vpTranslationVector t = iTc.getTranslationVector();
  for (unsigned k = 0; k < 3; ++k) t[k] += optics.velocity_i[static_cast<int>(k)] * tau;
  const vpThetaUVector tu(optics.angular_velocity_c[0] * tau, optics.angular_velocity_c[1] * tau,
                          optics.angular_velocity_c[2] * tau);
  return vpHomogeneousMatrix(t, iTc.getRotationMatrix() * vpRotationMatrix(tu));
}

double polygonArea(const std::array<vpImagePoint, 4>& q) {
  double a = 0.0;
  for (int i = 0; i < 4; ++i) {
    const vpImagePoint& p = q[i];
    const vpImagePoint& n = q[(i + 1) % 4];
    a += p.get_u() * n.get_v() - n.get_u() * p.get_v();
  }
  return 0.5 * std::abs(a);
}

}  // namespace

struct SceneRenderer::Impl {
  Scene scene;
  RenderParams params;
  FloorTexture texture;
  std::vector<Prism> prisms;
  std::vector<double> marker_cos, marker_sin;  // of each marker's yaw
  /// Per-frame buffers, kept between frames (no allocation per frame).
  struct Workspace {
    cv::Mat acc, one;  // CV_32F radiance, one exposure pose
  };
  mutable std::mutex workspace_mutex;
  mutable Workspace workspace;
  mutable std::mutex rays_mutex;
  mutable std::shared_ptr<const CameraRays> rays;

  /// A marker that does not lie flat (SceneMarker::flat()): its paper as a plane of its own
  /// with its own texture (a FloorTexture of the paper alone, in M's x and y), drawn over
  /// the floor before the obstacles.
  struct MarkerPlane {
    std::size_t marker;
    FloorTexture texture;
    cv::Matx33d iRm;
    cv::Vec3d origin, normal;  // the marker's centre and z_M, in I
    double half;               // half side of the paper square
  };
  std::vector<MarkerPlane> planes;

  static FloorTexture paperTexture(const SceneMarker& m, const Floor& floor) {
    Scene paper;
    const double half = m.paperHalfSideM();
    paper.floor.x_min = -half - 2.0 * floor.texel_m, paper.floor.x_max = half + 2.0 * floor.texel_m;
    paper.floor.y_min = -half - 2.0 * floor.texel_m, paper.floor.y_max = half + 2.0 * floor.texel_m;
    paper.floor.texel_m = floor.texel_m;
    paper.floor.octaves.clear();
    paper.floor.base_grey = paper.floor.outside_grey = m.paper_grey;
    paper.light.obstacles_cast_shadows = false;
    SceneMarker flat = m;
    flat.x = flat.y = flat.yaw = flat.tilt = flat.tilt_axis = flat.z = 0.0;
    paper.markers.push_back(std::move(flat));
    return FloorTexture(paper);
  }

  Impl(Scene s, RenderParams p) : scene(std::move(s)), params(p), texture(scene) {
    for (const Obstacle& o : scene.obstacles) prisms.push_back(makePrism(o, scene.light));
    for (std::size_t k = 0; k < scene.markers.size(); ++k) {
      const SceneMarker& m = scene.markers[k];
      marker_cos.push_back(std::cos(m.yaw));
      marker_sin.push_back(std::sin(m.yaw));
      if (m.flat()) continue;
      const vpHomogeneousMatrix iTm = m.iTm();
      cv::Matx33d R;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) R(i, j) = iTm[i][j];
      planes.push_back({k, paperTexture(m, scene.floor), R, cv::Vec3d(iTm[0][3], iTm[1][3], iTm[2][3]),
                        cv::Vec3d(R(0, 2), R(1, 2), R(2, 2)), m.paperHalfSideM()});
    }
  }

  /// Draws the paper of a marker that is not flat over rows [row_begin, row_end) of the
  /// floor in out: n×n sub-rays per pixel (RenderParams::supersampling, at least 2 for
  /// its anti-aliased outline), each that meets the paper from its printed side taking the
  /// paper's texture there (filtered over its share of the pixel's footprint on the
  /// paper's plane, and darkened by the floor's shadows beneath it), the others the floor.
  void drawMarkerPlane(const MarkerPlane& plane, const Pose& pose, const CameraRays& rays, cv::Mat& out,
                       int row_begin, int row_end) const;

  /// The marker's square (side_m) hit by the ray from the camera centre along d, in M's
  /// (x, y); false when the ray misses its plane, meets it from behind or outside the square.
  static bool hitsSquare(const MarkerPlane& plane, const cv::Vec3d& C, const cv::Vec3d& d, double half_side,
                         double& xm, double& ym, cv::Vec3d* at = nullptr) {
    const double denom = plane.normal.dot(d);
    if (!(denom < -1e-12)) return false;  // parallel, or the paper's back
    const double t = plane.normal.dot(plane.origin - C) / denom;
    if (!(t > 0.0)) return false;
    const cv::Vec3d X = C + t * d;
    const cv::Vec3d q = plane.iRm.t() * (X - plane.origin);
    xm = q[0], ym = q[1];
    if (at) *at = X;
    return std::abs(xm) <= half_side && std::abs(ym) <= half_side;
  }

  std::shared_ptr<const CameraRays> raysFor(const vpCameraParameters& cam, unsigned w,
                                            unsigned h) const {
    std::lock_guard<std::mutex> lock(rays_mutex);
    if (!rays || !rays->matches(cam, w, h)) rays = std::make_shared<CameraRays>(cam, w, h);
    return rays;
  }

  /// Renders rows [row_begin, row_end) of the camera at pose into out (CV_32F); adds
  /// weight × the hidden pixels of each marker's black square there to occluded_px.
  void renderPose(const Pose& pose, const CameraRays& rays, double weight, cv::Mat& out,
                  std::vector<double>& occluded_px, int row_begin, int row_end) const;

  /// Where in the image a marker's square can be (the pixels whose floor point can lie in it).
  struct MarkerWindow {
    std::size_t marker;
    double u_min, v_min, u_max, v_max;  // everywhere when the camera has distortion or a
                                        // corner is near or behind it
    bool holds(int u, int v) const { return u >= u_min && u <= u_max && v >= v_min && v <= v_max; }
  };

  /// The windows of the markers that can lie behind a pixel of box.
  std::vector<MarkerWindow> markerWindows(const Pose& pose, const CameraRays& rays, const PixelBox& box) const {
    constexpr double kInf = std::numeric_limits<double>::infinity();
    std::vector<MarkerWindow> windows;
    const cv::Matx33d Rt = pose.R.t();
    for (std::size_t m = 0; m < scene.markers.size(); ++m) {
      const SceneMarker& mk = scene.markers[m];
      MarkerWindow win{m, kInf, kInf, -kInf, -kInf};
      bool everywhere = rays.distorted();
      for (int k = 0; k < 4 && !everywhere; ++k) {
        // The square's corners on the floor: in front of an undistorted camera, the image of
        // the square is the quad of its corners' images.
        const double a = (k == 0 || k == 3 ? -0.5 : 0.5) * mk.side_m, b = (k < 2 ? -0.5 : 0.5) * mk.side_m;
        cv::Vec3d X(mk.x + marker_cos[m] * a - marker_sin[m] * b, mk.y + marker_sin[m] * a + marker_cos[m] * b, 0.0);
        if (!mk.flat()) {
          const vpColVector Xi = mk.iTm() * vpColVector{a, b, 0.0, 1.0};
          X = cv::Vec3d(Xi[0], Xi[1], Xi[2]);
        }
        const cv::Vec3d q = Rt * (X - pose.C);
        everywhere = q[2] < 1e-3;
        if (everywhere) break;
        const double u = rays.u0 + rays.px * q[0] / q[2], v = rays.v0 + rays.py * q[1] / q[2];
        win.u_min = std::min(win.u_min, u - 1.0), win.u_max = std::max(win.u_max, u + 1.0);
        win.v_min = std::min(win.v_min, v - 1.0), win.v_max = std::max(win.v_max, v + 1.0);
      }
      if (everywhere) win = {m, -kInf, -kInf, kInf, kInf};
      if (win.u_max >= box.u_min && win.u_min <= box.u_max && win.v_max >= box.v_min && win.v_min <= box.v_max)
        windows.push_back(win);
    }
    return windows;
  }

  /// Occlusion truth of pixel (u, v) covered by an obstacle for `share` of the frame: the
  /// floor point behind the pixel's centre, in each marker's square (of those whose window
  /// holds the pixel).
  void occludedTruth(const Pose& pose, const CameraRays& rays, int u, int v, double share,
                     const std::vector<MarkerWindow>& windows, std::vector<double>& occluded_px) const {
    bool any = false;
    for (const MarkerWindow& win : windows) any = any || win.holds(u, v);
    if (!any) return;
    const std::size_t i = static_cast<std::size_t>(v) * rays.width + u;
    const cv::Vec3d d = pose.R * cv::Vec3d(rays.x[i], rays.y[i], 1.0);
    if (!(d[2] < -1e-9 && pose.C[2] > 0.0)) return;
    const double t_floor = -pose.C[2] / d[2];
    const double X = pose.C[0] + t_floor * d[0], Y = pose.C[1] + t_floor * d[1];
    for (const MarkerWindow& win : windows) {
      if (!win.holds(u, v)) continue;
      const std::size_t m = win.marker;
      const SceneMarker& mk = scene.markers[m];
      if (!mk.flat()) {
        // The ray's point on the marker's own plane.
        const auto plane = std::find_if(planes.begin(), planes.end(), [m](const MarkerPlane& p) { return p.marker == m; });
        double xm, ym;
        if (plane != planes.end() && hitsSquare(*plane, pose.C, d, 0.5 * mk.side_m, xm, ym)) occluded_px[m] += share;
        continue;
      }
      const double ex = X - mk.x, ey = Y - mk.y;
      const double cs = marker_cos[m], sn = marker_sin[m];
      const double xm = cs * ex + sn * ey;
      const double ym = -sn * ex + cs * ey;
      if (std::abs(xm) <= 0.5 * mk.side_m && std::abs(ym) <= 0.5 * mk.side_m) occluded_px[m] += share;
    }
  }

  /// The longest image displacement (px) of floor points between duration/2 before and
  /// after the pose's instant: the motion blur's length for the exposure, the rolling
  /// shutter's shear for the readout.
  double imageMotionPx(const vpHomogeneousMatrix& iTc, const vpCameraParameters& cam,
                       unsigned w, unsigned h, const Optics& optics, double duration) const;

  /// The truth of the markers in view; scene_index[k] is the scene marker of truth.markers[k].
  FrameTruth groundTruth(const vpHomogeneousMatrix& iTc, const vpCameraParameters& cam,
                         unsigned w, unsigned h, const Optics& optics,
                         std::vector<std::size_t>* scene_index = nullptr) const;
};

void SceneRenderer::Impl::renderPose(const Pose& pose, const CameraRays& rays, double weight,
                                     cv::Mat& acc, std::vector<double>& occluded_px, int row_begin,
                                     int row_end) const {
  const unsigned w = rays.width, h = rays.height;
  const cv::Matx33d& R = pose.R;
  const cv::Vec3d& C = pose.C;
  if (C[2] <= 0.0) {
    acc.rowRange(row_begin, row_end).setTo(texture.outsideGrey());  // below the floor: nothing to see
    return;
  }
  const FloorPass floor(texture, rays, R, C, params.supersampling, static_cast<float>(params.mip_bias));
  floor.render(acc, params.vectorised, static_cast<unsigned>(row_begin), static_cast<unsigned>(row_end));
  for (const MarkerPlane& plane : planes) drawMarkerPlane(plane, pose, rays, acc, row_begin, row_end);
  if (prisms.empty()) return;

  // Obstacles: ray-cast n×n rays per pixel inside the image box of each prism in view,
  // against the prisms whose box holds the pixel.
  const cv::Matx33d Rt = R.t();
  std::vector<std::size_t> in_view;
  std::vector<PixelBox> boxes;
  PixelBox all{static_cast<int>(w), static_cast<int>(h), -1, -1};
  for (std::size_t k = 0; k < prisms.size(); ++k) {
    const PixelBox box = imageBox(prisms[k], Rt, C, rays);
    if (box.empty() || box.v_max < row_begin || box.v_min >= row_end) continue;  // not in these rows
    in_view.push_back(k);
    boxes.push_back(box);
    all = {std::min(all.u_min, box.u_min), std::min(all.v_min, box.v_min),
           std::max(all.u_max, box.u_max), std::max(all.v_max, box.v_max)};
  }
  all.v_min = std::max(all.v_min, row_begin), all.v_max = std::min(all.v_max, row_end - 1);
  if (in_view.empty() || all.empty()) return;

  // The box of all prisms, classified once per pose against each prism's front faces (exact,
  // with a margin) in tiles of 8×8 pixels, a mixed tile again in blocks of 2×2: no prism
  // reaches the block's rays (the floor stays), one prism covers all of them with one face
  // (that face's grey, no ray cast), or mixed (each pixel casts its rays as below). Only
  // the outlines cast rays; the pixels are what casting all of them gives.
  constexpr double kMargin = 1e-3;  // pixels: far above the rays' float rounding
  constexpr double kReach = 0.5;    // pixels: the sub-rays' offsets from the pixel's centre are below it
  enum : unsigned char { kMixed, kFloor, kCovered };
  std::vector<std::vector<ImagePolygon>> faces(in_view.size());
  if (params.obstacle_tiles)
    for (std::size_t k = 0; k < in_view.size(); ++k) faces[k] = frontFaces(prisms[in_view[k]], Rt, C, rays);
  const int box_w = all.u_max - all.u_min + 1, box_h = all.v_max - all.v_min + 1;
  std::vector<unsigned char> pixel_class(static_cast<std::size_t>(box_w) * box_h, kMixed);
  std::vector<float> pixel_shade(pixel_class.size(), 0.0f);
  // A mixed 2×2 block that one prism alone reaches: that prism (in_view's index) and the
  // faces that reach the block (bit i: faces[k][i]); kNoPrism otherwise.
  constexpr std::uint16_t kNoPrism = 0xFFFF;
  const int blocks_w = (box_w + 1) / 2;
  std::vector<std::uint16_t> block_prism(static_cast<std::size_t>(blocks_w) * ((box_h + 1) / 2), kNoPrism);
  std::vector<std::uint64_t> block_faces(block_prism.size(), 0);
  auto blockOf = [&](int u, int v) {
    return static_cast<std::size_t>((v - all.v_min) / 2) * blocks_w + static_cast<std::size_t>((u - all.u_min) / 2);
  };
  // Pixels [u0, u1] × [v0, v1]; false when mixed (nothing written). A 2×2 block (block)
  // also records the prism that alone reaches it, when one does.
  auto classify = [&](int u0, int v0, int u1, int v1, bool block) {
    const double a0 = u0 - kReach, b0 = v0 - kReach, a1 = u1 + kReach, b1 = v1 + kReach;
    int covered = 0, reaching = 0;
    float shade = 0.0f;
    std::size_t reaching_k = 0;
    std::uint64_t reaching_faces = 0;
    for (std::size_t k = 0; k < in_view.size(); ++k) {
      const PixelBox& box = boxes[k];
      if (u1 < box.u_min || u0 > box.u_max || v1 < box.v_min || v0 > box.v_max) continue;
      if (faces[k].empty()) return false;
      bool misses = true;
      const ImagePolygon* full = nullptr;
      std::uint64_t touching = 0;
      for (std::size_t i = 0; i < faces[k].size(); ++i) {
        const ImagePolygon& f = faces[k][i];
        if (!full && f.holds(a0, b0, a1, b1, kMargin)) full = &f;
        const bool face_misses = f.misses(a0, b0, a1, b1, kMargin);
        misses = misses && face_misses;
        if (!face_misses && i < 64) touching |= std::uint64_t{1} << i;
      }
      if (full) {
        shade = full->shade;
        if (++covered > 1) return false;  // which is nearer: the rays tell
      } else if (!misses) {
        if (!block || faces[k].size() > 64 || k >= kNoPrism) return false;
        ++reaching;
        reaching_k = k;
        reaching_faces = touching;
      }
    }
    if (reaching) {
      if (reaching == 1 && covered == 0) {
        block_prism[blockOf(u0, v0)] = static_cast<std::uint16_t>(reaching_k);
        block_faces[blockOf(u0, v0)] = reaching_faces;
      }
      return false;
    }
    for (int v = v0; v <= v1; ++v)
      for (int u = u0; u <= u1; ++u) {
        const std::size_t p = static_cast<std::size_t>(v - all.v_min) * box_w + (u - all.u_min);
        pixel_class[p] = covered ? kCovered : kFloor;
        pixel_shade[p] = shade;
      }
    return true;
  };
  for (int v0 = all.v_min; v0 <= all.v_max; v0 += 8)
    for (int u0 = all.u_min; u0 <= all.u_max; u0 += 8) {
      const int u1 = std::min(u0 + 7, all.u_max), v1 = std::min(v0 + 7, all.v_max);
      if (classify(u0, v0, u1, v1, false)) continue;
      for (int b = v0; b <= v1; b += 2)
        for (int a = u0; a <= u1; a += 2) classify(a, b, std::min(a + 1, u1), std::min(b + 1, v1), true);
    }

  const std::vector<MarkerWindow> windows = markerWindows(pose, rays, all);
  std::vector<const Prism*> here;  // the prisms whose box holds the current pixel
  const int ss_obstacle = std::max(1, params.obstacle_supersampling);
  for (int r = all.v_min; r <= all.v_max; ++r) {
    float* out = acc.ptr<float>(r);
    const unsigned char* row_class = pixel_class.data() + static_cast<std::size_t>(r - all.v_min) * box_w - all.u_min;
    const float* row_shade = pixel_shade.data() + static_cast<std::size_t>(r - all.v_min) * box_w - all.u_min;
    for (int c = all.u_min; c <= all.u_max; ++c) {
      if (row_class[c] == kFloor) continue;
      if (row_class[c] == kCovered) {
        // What the rays give: every one hits the face, the pixel is its grey.
        occludedTruth(pose, rays, c, r, weight, windows, occluded_px);
        out[c] = row_shade[c];
        continue;
      }
      here.clear();
      std::size_t here_k = 0;
      for (std::size_t k = 0; k < in_view.size(); ++k)
        if (boxes[k].contains(c, r)) {
          here.push_back(&prisms[in_view[k]]);
          here_k = k;
        }
      if (here.empty()) continue;
      // One prism whose front faces are known: the face whose image holds a sub-ray's point
      // is the face the ray enters by (see frontFaces), and a point outside all of them is
      // a ray that misses the prism; only the points within kMargin of an edge cast. The
      // prism alone in the pixel's box, or alone to reach its block (then only the faces
      // that reach the block can hold the point: the others miss all of it).
      const std::vector<ImagePolygon>* by_face = nullptr;
      std::uint64_t face_set = ~std::uint64_t{0};
      const std::size_t block = blockOf(c, r);
      if (block_prism[block] != kNoPrism) {
        by_face = &faces[block_prism[block]];
        face_set = block_faces[block];
      } else if (here.size() == 1 && !faces[here_k].empty() && faces[here_k].size() <= 64) {
        by_face = &faces[here_k];
      }
      const std::size_t i = static_cast<std::size_t>(r) * w + c;
      // Neighbour rays give the sub-pixel ray offsets (locally linear camera model).
      const std::size_t ir = c + 1 < static_cast<int>(w) ? i + 1 : i - 1;
      const std::size_t id = r + 1 < static_cast<int>(h) ? i + w : i - w;
      const double sr = c + 1 < static_cast<int>(w) ? 1.0 : -1.0;
      const double sd = r + 1 < static_cast<int>(h) ? 1.0 : -1.0;
      const double dxu = (rays.x[ir] - rays.x[i]) * sr, dyu = (rays.y[ir] - rays.y[i]) * sr;
      const double dxv = (rays.x[id] - rays.x[i]) * sd, dyv = (rays.y[id] - rays.y[i]) * sd;
      double shade_sum = 0.0;
      int hits = 0;
      if (!by_face && seesOnlyTop(*here.front(), here.size(), R, C, rays.x[i], rays.y[i], dxu, dyu, dxv, dyv,
                                  0.5 * (ss_obstacle - 1.0) / ss_obstacle)) {
        hits = ss_obstacle * ss_obstacle;  // what casting its rays gives, without casting them
        shade_sum = hits * static_cast<double>(here.front()->shade[0]);
      } else {
        for (int a = 0; a < ss_obstacle; ++a)
          for (int b = 0; b < ss_obstacle; ++b) {
            const double ou = (b + 0.5) / ss_obstacle - 0.5, ov = (a + 0.5) / ss_obstacle - 0.5;
            if (by_face) {
              // The sub-ray's point: its offsets are in pixels (an undistorted camera's rays
              // are linear in the pixel), within the rays' float rounding (~1e-5 px).
              const double su = c + ou, sv = r + ov;
              const ImagePolygon* in = nullptr;
              bool outside = true;
              for (std::uint64_t set = face_set & (~std::uint64_t{0} >> (64 - by_face->size())); set != 0;
                   set &= set - 1) {
                const ImagePolygon& f = (*by_face)[static_cast<std::size_t>(__builtin_ctzll(set))];
                if (f.holds(su, sv, kMargin)) {
                  in = &f;
                  break;
                }
                outside = outside && f.misses(su, sv, kMargin);
              }
              if (in) {
                ++hits;
                shade_sum += in->shade;
                continue;
              }
              if (outside) continue;
            }
            const cv::Vec3d dc(rays.x[i] + ou * dxu + ov * dxv, rays.y[i] + ou * dyu + ov * dyv, 1.0);
            const cv::Vec3d d = R * dc;
            double best = std::numeric_limits<double>::infinity();
            float shade = 0.0f;
            for (const Prism* p : here) {
              int face;
              const double t = hit(*p, C, d, face);
              if (t < best) {
                best = t;
                shade = p->shade[face];
              }
            }
            if (std::isfinite(best)) {
              ++hits;
              shade_sum += shade;
            }
          }
      }
      if (!hits) continue;
      const double n = ss_obstacle * ss_obstacle;
      occludedTruth(pose, rays, c, r, weight * hits / n, windows, occluded_px);
      const float cover = static_cast<float>(hits / n);
      out[c] = out[c] * (1.0f - cover) + static_cast<float>(shade_sum / hits) * cover;
    }
  }
}

void SceneRenderer::Impl::drawMarkerPlane(const MarkerPlane& plane, const Pose& pose, const CameraRays& rays,
                                          cv::Mat& out, int row_begin, int row_end) const {
  const int w = static_cast<int>(rays.width);
  // The paper in the camera frame: its centre o, normal n and axes ex, ey. A ray (x, y, 1)
  // meets its plane at t = n·o / n·(x, y, 1), at M's (ex·(p − o), ey·(p − o)), p = t·(x, y, 1).
  const cv::Matx33d Rt = pose.R.t();
  const cv::Matx33d cRm = Rt * plane.iRm;
  const cv::Vec3d o = Rt * (plane.origin - pose.C);
  const cv::Vec3d n(cRm(0, 2), cRm(1, 2), cRm(2, 2)), ex(cRm(0, 0), cRm(1, 0), cRm(2, 0)), ey(cRm(0, 1), cRm(1, 1), cRm(2, 1));
  const double no = n.dot(o);
  if (!(no < 0.0)) return;  // the camera is behind the paper's plane (or in it): it sees its back
  // The pixels the paper can cover: the image box of the paper clipped to the space in front
  // of the camera (z > 1e-3 m; Sutherland–Hodgman against that one plane); an undistorted
  // camera's box in pixels, every camera's in normalised coordinates, widened per pixel by
  // the pixel's own size.
  constexpr double kNear = 1e-3;
  cv::Vec3d corners[4];
  for (int k = 0; k < 4; ++k)
    corners[k] = o + cRm * cv::Vec3d(k == 0 || k == 3 ? -plane.half : plane.half, k < 2 ? -plane.half : plane.half, 0.0);
  double x_min = std::numeric_limits<double>::infinity(), y_min = x_min, x_max = -x_min, y_max = -x_min;
  auto extend = [&](const cv::Vec3d& q) {
    x_min = std::min(x_min, q[0] / q[2]), x_max = std::max(x_max, q[0] / q[2]);
    y_min = std::min(y_min, q[1] / q[2]), y_max = std::max(y_max, q[1] / q[2]);
  };
  for (int k = 0; k < 4; ++k) {
    const cv::Vec3d& a = corners[k];
    const cv::Vec3d& b = corners[(k + 1) % 4];
    if (a[2] > kNear) extend(a);
    if ((a[2] > kNear) != (b[2] > kNear)) extend(a + (b - a) * ((kNear - a[2]) / (b[2] - a[2])));
  }
  if (!(x_min <= x_max)) return;  // all behind the camera
  int u_min = 0, u_max = w - 1, v_min = row_begin, v_max = row_end - 1;
  if (!rays.distorted()) {
    const double big = 1e6;  // pixels: far outside any image, and inside int
    u_min = std::max(u_min, static_cast<int>(std::floor(std::max(-big, rays.u0 + rays.px * x_min))) - 1);
    u_max = std::min(u_max, static_cast<int>(std::ceil(std::min(big, rays.u0 + rays.px * x_max))) + 1);
    v_min = std::max(v_min, static_cast<int>(std::floor(std::max(-big, rays.v0 + rays.py * y_min))) - 1);
    v_max = std::min(v_max, static_cast<int>(std::ceil(std::min(big, rays.v0 + rays.py * y_max))) + 1);
  }
  if (u_min > u_max || v_min > v_max) return;
  const int ss = std::max(2, params.supersampling);
  const float bias = static_cast<float>(params.mip_bias);
  // Where the ray (x, y, 1) meets the plane, in M's (x, y); false when it meets the back.
  auto onPaper = [&](double x, double y, double& xm, double& ym) {
    const double denom = n[0] * x + n[1] * y + n[2];
    if (!(denom < -1e-12)) return false;
    const double t = no / denom;
    const cv::Vec3d d(t * x - o[0], t * y - o[1], t - o[2]);
    xm = ex.dot(d), ym = ey.dot(d);
    return true;
  };
  for (int r = v_min; r <= v_max; ++r) {
    float* row = out.ptr<float>(r);
    for (int c = u_min; c <= u_max; ++c) {
      const std::size_t i = static_cast<std::size_t>(r) * w + c;
      const double x = rays.x[i], y = rays.y[i];
      const double xu = rays.xu[i], yu = rays.yu[i], xv = rays.xv[i], yv = rays.yv[i];
      const double reach_x = std::abs(xu) + std::abs(xv), reach_y = std::abs(yu) + std::abs(yv);
      if (x + reach_x < x_min || x - reach_x > x_max || y + reach_y < y_min || y - reach_y > y_max) continue;
      // The pixel's footprint on the paper: how far its neighbours' rays land from its own.
      double xc, yc, xa, ya, xb, yb;
      if (!onPaper(x, y, xc, yc) || !onPaper(x + xu, y + yu, xa, ya) || !onPaper(x + xv, y + yv, xb, yb))
        continue;  // a ray that grazes the plane or meets its back: the floor stays
      const double reach = plane.half + 0.5 * std::max(std::abs(xa - xc) + std::abs(xb - xc), std::abs(ya - yc) + std::abs(yb - yc));
      if (std::abs(xc) > reach || std::abs(yc) > reach) continue;  // no sub-ray can be on the paper
      const double du2 = (xa - xc) * (xa - xc) + (ya - yc) * (ya - yc), dv2 = (xb - xc) * (xb - xc) + (yb - yc) * (yb - yc);
      const double footprint = std::sqrt(std::max(du2, dv2)) / ss;
      double sum = 0.0;
      int on_paper = 0;
      for (int a = 0; a < ss; ++a)
        for (int b = 0; b < ss; ++b) {
          const double ou = (b + 0.5) / ss - 0.5, ov = (a + 0.5) / ss - 0.5;
          double xm, ym;
          if (!onPaper(x + ou * xu + ov * xv, y + ou * yu + ov * yv, xm, ym) || std::abs(xm) > plane.half ||
              std::abs(ym) > plane.half)
            continue;
          ++on_paper;
          sum += plane.texture.sample(xm, ym, footprint, bias);
        }
      if (!on_paper) continue;
      // The floor's shadows at the point beneath the pixel's centre on the paper.
      const double t = no / (n[0] * x + n[1] * y + n[2]);
      const cv::Vec3d at = pose.C + pose.R * cv::Vec3d(t * x, t * y, t);
      const float shadow = texture.shadowFactor(at[0], at[1]);
      const double cover = static_cast<double>(on_paper) / (ss * ss);
      row[c] = static_cast<float>(row[c] * (1.0 - cover) + shadow * (sum / on_paper) * cover);
    }
  }
}

double SceneRenderer::Impl::imageMotionPx(const vpHomogeneousMatrix& iTc,
                                          const vpCameraParameters& cam, unsigned w, unsigned h,
                                          const Optics& optics, double duration) const {
  if (!(duration > 0.0)) return 0.0;
  // Displacement of the image corners and centre between the start and end of the duration,
  // for floor points seen there.
  double worst = 0.0;
  const vpHomogeneousMatrix a = poseDuringExposure(iTc, optics, -0.5 * duration).inverse();
  const vpHomogeneousMatrix b = poseDuringExposure(iTc, optics, 0.5 * duration).inverse();
  const Pose mid = toPose(iTc);
  for (double fu : {0.0, 0.5, 1.0})
    for (double fv : {0.0, 0.5, 1.0}) {
      double x, y;
      pixelToRay(cam, fu * (w - 1), fv * (h - 1), x, y);
      const cv::Vec3d d = mid.R * cv::Vec3d(x, y, 1.0);
      if (d[2] >= -1e-9) continue;
      const cv::Vec3d X = mid.C + (-mid.C[2] / d[2]) * d;
      double ua, va, ub, vb;
      const vpColVector Xi{X[0], X[1], X[2], 1.0};
      const vpColVector pa = a * Xi, pb = b * Xi;
      if (!projectToPixel(cam, pa[0], pa[1], pa[2], ua, va) ||
          !projectToPixel(cam, pb[0], pb[1], pb[2], ub, vb))
        continue;
      worst = std::max(worst, std::hypot(ub - ua, vb - va));
    }
  return worst;
}

FrameTruth SceneRenderer::Impl::groundTruth(const vpHomogeneousMatrix& iTc,
                                            const vpCameraParameters& cam, unsigned w,
                                            unsigned h, const Optics& optics,
                                            std::vector<std::size_t>* scene_index) const {
  FrameTruth truth;
  truth.iTc = iTc;
  truth.conditions.blur_sigma_px = optics.blur_sigma_px;
  truth.conditions.noise_sigma = optics.noise_sigma;
  truth.conditions.motion_blur_px = imageMotionPx(iTc, cam, w, h, optics, optics.exposure_s);
  truth.conditions.rolling_shutter_px = imageMotionPx(iTc, cam, w, h, optics, optics.rolling_shutter_s);
  truth.conditions.illumination_gradient = optics.illumination_gradient;
  const vpHomogeneousMatrix cTi = iTc.inverse();
  const double margin = params.in_view_margin_px;
  for (std::size_t index = 0; index < scene.markers.size(); ++index) {
    const SceneMarker& m = scene.markers[index];
    MarkerTruth mt;
    mt.id = m.id;
    mt.dictionary = m.dictionary;
    mt.side_m = m.side_m;
    mt.iTm = m.iTm();
    mt.cTm = cTi * mt.iTm;
    bool all_in_front = true, any_inside = false, all_inside = true;
    const auto corners = markerCornersInMarkerFrame(m.side_m);
    for (int k = 0; k < 4; ++k) {
      const vpColVector Xm{corners[k].x, corners[k].y, corners[k].z, 1.0};
      const vpColVector Xc = mt.cTm * Xm;
      double u, v;
      if (!projectToPixel(cam, Xc[0], Xc[1], Xc[2], u, v)) {
        all_in_front = false;
        continue;
      }
      mt.corners[k].set_uv(u, v);
      const bool inside = u >= -margin && v >= -margin && u <= w - 1 + margin && v <= h - 1 + margin;
      any_inside = any_inside || inside;
      all_inside = all_inside && u >= 0 && v >= 0 && u <= w - 1 && v <= h - 1;
    }
    if (!all_in_front || !any_inside) continue;
    mt.fully_visible = all_inside;
    if (!m.strokes.empty()) mt.perturbations.push_back(perturbation::kStrokes);
    if (!all_inside) mt.perturbations.push_back(perturbation::kTruncated);
    // Shadowed when any corner or the centre lies in a (partial) shadow.
    bool shadowed = texture.shadowFactor(m.x, m.y) < 0.97f;
    for (int k = 0; k < 4 && !shadowed; ++k) {
      const vpColVector Xi = mt.iTm * vpColVector{corners[k].x, corners[k].y, 0.0, 1.0};
      shadowed = texture.shadowFactor(Xi[0], Xi[1]) < 0.97f;
    }
    if (shadowed) mt.perturbations.push_back(perturbation::kShadow);
    if (truth.conditions.motion_blur_px >= 0.5) mt.perturbations.push_back(perturbation::kMotionBlur);
    truth.markers.push_back(mt);
    if (scene_index) scene_index->push_back(index);
  }
  return truth;
}

SceneRenderer::SceneRenderer(Scene scene, RenderParams params)
    : impl_(std::make_unique<Impl>(std::move(scene), params)) {}
SceneRenderer::~SceneRenderer() = default;
SceneRenderer::SceneRenderer(SceneRenderer&&) noexcept = default;
SceneRenderer& SceneRenderer::operator=(SceneRenderer&&) noexcept = default;

const Scene& SceneRenderer::scene() const { return impl_->scene; }

bool SceneRenderer::vectorisedFloorAvailable() { return FloorPass::vectorisedAvailable(); }

FrameTruth SceneRenderer::truth(const vpHomogeneousMatrix& iTc, const vpCameraParameters& cam,
                                unsigned width, unsigned height, const Optics& optics) const {
  return impl_->groundTruth(iTc, cam, width, height, optics);
}

RenderedFrame SceneRenderer::render(const vpHomogeneousMatrix& iTc, const vpCameraParameters& cam,
                                    unsigned width, unsigned height, const Optics& optics) const {
  RenderedFrame f;
  render(iTc, cam, width, height, optics, f.image, f.truth);
  return f;
}

void SceneRenderer::render(const vpHomogeneousMatrix& iTc, const vpCameraParameters& cam,
                           unsigned width, unsigned height, const Optics& optics,
                           vpImage<unsigned char>& image, FrameTruth& truth) const {
  const auto rays = impl_->raysFor(cam, width, height);
  std::vector<std::size_t> scene_index;
  truth = impl_->groundTruth(iTc, cam, width, height, optics, &scene_index);
  // The renderer's buffers unless another thread renders with them now (then this call's own).
  std::unique_lock<std::mutex> lock(impl_->workspace_mutex, std::try_to_lock);
  Impl::Workspace own;
  Impl::Workspace& ws = lock.owns_lock() ? impl_->workspace : own;
  ws.acc.create(static_cast<int>(height), static_cast<int>(width), CV_32F);
  cv::Mat& acc = ws.acc;
  std::vector<double> occluded_px(impl_->scene.markers.size(), 0.0);

  // Motion blur: the exposure as an average of poses spread evenly over it.
  const double blur_px = truth.conditions.motion_blur_px;
  int n = 1;
  if (blur_px > 0.0)
    n = std::clamp(static_cast<int>(std::ceil(blur_px * impl_->params.motion_samples_per_px)) + 1,
                   1, std::max(1, impl_->params.max_motion_samples));
  // Rolling shutter: bands of rows, each at the instant of its middle row, so that
  // neighbouring bands' poses move the image of the floor by about a quarter of a pixel
  // (imageMotionPx samples floor points; nearer obstacle tops move more).
  const int rows = static_cast<int>(height);
  int bands = 1;
  if (truth.conditions.rolling_shutter_px > 0.0)
    bands = std::clamp(static_cast<int>(std::ceil(4.0 * truth.conditions.rolling_shutter_px)), 1,
                       std::max(1, std::min(impl_->params.max_shutter_bands, rows)));
  // Each band (and each motion sample) at its pose: tau after the given pose's instant.
  auto renderAt = [&](double exposure_tau, double weight, cv::Mat& into) {
    for (int b = 0; b < bands; ++b) {
      const int r0 = rows * b / bands, r1 = rows * (b + 1) / bands;
      double tau = exposure_tau;
      if (bands > 1) tau += (0.5 * (r0 + r1 - 1) / std::max(1, rows - 1) - 0.5) * optics.rolling_shutter_s;
      const vpHomogeneousMatrix moved = n > 1 || bands > 1 ? poseDuringExposure(iTc, optics, tau) : iTc;
      impl_->renderPose(toPose(moved), *rays, weight, into, occluded_px, r0, r1);
    }
  };
  if (n == 1) {
    renderAt(0.0, 1.0, acc);
  } else {
    cv::Mat& one = ws.one;
    one.create(acc.size(), CV_32F);
    acc.setTo(0.0f);
    for (int k = 0; k < n; ++k) {
      renderAt(((k + 0.5) / n - 0.5) * optics.exposure_s, 1.0 / n, one);
      acc += one * (1.0 / n);
    }
  }

  // Occlusion ground truth: hidden pixels of the black square over its image area.
  for (std::size_t k = 0; k < truth.markers.size(); ++k) {
    MarkerTruth& mt = truth.markers[k];
    const double hidden = occluded_px[scene_index[k]];
    if (hidden <= 0.0) continue;
    mt.occluded_fraction = std::min(1.0, hidden / std::max(1.0, polygonArea(mt.corners)));
    mt.fully_visible = false;
    mt.perturbations.push_back(perturbation::kOcclusion);
  }

  // Illumination: a linear gradient and radial vignetting over the scene's radiance.
  if (optics.illumination_gradient != 0.0 || optics.vignetting != 0.0) {
    const double ga = optics.illumination_gradient * std::cos(optics.illumination_angle) / width;
    const double gb = optics.illumination_gradient * std::sin(optics.illumination_angle) / width;
    const double r2_norm = 4.0 / (static_cast<double>(width) * width +
                                  static_cast<double>(height) * height);
    for (unsigned r = 0; r < height; ++r) {
      float* p = acc.ptr<float>(r);
      const double dv = r - cam.get_v0();
      for (unsigned c = 0; c < width; ++c) {
        const double du = c - cam.get_u0();
        p[c] *= static_cast<float>((1.0 + ga * du + gb * dv) *
                                   (1.0 - optics.vignetting * (du * du + dv * dv) * r2_norm));
      }
    }
  }
  if (optics.exposure_gain != 1.0) acc *= optics.exposure_gain;
  if (optics.blur_sigma_px > 0.0) {
    // The Gaussian's taps down to a thousandth of the centre's weight (a quarter of a grey
    // level at full contrast): radius ⌊σ·√(2 ln 1000)⌋, 3×3 at the twin's σ = 0.5 where
    // OpenCV's default for float images (8σ + 1) would take 5×5 for taps of 3·10⁻⁴.
    const int radius = std::max(1, static_cast<int>(optics.blur_sigma_px * std::sqrt(2.0 * std::log(1000.0))));
    cv::GaussianBlur(acc, acc, cv::Size(2 * radius + 1, 2 * radius + 1), optics.blur_sigma_px,
                     optics.blur_sigma_px, cv::BORDER_REFLECT);
  }
  if (optics.noise_sigma > 0.0) {
    addGaussianNoise(acc, optics.noise_sigma, optics.seed, impl_->params.vectorised);
  }
  image.resize(height, width);
  cv::Mat out(static_cast<int>(height), static_cast<int>(width), CV_8U, image.bitmap);
  acc.convertTo(out, CV_8U);  // rounds and saturates
}

}  // namespace airground::render

#include "airground/mission/world_file.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <regex>
#include <set>

#include "airground/core/yaml_reader.h"
#include "airground/calib/extrinsics_file.h"
#include "airground/render/lens_distortion.h"
#include "airground/mission/twin_scene.h"
#include "airground/mission/visp_conversions.h"
#include "airground/perception/camera_file.h"

namespace airground::mission {
namespace {

std::string format2(const Eigen::Vector2d& p) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "(%.2f, %.2f)", p.x(), p.y());
  return buffer;
}

// The ranges of docs/mission.md ("Ranges"): wide enough for any world the twin can run,
// narrow enough that no rate overflows the scheduler's nanosecond ticks, no size asks for
// more memory than kMaxWorldBytes and no name makes a log line megabytes long.
constexpr double kCoordinate = 1000.0;  // m, any position or vertex
constexpr double kAngle = 100.0;        // rad, any yaw or rpy angle
constexpr std::size_t kMaxName = 64;
constexpr long long kMaxMarkers = 1000, kMaxObstacles = 1000, kMaxUgvs = 100, kMaxVertices = 1000;

/// What the world file's reader needs beyond the YAML: where relative paths start.
class Context {
public:
  explicit Context(std::string source) : source_(std::move(source)) {}
  const std::string& source() const { return source_; }
  /// A path the world file names, relative to the world file's folder unless absolute.
  std::string resolve(const std::string& path) const {
    const std::filesystem::path p(path);
    if (p.is_absolute()) return path;
    return (std::filesystem::path(source_).parent_path() / p).lexically_normal().string();
  }

private:
  std::string source_;
};

Eigen::VectorXd vector(const YamlNode& node, std::size_t size, double lo = -kCoordinate, double hi = kCoordinate) {
  const std::vector<double> v = node.numbers(size, lo, hi);
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

Polygon polygon(const YamlNode& node) {
  Polygon p;
  for (const YamlNode& vertex : node.list(3, kMaxVertices)) p.push_back(vector(vertex, 2));
  return p;
}

std::vector<YamlMap> maps(const YamlNode& node, std::size_t min_size, std::size_t max_size) {
  std::vector<YamlMap> items;
  for (const YamlNode& item : node.list(min_size, max_size)) items.emplace_back(item);
  return items;
}

SearchArea readArea(YamlMap r) {
  SearchArea area;
  const std::string type = r.string("type", kMaxName);
  if (type == "rectangle") {
    const Eigen::Vector2d lo = vector(r.get("min"), 2);
    const Eigen::Vector2d hi = vector(r.get("max"), 2);
    area.boundary = {lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()}};
    area.is_rectangle = true;
  } else if (type == "polygon") {
    area.boundary = polygon(r.get("vertices"));
  } else {
    r.fail("type", "must be rectangle or polygon, got " + quotedValue(type));
  }
  r.finish();
  return area;
}

MarkerSpec readMarker(YamlMap r) {
  MarkerSpec m;
  m.id = static_cast<int>(r.integer("id", 0, 1023));
  m.position = vector(r.get("position"), 2);
  m.yaw = r.number("yaw", -kAngle, kAngle, m.yaw);
  m.size = r.number("size", 0.01, 1.0);
  m.margin = r.number("margin", 0.0, 1.0, m.size / 4.0);
  m.strokes = static_cast<int>(r.integer("strokes", 0, 20, m.strokes));
  r.finish();
  return m;
}

Obstacle readObstacle(YamlMap r) {
  Obstacle o;
  const std::string shape = r.string("shape", kMaxName);
  if (shape == "circle") {
    o.shape = Obstacle::Shape::kCircle;
    o.center = vector(r.get("center"), 2);
    o.radius = r.number("radius", 0.001, kCoordinate);
  } else if (shape == "box") {
    o.shape = Obstacle::Shape::kBox;
    o.center = vector(r.get("center"), 2);
    o.size = vector(r.get("size"), 2, 0.001, 2 * kCoordinate);
    o.yaw = r.number("yaw", -kAngle, kAngle, 0.0);
  } else if (shape == "polygon") {
    o.shape = Obstacle::Shape::kPolygon;
    o.vertices = polygon(r.get("vertices"));
  } else {
    r.fail("shape", "must be circle, box or polygon, got " + quotedValue(shape));
  }
  o.height = r.number("height", 0.01, 100.0, o.height);
  r.finish();
  return o;
}

UavSpec readUav(YamlMap r) {
  UavSpec u;
  u.name = r.string("name", u.name, kMaxName);
  const YamlNode start_node = r.get("start");
  const std::vector<YamlNode> start = start_node.list(4, 4);  // x, y, z, yaw
  u.start = {start[0].number(-kCoordinate, kCoordinate), start[1].number(-kCoordinate, kCoordinate),
             start[2].number(0.0, 100.0)};  // z: on or above the floor
  u.start_yaw = start[3].number(-kAngle, kAngle);
  u.mass = r.number("mass", 0.01, 100.0, u.mass);
  if (r.has("inertia")) u.inertia = vector(r.get("inertia"), 3, 1e-6, 100.0);
  u.max_thrust = r.number("max_thrust", 0.01, 10000.0, u.max_thrust);
  u.radius = r.number("radius", 0.01, 10.0, u.radius);
  u.coverage_altitude = r.number("coverage_altitude", 0.1, 100.0, u.coverage_altitude);
  u.coverage_speed = r.number("coverage_speed", 0.01, 20.0, u.coverage_speed);
  u.lane_spacing = r.number("lane_spacing", 0.01, 100.0, u.lane_spacing);
  r.finish();
  return u;
}

UgvSpec readUgv(YamlMap r) {
  UgvSpec g;
  g.name = r.string("name", kMaxName);
  const std::vector<YamlNode> start = r.get("start").list(3, 3);  // x, y, yaw
  g.start = {start[0].number(-kCoordinate, kCoordinate), start[1].number(-kCoordinate, kCoordinate),
             start[2].number(-kAngle, kAngle)};
  g.radius = r.number("radius", 0.01, 10.0, g.radius);
  g.max_linear_speed = r.number("max_linear_speed", 0.001, 100.0, g.max_linear_speed);
  g.max_angular_speed = r.number("max_angular_speed", 0.001, 100.0, g.max_angular_speed);
  g.max_linear_accel = r.number("max_linear_accel", 0.001, 1000.0, g.max_linear_accel);
  g.max_angular_accel = r.number("max_angular_accel", 0.001, 1000.0, g.max_angular_accel);
  r.finish();
  return g;
}

CameraSpec readCamera(YamlMap r) {
  CameraSpec c;
  c.width = static_cast<int>(r.integer("width", 16, 4096));
  c.height = static_cast<int>(r.integer("height", 16, 4096));
  YamlMap k = r.map("intrinsics");
  c.px = k.number("px", 1.0, 1e5);
  c.py = k.number("py", 1.0, 1e5);
  c.u0 = k.number("u0", 0.0, c.width);
  c.v0 = k.number("v0", 0.0, c.height);
  k.finish();
  if (auto d = r.optionalMap("distortion")) {
    c.kud = d->number("kud", -10.0, 10.0, 0.0);
    // Without kdu, the best inverse of kud over the image: the twin renders with kud's
    // exact inverse, and the UAV undistorts its detections through ViSP with kdu.
    c.kdu = d->has("kdu") ? d->number("kdu", -10.0, 10.0)
                          : render::fitInverseKdu(c.px, c.py, c.u0, c.v0, c.kud, static_cast<unsigned>(c.width),
                                                    static_cast<unsigned>(c.height));
    d->finish();
  }
  c.body_T_camera = downwardCameraPose();
  if (auto e = r.optionalMap("extrinsics")) {
    c.body_T_camera.translation() = vector(e->get("translation"), 3, -10.0, 10.0);
    c.body_T_camera.linear() = rotationFromRpy(vector(e->get("rpy"), 3, -kAngle, kAngle));
    e->finish();
  }
  c.frame_rate = r.number("frame_rate", 0.1, 240.0);
  c.exposure = r.number("exposure", 0.0, 1.0, c.exposure);
  r.finish();
  return c;
}

/// The calibration files the UAV believes (intrinsics + distortion in the camera file that
/// `airground detect --camera` reads, BTC in the extrinsics file of `airground calib
/// extrinsics`); a file that cannot be read fails naming the field and the file.
CameraCalibration readCalibration(YamlMap r, const Context& ctx, const CameraSpec& truth) {
  CameraCalibration c;
  if (auto node = r.optional("camera")) {
    c.camera_file = node->string();
    auto camera = perception::readCameraFile(ctx.resolve(c.camera_file), "", static_cast<unsigned>(truth.width),
                                             static_cast<unsigned>(truth.height));
    if (!camera) node->fail("cannot be used: " + camera.error().message);
    if (camera->width == 0 || camera->height == 0) {
      camera->width = static_cast<unsigned>(truth.width);
      camera->height = static_cast<unsigned>(truth.height);
    }
    c.camera = *camera;
  }
  if (auto node = r.optional("extrinsics")) {
    c.extrinsics_file = node->string();
    auto extrinsics = calib::readExtrinsicsFile(ctx.resolve(c.extrinsics_file));
    if (!extrinsics) node->fail("cannot be used: " + extrinsics.error().message);
    c.body_T_camera = toEigen(extrinsics->bTc);
  }
  if (!c.camera && !c.body_T_camera) r.node().fail("must name a camera file, an extrinsics file or both");
  r.finish();
  return c;
}

/// The `error_sources` section (docs/mission.md): each a non-negative size; a name it does
/// not know is refused as any unknown field is.
ErrorSources readErrorSources(YamlMap r) {
  ErrorSources e;
  if (auto k = r.optionalMap("intrinsics")) {
    e.intrinsics_focal = k->number("focal", 0.0, 0.5, 0.0);
    e.intrinsics_principal_point_px = k->number("principal_point", 0.0, 100.0, 0.0);
    k->finish();
  }
  if (auto x = r.optionalMap("extrinsics")) {
    e.extrinsics_rotation_deg = x->number("rotation_deg", 0.0, 45.0, 0.0);
    e.extrinsics_translation_m = x->number("translation", 0.0, 1.0, 0.0);
    x->finish();
  }
  e.time_offset_s = r.number("time_offset", 0.0, 1.0, 0.0);
  e.time_jitter_s = r.number("time_jitter", 0.0, 0.5, 0.0);
  if (r.has("image_noise")) e.image_noise = r.number("image_noise", 0.0, 100.0);
  if (r.has("jpeg_quality")) e.jpeg_quality = static_cast<int>(r.integer("jpeg_quality", 1, 100));
  e.print_scale = r.number("print_scale", 0.0, 0.5, 0.0);
  if (auto l = r.optionalMap("lighting")) {
    e.lighting_gradient = l->number("gradient", 0.0, 1.0, 0.0);
    e.vignetting = l->number("vignetting", 0.0, 0.9, 0.0);
    l->finish();
  }
  if (r.has("exposure")) e.exposure_s = r.number("exposure", 0.0, 0.1);
  e.rolling_shutter_s = r.number("rolling_shutter", 0.0, 0.1, 0.0);
  e.marker_tilt_deg = r.number("marker_tilt", 0.0, 30.0, 0.0);
  r.finish();
  return e;
}

World readWorld(YamlMap top, const Context& ctx) {
  World w;
  const YamlNode version = top.get("version");
  w.version = static_cast<int>(version.integer());
  if (w.version != kWorldFileVersion)
    version.fail("is " + std::to_string(w.version) + ", this airground reads version " + std::to_string(kWorldFileVersion));
  w.seed = top.get("seed").unsignedInteger();
  w.marker_dictionary = top.string("marker_dictionary", w.marker_dictionary, kMaxName);
  w.area = readArea(top.map("area"));
  for (auto& m : maps(top.get("markers"), 0, kMaxMarkers)) w.markers.push_back(readMarker(std::move(m)));
  if (auto obstacles = top.optional("obstacles"))
    for (auto& o : maps(*obstacles, 0, kMaxObstacles)) w.obstacles.push_back(readObstacle(std::move(o)));
  w.uav = readUav(top.map("uav"));
  for (auto& g : maps(top.get("ugvs"), 0, kMaxUgvs)) w.ugvs.push_back(readUgv(std::move(g)));
  w.camera = readCamera(top.map("camera"));
  if (top.has("calibration")) w.calibration = readCalibration(top.map("calibration"), ctx, w.camera);
  if (auto m = top.optionalMap("motion_capture")) {
    w.motion_capture.rate = m->number("rate", 1.0, 1000.0, w.motion_capture.rate);
    w.motion_capture.position_noise = m->number("position_noise", 0.0, 1.0, w.motion_capture.position_noise);
    w.motion_capture.orientation_noise = m->number("orientation_noise", 0.0, 1.0, w.motion_capture.orientation_noise);
    m->finish();
  }
  if (auto l = top.optionalMap("lidar")) {
    w.lidar.rays = static_cast<int>(l->integer("rays", 3, 100000, w.lidar.rays));
    w.lidar.range_min = l->number("range_min", 0.01, 100.0, w.lidar.range_min);
    w.lidar.range_max = l->number("range_max", 0.01, 1000.0, w.lidar.range_max);
    w.lidar.rate = l->number("rate", 0.1, 1000.0, w.lidar.rate);
    w.lidar.range_noise = l->number("range_noise", 0.0, 10.0, w.lidar.range_noise);
    l->finish();
  }
  if (auto e = top.optionalMap("error_sources")) w.error_sources = readErrorSources(std::move(*e));
  if (auto m = top.optionalMap("mission")) {
    w.mission.reach_radius = m->number("reach_radius", 0.01, 10.0, w.mission.reach_radius);
    w.mission.time_limit = m->number("time_limit", 1.0, 86400.0, w.mission.time_limit);
    w.mission.dynamics_rate = m->number("dynamics_rate", 500.0, 10000.0, w.mission.dynamics_rate);
    w.mission.planner_rate = m->number("planner_rate", 0.1, 1000.0, w.mission.planner_rate);
    if (auto t = m->optional("command_timeout")) {
      w.mission.command_timeout = t->number(0.001, 60.0);
      if (!(w.mission.command_timeout > 1.0 / w.mission.planner_rate))
        t->fail("must be longer than one planner period, 1/mission.planner_rate: the base would stop between two commands");
    } else {
      // Not given: 0.5 s, or two planner periods for a planner slower than 4 Hz.
      w.mission.command_timeout = std::max(0.5, 2.0 / w.mission.planner_rate);
    }
    if (auto d = m->optional("detector")) {
      w.mission.detector = d->string(kMaxName);
      if (const std::string problem = detectorProblem(w.mission.detector, w.marker_dictionary); !problem.empty())
        d->fail(problem);
    }
    m->finish();
  }
  top.finish();
  return w;
}

/// Ids a dictionary named like OpenCV's ("DICT_4X4_50") holds, or 0 if the name is not one.
int dictionarySize(const std::string& name) {
  static const std::regex aruco("DICT_([4-7])X\\1_(50|100|250|1000)");
  std::smatch match;
  if (std::regex_match(name, match, aruco)) return std::stoi(match[2]);
  if (name == "DICT_ARUCO_ORIGINAL") return 1024;
  // OpenCV's copies of the AprilTag families (the tags of each family's own generator).
  if (name == "DICT_APRILTAG_16h5") return 30;
  if (name == "DICT_APRILTAG_25h9") return 35;
  if (name == "DICT_APRILTAG_36h10") return 2320;
  if (name == "DICT_APRILTAG_36h11") return 587;
  return 0;
}

}  // namespace

std::uint64_t estimatedWorldMemory(const World& w) {
  const TwinSceneParams scene;
  Eigen::Vector2d lo = w.area.boundary.empty() ? Eigen::Vector2d::Zero() : w.area.boundary.front(), hi = lo;
  for (const auto& p : w.area.boundary) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const Eigen::Vector2d extent = (hi - lo).array() + 2.0 * scene.floor_border;
  // The floor is built as 32-bit floats with a float scratch copy, then kept as 8-bit mip
  // levels (4/3 of the base): about 12 bytes per texel at the peak.
  const double texels = (extent.x() / scene.texel_m + 1.0) * (extent.y() / scene.texel_m + 1.0);
  // Each camera frame: float radiance, exposure pose and noise buffers, and the 8-bit image.
  const double pixels = static_cast<double>(std::max(w.camera.width, 0)) * std::max(w.camera.height, 0);
  const double bytes = 12.0 * texels + 16.0 * pixels + 64.0 * std::max(w.lidar.rays, 0);
  return bytes >= 1.8e19 ? std::numeric_limits<std::uint64_t>::max() : static_cast<std::uint64_t>(bytes);
}

Status validateWorld(const World& w, const std::string& source) {
  auto fail = [&](const std::string& field, const std::string& problem) {
    return Status(makeError(source + ": field '" + field + "': " + problem));
  };
  auto positive = [](double v) { return v > 0.0 && std::isfinite(v); };

  if (w.area.boundary.size() < 3) return fail("area", "needs at least 3 vertices");
  if (w.area.is_rectangle && !(w.area.boundary[2].x() > w.area.boundary[0].x() && w.area.boundary[2].y() > w.area.boundary[0].y()))
    return fail("area.max", "must be greater than area.min on both axes");
  if (const std::uint64_t bytes = estimatedWorldMemory(w); bytes > kMaxWorldMemoryBytes) {
    char buffer[200];
    std::snprintf(buffer, sizeof buffer, "the twin would need about %.1f GiB (floor texture and camera images), more than the limit of %.0f GiB",
                  static_cast<double>(bytes) / (1ull << 30), static_cast<double>(kMaxWorldMemoryBytes) / (1ull << 30));
    return fail("area", buffer);
  }
  const int ids = dictionarySize(w.marker_dictionary);
  if (ids == 0) return fail("marker_dictionary", quotedValue(w.marker_dictionary) + " is not an ArUco dictionary such as DICT_4X4_50");
  if (const std::string problem = detectorProblem(w.mission.detector, w.marker_dictionary); !problem.empty())
    return fail("mission.detector", problem);
  if (w.markers.empty()) return fail("markers", "must list at least one marker");

  std::map<int, std::size_t> seen_ids;
  for (std::size_t i = 0; i < w.markers.size(); ++i) {
    const MarkerSpec& m = w.markers[i];
    const std::string f = "markers[" + std::to_string(i) + "]";
    if (m.id < 0 || m.id >= ids) return fail(f + ".id", std::to_string(m.id) + " is not in " + w.marker_dictionary + " (0.." + std::to_string(ids - 1) + ")");
    if (auto [it, fresh] = seen_ids.emplace(m.id, i); !fresh)
      return fail(f + ".id", "repeats id " + std::to_string(m.id) + " of markers[" + std::to_string(it->second) + "]");
    if (!positive(m.size)) return fail(f + ".size", "must be positive");
    if (m.size != w.markers.front().size)  // the detector's a = f·d/z has one d
      return fail(f + ".size", "differs from markers[0].size: the UAV's detector expects one marker size");
    if (m.margin < 0.0) return fail(f + ".margin", "must not be negative");
    if (m.strokes < 0) return fail(f + ".strokes", "must not be negative");
    const double half = m.size / 2.0 + m.margin;
    const Eigen::Rotation2Dd r(m.yaw);
    for (const Eigen::Vector2d& corner : {Eigen::Vector2d(-half, -half), Eigen::Vector2d(half, -half),
                                         Eigen::Vector2d(half, half), Eigen::Vector2d(-half, half)})
      if (!contains(w.area.boundary, m.position + r * corner))
        return fail(f + ".position", "marker " + std::to_string(m.id) + " at " + format2(m.position) + " is outside the search area");
    for (std::size_t k = 0; k < w.obstacles.size(); ++k)
      if (signedDistance(w.obstacles[k], m.position) < 0.0)
        return fail(f + ".position", "marker " + std::to_string(m.id) + " at " + format2(m.position) + " is under obstacles[" + std::to_string(k) + "]");
  }

  for (std::size_t k = 0; k < w.obstacles.size(); ++k) {
    const Obstacle& o = w.obstacles[k];
    const std::string f = "obstacles[" + std::to_string(k) + "]";
    if (o.shape == Obstacle::Shape::kCircle && !positive(o.radius)) return fail(f + ".radius", "must be positive");
    if (o.shape == Obstacle::Shape::kBox && !(positive(o.size.x()) && positive(o.size.y()))) return fail(f + ".size", "must be positive");
    if (!positive(o.height)) return fail(f + ".height", "must be positive");
  }

  // Start footprints: the UAV first, then each UGV; none may overlap another or an obstacle.
  struct Footprint { std::string field; Eigen::Vector2d at; double radius; };
  std::vector<Footprint> footprints = {{"uav.start", w.uav.start.head<2>(), w.uav.radius}};
  if (w.ugvs.empty()) return fail("ugvs", "must list at least one ground robot");
  std::set<std::string> names = {w.uav.name};
  for (std::size_t i = 0; i < w.ugvs.size(); ++i) {
    const UgvSpec& g = w.ugvs[i];
    const std::string f = "ugvs[" + std::to_string(i) + "]";
    if (g.name.empty() || !names.insert(g.name).second) return fail(f + ".name", quotedValue(g.name) + " is empty or already used by another robot");
    if (!positive(g.radius)) return fail(f + ".radius", "must be positive");
    if (!positive(g.max_linear_speed)) return fail(f + ".max_linear_speed", "must be positive");
    if (!positive(g.max_angular_speed)) return fail(f + ".max_angular_speed", "must be positive");
    if (!positive(g.max_linear_accel)) return fail(f + ".max_linear_accel", "must be positive");
    if (!positive(g.max_angular_accel)) return fail(f + ".max_angular_accel", "must be positive");
    footprints.push_back({f + ".start", g.start.head<2>(), g.radius});
  }
  for (std::size_t i = 0; i < footprints.size(); ++i) {
    const Footprint& a = footprints[i];
    if (!contains(w.area.boundary, a.at)) return fail(a.field, "start " + format2(a.at) + " is outside the search area");
    for (std::size_t k = 0; k < w.obstacles.size(); ++k)
      if (signedDistance(w.obstacles[k], a.at) < a.radius)
        return fail(a.field, "start " + format2(a.at) + " overlaps obstacles[" + std::to_string(k) + "]");
    for (std::size_t j = 0; j < i; ++j) {
      const Footprint& b = footprints[j];
      const double gap = (a.at - b.at).norm();
      if (gap < a.radius + b.radius) {
        char buffer[160];
        std::snprintf(buffer, sizeof buffer, "start %s overlaps %s (centres %.2f m apart, need %.2f m)",
                      format2(a.at).c_str(), b.field.c_str(), gap, a.radius + b.radius);
        return fail(a.field, buffer);
      }
    }
  }

  const UavSpec& u = w.uav;
  if (!positive(u.mass)) return fail("uav.mass", "must be positive");
  if (!(positive(u.inertia.x()) && positive(u.inertia.y()) && positive(u.inertia.z()))) return fail("uav.inertia", "must be positive");
  if (!(u.max_thrust > u.mass * 9.81)) return fail("uav.max_thrust", "must exceed the weight mass·g");
  if (!positive(u.radius)) return fail("uav.radius", "must be positive");
  if (!positive(u.coverage_altitude)) return fail("uav.coverage_altitude", "must be positive");
  if (!positive(u.coverage_speed)) return fail("uav.coverage_speed", "must be positive");
  if (!positive(u.lane_spacing)) return fail("uav.lane_spacing", "must be positive");

  const CameraSpec& c = w.camera;
  if (c.width <= 0) return fail("camera.width", "must be positive");
  if (c.height <= 0) return fail("camera.height", "must be positive");
  if (!positive(c.px)) return fail("camera.intrinsics.px", "must be positive");
  if (!positive(c.py)) return fail("camera.intrinsics.py", "must be positive");
  if (!positive(c.frame_rate)) return fail("camera.frame_rate", "must be positive");
  if (c.exposure < 0.0) return fail("camera.exposure", "must not be negative");
  {
    // Lanes run along I x, the image's width across them (coverageWaypoints). A marker
    // midway between two lanes must still come fully into view, white margin included (the
    // UAV's image-margin gate) and clear of the detector's 3 px border rule.
    double half_extent = 0.0;  // of a marker and its margin, at any yaw
    for (const MarkerSpec& m : w.markers) half_extent = std::max(half_extent, std::sqrt(2.0) * (0.5 * m.size + m.margin));
    const double footprint = u.coverage_altitude * c.width / c.px;
    const double border = 3.0 * u.coverage_altitude / c.px;
    const double widest = footprint - 2.0 * half_extent - 2.0 * border;
    if (u.lane_spacing > widest) {
      char buffer[200];
      std::snprintf(buffer, sizeof buffer,
                    "%.3g m leaves strips where no marker is ever fully in view: at most %.3g m for a %.3g m "
                    "footprint across the lanes at %.3g m",
                    u.lane_spacing, widest, footprint, u.coverage_altitude);
      return fail("uav.lane_spacing", buffer);
    }
  }

  if (!positive(w.motion_capture.rate)) return fail("motion_capture.rate", "must be positive");
  if (w.motion_capture.position_noise < 0.0) return fail("motion_capture.position_noise", "must not be negative");
  if (w.motion_capture.orientation_noise < 0.0) return fail("motion_capture.orientation_noise", "must not be negative");
  if (w.lidar.rays < 3) return fail("lidar.rays", "must be at least 3");
  if (!(w.lidar.range_min > 0.0 && w.lidar.range_max > w.lidar.range_min)) return fail("lidar.range_max", "must exceed lidar.range_min > 0");
  if (!positive(w.lidar.rate)) return fail("lidar.rate", "must be positive");
  if (w.lidar.range_noise < 0.0) return fail("lidar.range_noise", "must not be negative");
  if (!positive(w.mission.reach_radius)) return fail("mission.reach_radius", "must be positive");
  if (!positive(w.mission.time_limit)) return fail("mission.time_limit", "must be positive");
  if (!(w.mission.dynamics_rate >= 500.0)) return fail("mission.dynamics_rate", "must be at least 500 Hz (RK4 of the quadrotor)");
  if (!positive(w.mission.planner_rate)) return fail("mission.planner_rate", "must be positive");
  return okStatus();
}

Result<World> parseWorld(const std::string& yaml_text, const std::string& source) {
  const Context ctx(source);
  auto document = YamlDocument::parse(yaml_text, source);
  if (!document) return document.error();
  auto world = readYaml<World>([&] { return readWorld(YamlMap(document->root()), ctx); });
  if (!world) return world;
  if (Status s = validateWorld(*world, source); !s) return s.error();
  return world;
}

Result<World> loadWorldFile(const std::string& path) {
  auto text = readInputFile(path);
  if (!text) return text.error();
  return parseWorld(*text, path);
}

}  // namespace airground::mission

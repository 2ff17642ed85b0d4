#include "airground/mission/world_file.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <regex>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "airground/calib/extrinsics_file.h"
#include "airground/datasets/lens_distortion.h"
#include "airground/mission/visp_conversions.h"
#include "airground/perception/camera_file.h"

namespace airground::mission {
namespace {

// Thrown inside the parser only; parseWorld turns it into an Error.
struct FieldError {
  std::string message;
};

std::string format2(const Eigen::Vector2d& p) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "(%.2f, %.2f)", p.x(), p.y());
  return buffer;
}

class Context {
public:
  explicit Context(std::string source) : source_(std::move(source)) {}
  [[noreturn]] void fail(const YAML::Node& at, const std::string& path, const std::string& problem) const {
    std::string where = source_;
    if (at.IsDefined() && at.Mark().line >= 0) where += ":" + std::to_string(at.Mark().line + 1);
    throw FieldError{where + ": field '" + path + "' " + problem};
  }

  /// A path the world file names, relative to the world file's folder unless absolute.
  std::string resolve(const std::string& path) const {
    const std::filesystem::path p(path);
    if (p.is_absolute()) return path;
    return (std::filesystem::path(source_).parent_path() / p).lexically_normal().string();
  }

private:
  std::string source_;
};

std::string shown(const YAML::Node& node) {
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a map";
  return "nothing";
}

template <class T>
struct Kind;
template <> struct Kind<double> { static constexpr const char* name = "a number"; };
template <> struct Kind<int> { static constexpr const char* name = "an integer"; };
template <> struct Kind<std::uint64_t> { static constexpr const char* name = "a non-negative integer"; };
template <> struct Kind<bool> { static constexpr const char* name = "true or false"; };
template <> struct Kind<std::string> { static constexpr const char* name = "a string"; };

template <class T>
T scalar(const Context& ctx, const YAML::Node& node, const std::string& path) {
  T value{};
  if (!node.IsScalar() || !YAML::convert<T>::decode(node, value))
    ctx.fail(node, path, std::string("must be ") + Kind<T>::name + ", got " + shown(node));
  if constexpr (std::is_same_v<T, double>)
    if (!std::isfinite(value)) ctx.fail(node, path, "must be a finite number, got " + shown(node));
  return value;
}

Eigen::VectorXd vector(const Context& ctx, const YAML::Node& node, const std::string& path, std::size_t size) {
  if (!node.IsSequence() || node.size() != size)
    ctx.fail(node, path, "must be a list of " + std::to_string(size) + " numbers, got " + shown(node));
  Eigen::VectorXd v(static_cast<Eigen::Index>(size));
  for (std::size_t i = 0; i < size; ++i)
    v(static_cast<Eigen::Index>(i)) = scalar<double>(ctx, node[i], path + "[" + std::to_string(i) + "]");
  return v;
}

Polygon polygon(const Context& ctx, const YAML::Node& node, const std::string& path) {
  if (!node.IsSequence() || node.size() < 3)
    ctx.fail(node, path, "must be a list of at least 3 [x, y] vertices, got " + shown(node));
  Polygon p;
  for (std::size_t i = 0; i < node.size(); ++i) p.push_back(vector(ctx, node[i], path + "[" + std::to_string(i) + "]", 2));
  return p;
}

/// A YAML map read field by field; `finish()` refuses the keys nobody read.
class MapReader {
public:
  MapReader(const Context& ctx, YAML::Node node, std::string path) : ctx_(ctx), node_(std::move(node)), path_(std::move(path)) {
    if (!node_.IsMap()) ctx_.fail(node_, path_.empty() ? "(top level)" : path_, "must be a map, got " + shown(node_));
  }

  std::string pathOf(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  bool has(const std::string& key) const { return static_cast<bool>(node_[key]); }

  const Context& context() const { return ctx_; }

  YAML::Node get(const std::string& key) {
    read_.insert(key);
    const YAML::Node child = node_[key];
    if (!child) ctx_.fail(node_, pathOf(key), "is missing");
    return child;
  }
  template <class T>
  T read(const std::string& key) { return scalar<T>(ctx_, get(key), pathOf(key)); }
  template <class T>
  T read(const std::string& key, T fallback) { return has(key) ? read<T>(key) : fallback; }
  Eigen::VectorXd vec(const std::string& key, std::size_t size) { return vector(ctx_, get(key), pathOf(key), size); }
  Eigen::VectorXd vec(const std::string& key, const Eigen::VectorXd& fallback) {
    return has(key) ? vec(key, static_cast<std::size_t>(fallback.size())) : fallback;
  }
  Polygon poly(const std::string& key) { return polygon(ctx_, get(key), pathOf(key)); }
  MapReader map(const std::string& key) { return MapReader(ctx_, get(key), pathOf(key)); }
  std::optional<MapReader> optionalMap(const std::string& key) {
    if (!has(key)) return std::nullopt;
    return map(key);
  }
  /// Each element of a required list, as a map.
  std::vector<MapReader> list(const std::string& key) {
    const YAML::Node seq = get(key);
    if (!seq.IsSequence()) ctx_.fail(seq, pathOf(key), "must be a list, got " + shown(seq));
    std::vector<MapReader> items;
    for (std::size_t i = 0; i < seq.size(); ++i) items.emplace_back(ctx_, seq[i], pathOf(key) + "[" + std::to_string(i) + "]");
    return items;
  }
  /// Refuses the value of a field that was read, pointing at its line.
  [[noreturn]] void fail(const std::string& key, const std::string& problem) const {
    const YAML::Node& node = node_;
    ctx_.fail(node[key], pathOf(key), problem);
  }
  void finish() const {
    for (const auto& kv : node_) {
      const std::string key = kv.first.as<std::string>();
      if (!read_.count(key)) ctx_.fail(kv.first, pathOf(key), "is not a known field");
    }
  }

private:
  const Context& ctx_;
  YAML::Node node_;
  std::string path_;
  std::set<std::string> read_;
};

SearchArea readArea(MapReader r) {
  SearchArea area;
  const std::string type = r.read<std::string>("type");
  if (type == "rectangle") {
    const Eigen::Vector2d lo = r.vec("min", 2);
    const Eigen::Vector2d hi = r.vec("max", 2);
    area.boundary = {lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()}};
    area.is_rectangle = true;
  } else if (type == "polygon") {
    area.boundary = r.poly("vertices");
  } else {
    r.fail("type", "must be rectangle or polygon, got '" + type + "'");
  }
  r.finish();
  return area;
}

MarkerSpec readMarker(MapReader r) {
  MarkerSpec m;
  m.id = r.read<int>("id");
  m.position = r.vec("position", 2);
  m.yaw = r.read<double>("yaw", m.yaw);
  m.size = r.read<double>("size");
  m.margin = r.read<double>("margin", m.size / 4.0);
  m.strokes = r.read<int>("strokes", m.strokes);
  r.finish();
  return m;
}

Obstacle readObstacle(MapReader r) {
  Obstacle o;
  const std::string shape = r.read<std::string>("shape");
  if (shape == "circle") {
    o.shape = Obstacle::Shape::kCircle;
    o.center = r.vec("center", 2);
    o.radius = r.read<double>("radius");
  } else if (shape == "box") {
    o.shape = Obstacle::Shape::kBox;
    o.center = r.vec("center", 2);
    o.size = r.vec("size", 2);
    o.yaw = r.read<double>("yaw", 0.0);
  } else if (shape == "polygon") {
    o.shape = Obstacle::Shape::kPolygon;
    o.vertices = r.poly("vertices");
  } else {
    r.fail("shape", "must be circle, box or polygon, got '" + shape + "'");
  }
  o.height = r.read<double>("height", o.height);
  r.finish();
  return o;
}

UavSpec readUav(MapReader r) {
  UavSpec u;
  u.name = r.read<std::string>("name", u.name);
  const Eigen::Vector4d start = r.vec("start", 4);  // x, y, z, yaw
  u.start = start.head<3>();
  u.start_yaw = start(3);
  u.mass = r.read<double>("mass", u.mass);
  u.inertia = r.vec("inertia", Eigen::VectorXd(u.inertia));
  u.max_thrust = r.read<double>("max_thrust", u.max_thrust);
  u.radius = r.read<double>("radius", u.radius);
  u.coverage_altitude = r.read<double>("coverage_altitude", u.coverage_altitude);
  u.coverage_speed = r.read<double>("coverage_speed", u.coverage_speed);
  u.lane_spacing = r.read<double>("lane_spacing", u.lane_spacing);
  r.finish();
  return u;
}

UgvSpec readUgv(MapReader r) {
  UgvSpec g;
  g.name = r.read<std::string>("name");
  g.start = r.vec("start", 3);
  g.radius = r.read<double>("radius", g.radius);
  g.max_linear_speed = r.read<double>("max_linear_speed", g.max_linear_speed);
  g.max_angular_speed = r.read<double>("max_angular_speed", g.max_angular_speed);
  g.max_linear_accel = r.read<double>("max_linear_accel", g.max_linear_accel);
  g.max_angular_accel = r.read<double>("max_angular_accel", g.max_angular_accel);
  r.finish();
  return g;
}

CameraSpec readCamera(MapReader r) {
  CameraSpec c;
  c.width = r.read<int>("width");
  c.height = r.read<int>("height");
  MapReader k = r.map("intrinsics");
  c.px = k.read<double>("px");
  c.py = k.read<double>("py");
  c.u0 = k.read<double>("u0");
  c.v0 = k.read<double>("v0");
  k.finish();
  if (auto d = r.optionalMap("distortion")) {
    c.kud = d->read<double>("kud", 0.0);
    // Without kdu, the best inverse of kud over the image: the twin renders with kud's
    // exact inverse, and the UAV undistorts its detections through ViSP with kdu.
    // (A camera the validation refuses later gets 0.)
    const bool valid = c.width > 0 && c.height > 0 && c.px > 0.0 && c.py > 0.0;
    c.kdu = d->read<double>("kdu", valid ? datasets::fitInverseKdu(c.px, c.py, c.u0, c.v0, c.kud,
                                                                   static_cast<unsigned>(c.width),
                                                                   static_cast<unsigned>(c.height))
                                         : 0.0);
    d->finish();
  }
  c.body_T_camera = downwardCameraPose();
  if (auto e = r.optionalMap("extrinsics")) {
    c.body_T_camera.translation() = e->vec("translation", 3);
    c.body_T_camera.linear() = rotationFromRpy(e->vec("rpy", 3));
    e->finish();
  }
  c.frame_rate = r.read<double>("frame_rate");
  c.exposure = r.read<double>("exposure", c.exposure);
  r.finish();
  return c;
}

/// The calibration files the UAV believes (intrinsics + distortion in the camera file that
/// `airground detect --camera` reads, BTC in the extrinsics file of `airground calib
/// extrinsics`); a file that cannot be read fails naming the field and the file.
CameraCalibration readCalibration(MapReader r, const CameraSpec& truth) {
  CameraCalibration c;
  const Context& ctx = r.context();
  if (r.has("camera")) {
    const YAML::Node node = r.get("camera");
    c.camera_file = scalar<std::string>(ctx, node, r.pathOf("camera"));
    auto camera = perception::readCameraFile(ctx.resolve(c.camera_file), "", static_cast<unsigned>(truth.width),
                                             static_cast<unsigned>(truth.height));
    if (!camera) ctx.fail(node, r.pathOf("camera"), "cannot be used: " + camera.error().message);
    if (camera->width == 0 || camera->height == 0) {
      camera->width = static_cast<unsigned>(truth.width);
      camera->height = static_cast<unsigned>(truth.height);
    }
    c.camera = *camera;
  }
  if (r.has("extrinsics")) {
    const YAML::Node node = r.get("extrinsics");
    c.extrinsics_file = scalar<std::string>(ctx, node, r.pathOf("extrinsics"));
    auto extrinsics = calib::readExtrinsicsFile(ctx.resolve(c.extrinsics_file));
    if (!extrinsics) ctx.fail(node, r.pathOf("extrinsics"), "cannot be used: " + extrinsics.error().message);
    c.body_T_camera = toEigen(extrinsics->bTc);
  }
  if (!c.camera && !c.body_T_camera) ctx.fail(YAML::Node(), "calibration", "must name a camera file, an extrinsics file or both");
  r.finish();
  return c;
}

World readWorld(MapReader top) {
  World w;
  w.version = top.read<int>("version");
  if (w.version != kWorldFileVersion)
    throw FieldError{"field 'version' is " + std::to_string(w.version) + ", this airground reads version " +
                     std::to_string(kWorldFileVersion)};
  w.seed = top.read<std::uint64_t>("seed");
  w.marker_dictionary = top.read<std::string>("marker_dictionary", w.marker_dictionary);
  w.area = readArea(top.map("area"));
  for (auto& m : top.list("markers")) w.markers.push_back(readMarker(std::move(m)));
  if (top.has("obstacles"))
    for (auto& o : top.list("obstacles")) w.obstacles.push_back(readObstacle(std::move(o)));
  w.uav = readUav(top.map("uav"));
  for (auto& g : top.list("ugvs")) w.ugvs.push_back(readUgv(std::move(g)));
  w.camera = readCamera(top.map("camera"));
  if (top.has("calibration")) w.calibration = readCalibration(top.map("calibration"), w.camera);
  if (auto m = top.optionalMap("motion_capture")) {
    w.motion_capture.rate = m->read<double>("rate", w.motion_capture.rate);
    w.motion_capture.position_noise = m->read<double>("position_noise", w.motion_capture.position_noise);
    w.motion_capture.orientation_noise = m->read<double>("orientation_noise", w.motion_capture.orientation_noise);
    m->finish();
  }
  if (auto l = top.optionalMap("lidar")) {
    w.lidar.rays = l->read<int>("rays", w.lidar.rays);
    w.lidar.range_min = l->read<double>("range_min", w.lidar.range_min);
    w.lidar.range_max = l->read<double>("range_max", w.lidar.range_max);
    w.lidar.rate = l->read<double>("rate", w.lidar.rate);
    w.lidar.range_noise = l->read<double>("range_noise", w.lidar.range_noise);
    l->finish();
  }
  if (auto m = top.optionalMap("mission")) {
    w.mission.reach_radius = m->read<double>("reach_radius", w.mission.reach_radius);
    w.mission.time_limit = m->read<double>("time_limit", w.mission.time_limit);
    w.mission.dynamics_rate = m->read<double>("dynamics_rate", w.mission.dynamics_rate);
    w.mission.planner_rate = m->read<double>("planner_rate", w.mission.planner_rate);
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
  return 0;
}

}  // namespace

Status validateWorld(const World& w, const std::string& source) {
  auto fail = [&](const std::string& field, const std::string& problem) {
    return Status(makeError(source + ": field '" + field + "': " + problem));
  };
  auto positive = [](double v) { return v > 0.0 && std::isfinite(v); };

  if (w.area.boundary.size() < 3) return fail("area", "needs at least 3 vertices");
  if (w.area.is_rectangle && !(w.area.boundary[2].x() > w.area.boundary[0].x() && w.area.boundary[2].y() > w.area.boundary[0].y()))
    return fail("area.max", "must be greater than area.min on both axes");
  const int ids = dictionarySize(w.marker_dictionary);
  if (ids == 0) return fail("marker_dictionary", "'" + w.marker_dictionary + "' is not an ArUco dictionary such as DICT_4X4_50");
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
    if (g.name.empty() || !names.insert(g.name).second) return fail(f + ".name", "'" + g.name + "' is empty or already used by another robot");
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
  World world;
  try {
    world = readWorld(MapReader(ctx, YAML::Load(yaml_text), ""));
  } catch (const FieldError& e) {
    // Errors thrown without a location (enumerations) get the source in front here.
    return makeError(e.message.rfind(source, 0) == 0 ? e.message : source + ": " + e.message);
  } catch (const YAML::Exception& e) {
    return makeError(source + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
  if (Status s = validateWorld(world, source); !s) return s.error();
  return world;
}

Result<World> loadWorldFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) return makeError(path + ": cannot open the world file");
  std::stringstream text;
  text << in.rdbuf();
  return parseWorld(text.str(), path);
}

}  // namespace airground::mission

#pragma once
// The simulated twin's world, as a world file (docs/mission.md) describes it: the search
// area, the markers to find, the obstacles no map holds, the robots with their start
// poses and parameters, the UAV's camera, motion capture and LiDAR, and the seed of every
// random draw of the run. Positions are in the inertial frame I (z up, metres, radians).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "airground/perception/camera_model.h"

namespace airground::mission {

/// The world-file format this code reads and writes.
constexpr int kWorldFileVersion = 1;

/// A simple polygon on the ground (counter-clockwise or clockwise, not closed).
using Polygon = std::vector<Eigen::Vector2d>;

struct SearchArea {
  Polygon boundary;  ///< a rectangle is stored as its four corners
  bool is_rectangle = false;
};

struct MarkerSpec {
  int id = 0;               ///< id in the world's dictionary
  Eigen::Vector2d position; ///< centre, on the floor (z = 0)
  double yaw = 0.0;         ///< rotation of the marker's x axis about I z
  double size = 0.10;       ///< side of the black square, m
  double margin = 0.025;    ///< width of the white margin around it, m
  int strokes = 0;          ///< dark curves from inside the border across the margin (paper Fig. 6)
};

struct Obstacle {
  enum class Shape { kCircle, kBox, kPolygon };
  Shape shape = Shape::kCircle;
  Eigen::Vector2d center = Eigen::Vector2d::Zero();  ///< circle and box
  double radius = 0.0;                               ///< circle
  Eigen::Vector2d size = Eigen::Vector2d::Zero();    ///< box: full length along x, y
  double yaw = 0.0;                                  ///< box
  Polygon vertices;                                  ///< polygon
  double height = 0.3;                               ///< for the renderer and the LiDAR
};

struct UavSpec {
  std::string name = "uav";
  Eigen::Vector3d start = Eigen::Vector3d::Zero();
  double start_yaw = 0.0;
  double mass = 0.42;                                ///< kg (AR.Drone 2.0 with indoor hull)
  Eigen::Vector3d inertia{2.2e-3, 2.9e-3, 5.3e-3};   ///< kg·m², diagonal of J
  double max_thrust = 8.0;                           ///< N
  double radius = 0.25;                              ///< footprint for start-pose checks, m
  double coverage_altitude = 1.0;                    ///< m; fixes a = f·d/z (paper III-A-3)
  double coverage_speed = 0.3;                       ///< m/s along the lanes
  double lane_spacing = 0.5;                         ///< m between coverage lanes
};

struct UgvSpec {
  std::string name;
  Eigen::Vector3d start = Eigen::Vector3d::Zero();  ///< x, y, yaw
  double radius = 0.105;                            ///< m (TurtleBot3 Burger)
  double max_linear_speed = 0.22;                   ///< m/s
  double max_angular_speed = 2.84;                  ///< rad/s
  double max_linear_accel = 1.0;                    ///< m/s²
  double max_angular_accel = 4.0;                   ///< rad/s²
};

struct CameraSpec {
  int width = 320;
  int height = 240;
  double px = 320.0, py = 320.0;  ///< focal lengths in pixels (ViSP naming)
  double u0 = 159.5, v0 = 119.5;  ///< principal point, pixels
  double kud = 0.0, kdu = 0.0;    ///< ViSP radial distortion (undistorted→distorted, inverse)
  /// Pose of the camera in the body frame (BTC); the default looks straight down with the
  /// image top towards the front.
  Eigen::Isometry3d body_T_camera = Eigen::Isometry3d::Identity();
  double frame_rate = 15.0;  ///< Hz
  double exposure = 0.004;   ///< s, for motion blur
};

/// What the UAV believes about its camera, when it is not the twin's true camera: files
/// written by `airground calib intrinsics` / `airground calib extrinsics` (world-file
/// section `calibration`). The twin renders with `camera` (the truth); the UAV's vision
/// (marker poses, ITM = ITB·BTC·CTM) uses these.
struct CameraCalibration {
  std::string camera_file;      ///< as given, relative to the world file; empty: `camera`'s intrinsics
  std::string extrinsics_file;  ///< as given, relative to the world file; empty: `camera`'s BTC
  std::optional<perception::CameraModel> camera;   ///< read from camera_file
  std::optional<Eigen::Isometry3d> body_T_camera;  ///< BTC read from extrinsics_file
};

struct MotionCaptureSpec {
  double rate = 100.0;              ///< Hz
  double position_noise = 0.001;    ///< m, standard deviation per axis (OptiTrack ~1 mm)
  double orientation_noise = 0.002; ///< rad, standard deviation per axis
};

struct LidarSpec {
  int rays = 360;             ///< over 360°
  double range_min = 0.12;    ///< m (LDS-01)
  double range_max = 3.5;     ///< m
  double rate = 10.0;         ///< Hz
  double range_noise = 0.01;  ///< m, standard deviation
};

/// Real-world error sources the twin can add (world section `error_sources`, issue 17), each
/// off (0 or absent) by default and given as a non-negative size in a fixed direction, so
/// that an error grows with its size. docs/mission.md gives each one's physical meaning and
/// a typical value.
struct ErrorSources {
  /// Intrinsics the UAV believes, against the twin's true camera: focal lengths px, py
  /// times (1 + focal), principal point moved by principal_point_px along +u and +v.
  double intrinsics_focal = 0.0;
  double intrinsics_principal_point_px = 0.0;
  /// BTC the UAV believes: the true one turned by rotation_deg about the camera's x axis
  /// and moved by translation_m along it.
  double extrinsics_rotation_deg = 0.0;
  double extrinsics_translation_m = 0.0;
  /// Camera frames stamped this much later than their exposure (s), and a Gaussian jitter
  /// of this standard deviation on each stamp (s): the camera–motion-capture clock error.
  double time_offset_s = 0.0;
  double time_jitter_s = 0.0;
  /// Sensor noise, grey levels (standard deviation); absent: the twin's 2.
  std::optional<double> image_noise;
  /// Every frame JPEG-compressed at this quality (1–100) before detection; absent: none.
  std::optional<int> jpeg_quality;
  /// Printed marker side over the side the UAV believes, minus 1 (printer scale).
  double print_scale = 0.0;
  /// Uneven lighting: a brightness gradient across the image (gain 1 + gradient·u'/width,
  /// u' from the principal point along +u) and lens vignetting (gain 1 − vignetting·r²).
  double lighting_gradient = 0.0;
  double vignetting = 0.0;
  /// Exposure time for the motion blur (s), replacing camera.exposure; absent: that.
  std::optional<double> exposure_s;
  /// Rolling shutter: the sensor reads its rows over this time (s), first to last, the
  /// frame's stamp being the middle row's instant; 0: a global shutter.
  double rolling_shutter_s = 0.0;
  /// Markers not flat on the floor (a curled or propped-up print): each paper turned by
  /// this angle (degrees) about an axis in its plane through its centre, the axis'
  /// direction drawn per marker from the world's seed, the paper resting on the floor by
  /// its lowest point (markerPlacement). The truth the estimates are scored against is
  /// the tilted marker's centre.
  double marker_tilt_deg = 0.0;

  bool anyOn() const;
};

struct MissionSpec {
  double reach_radius = 0.15;  ///< a target is reached within this distance, m
  double time_limit = 600.0;   ///< simulated seconds before the mission gives up
  double dynamics_rate = 500.0;  ///< Hz, quadrotor and unicycle integration
  double planner_rate = 10.0;    ///< Hz, UGV local planners
  /// s: a ground robot's base stops when its newest velocity command is older than this,
  /// as ros2_controllers' diff_drive_controller does after cmd_vel_timeout (its default,
  /// 0.5 s). Longer than one planner period; a world file that leaves it out gets 0.5 s or
  /// two planner periods, whichever is longer. Over DDS (`--processes`, where commands can
  /// be lost) the planners take it, plus the period over which a command is resent, as the
  /// longest one command stays applied.
  double command_timeout = 0.5;
  /// The UAV's marker detector: "robust" (the paper's pipeline, given a = f·d/z per frame),
  /// "opencv" (cv::aruco, the paper's baseline) or "apriltag" (ViSP's AprilTag detector,
  /// which needs a DICT_APRILTAG_* marker_dictionary). `airground mission --detector`
  /// overrides it.
  std::string detector = "robust";
};

/// Why `detector` cannot read markers of `dictionary` (a world's marker_dictionary), or
/// an empty string when it can; unknown detectors included.
std::string detectorProblem(const std::string& detector, const std::string& dictionary);

struct World {
  int version = kWorldFileVersion;
  std::uint64_t seed = 1;
  std::string marker_dictionary = "DICT_4X4_50";
  SearchArea area;
  std::vector<MarkerSpec> markers;
  std::vector<Obstacle> obstacles;
  UavSpec uav;
  std::vector<UgvSpec> ugvs;
  CameraSpec camera;
  std::optional<CameraCalibration> calibration;
  MotionCaptureSpec motion_capture;
  LidarSpec lidar;
  MissionSpec mission;
  ErrorSources error_sources;
};

/// Where marker i of the world truly lies: its centre in I (above the floor when
/// error_sources.marker_tilt_deg tilts it: sin(tilt)·h·(|cos a| + |sin a|), h the printed
/// paper's half side, so that its lowest point is on the floor), the tilt (radians) and the
/// direction a of its axis in the marker's plane (radians from the marker's x axis).
struct MarkerPlacement {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double tilt = 0.0;
  double tilt_axis = 0.0;
};
MarkerPlacement markerPlacement(const World& world, std::size_t marker);

/// BTC of a camera looking straight down: C z = −B z, image top towards B x.
Eigen::Isometry3d downwardCameraPose(double height_below_body = 0.0);

/// R = Rz(yaw)·Ry(pitch)·Rx(roll), the convention of the world file's `rpy`.
Eigen::Matrix3d rotationFromRpy(const Eigen::Vector3d& rpy);

bool contains(const Polygon& polygon, const Eigen::Vector2d& point);
/// Signed distance from a point to the obstacle's outline: negative inside.
double signedDistance(const Obstacle& obstacle, const Eigen::Vector2d& point);
/// The obstacle's outline as a polygon (circles with `segments` sides).
Polygon outline(const Obstacle& obstacle, int segments = 32);

}  // namespace airground::mission

#pragma once
// The typed messages the mission's nodes exchange. They are plain structs of fixed-size
// numbers, strings and vectors (no pointers, no Eigen, no ViSP), so each maps one to one
// onto an IDL struct: on DDS each travels as a ROS 2 message (topics.h says which), a
// standard one where ROS 2 has one (sensor_msgs/LaserScan, nav_msgs/Odometry, ...), else
// one of msgs/airground_msgs, so ROS 2 tools read them like any ROS message. Field names follow ROS conventions
// (geometry_msgs, sensor_msgs) where one exists.
//
// Units are SI; poses and positions are in the inertial frame I unless a field says
// otherwise; quaternions are Hamilton (w, x, y, z). Every message carries the simulated
// (or wall) time it refers to, `stamp_ns`, in nanoseconds since the mission start.

#include <cstdint>
#include <string>
#include <vector>

namespace airground::mission {

/// Time in nanoseconds since the mission start (integer, so periods never drift).
using TimeNs = std::int64_t;

constexpr TimeNs kNanosecondsPerSecond = 1'000'000'000;
inline double toSeconds(TimeNs t) { return static_cast<double>(t) * 1e-9; }

struct Vector3 {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
};

/// Hamilton quaternion (w, x, y, z); identity by default.
struct Quaternion {
  double w = 1.0;
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
};

/// A robot's pose ITB as motion capture measures it (noise included), with its velocity.
struct RobotPose {
  TimeNs stamp_ns = 0;
  std::string robot;  ///< "uav", "ugv0", "ugv1", ...
  Vector3 position;
  Quaternion orientation;
  Vector3 linear_velocity;   ///< in I
  Vector3 angular_velocity;  ///< in B
};

/// A planar 360° LiDAR scan in the robot's body frame (sensor_msgs/LaserScan layout):
/// ray k points at angle_min + k·angle_increment about z; a range outside
/// [range_min, range_max] means nothing was hit.
struct LidarScan {
  TimeNs stamp_ns = 0;
  std::string robot;
  double angle_min = 0.0;
  double angle_increment = 0.0;
  double range_min = 0.0;
  double range_max = 0.0;
  std::vector<float> ranges;
};

/// One grey image from a robot's camera (sensor_msgs/Image with encoding "mono8"):
/// row-major, `step` bytes per row.
struct CameraFrame {
  TimeNs stamp_ns = 0;
  std::string robot;
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::uint32_t step = 0;
  std::vector<std::uint8_t> data;
};

/// The quadrotor's inputs (paper eq. 1–3): total thrust along body z and body torques.
struct ActuatorCommand {
  TimeNs stamp_ns = 0;
  std::string robot;
  double thrust = 0.0;  ///< N
  Vector3 torque;       ///< N·m, in B
};

/// A ground robot's inputs (unicycle, paper eq. 4).
struct VelocityCommand {
  TimeNs stamp_ns = 0;
  std::string robot;
  double linear = 0.0;   ///< m/s along body x
  double angular = 0.0;  ///< rad/s about body z
};

/// One marker seen in one camera frame, its position already in I (paper eq. 8).
struct TargetObservation {
  TimeNs stamp_ns = 0;
  std::string robot;     ///< the observer
  std::int32_t marker_id = -1;
  Vector3 position;      ///< ITM translation
  double reprojection_error_px = 0.0;
};

/// A target as fused from every observation of its marker.
struct Target {
  std::int32_t marker_id = -1;
  Vector3 position;  ///< mean of the observations
  std::uint32_t observation_count = 0;
};

/// The targets found so far (the UAV republishes it whenever it changes).
struct TargetList {
  TimeNs stamp_ns = 0;
  std::vector<Target> targets;
};

/// The task given to one ground robot by one allocation round. target_id = -1 means
/// "no task": stop where you are, or with `park`, drive to `goal` and stop there (out of
/// the way of the targets still open). `round` increases with every allocation so a robot
/// can ignore stale ones.
struct Assignment {
  TimeNs stamp_ns = 0;
  std::uint32_t round = 0;
  std::string robot;
  std::int32_t target_id = -1;
  Vector3 goal;
  bool park = false;
};

/// How a ground robot's task ended.
enum class TaskOutcome : std::uint8_t {
  kReached = 0,  ///< within the reach radius of the target
  kGaveUp,       ///< this robot made no progress for too long (another may try)
  kAbandoned,    ///< from the coordinator: every robot gave the target up; it ends unreached
};

/// A ground robot's task ended: normally it came within the reach radius of its target.
/// The coordinator publishes kAbandoned (robot "coordinator") when no robot is left to try.
struct ReachedEvent {
  TimeNs stamp_ns = 0;
  std::string robot;
  std::int32_t target_id = -1;
  TaskOutcome outcome = TaskOutcome::kReached;
  Vector3 position;  ///< where the robot was
};

/// The phases of the mission (paper section III), in the order they happen.
enum class Phase : std::uint8_t {
  kIdle = 0,
  kTakeOff,
  kCoverage,
  kToCentroid,
  kReaching,
  kLanding,
  kDone,
};

/// How the mission ended (set with Phase::kDone).
enum class MissionOutcome : std::uint8_t {
  kNone = 0,           ///< not ended
  kAllTargetsReached,  ///< the only success
  kTargetsGivenUp,     ///< landed; some targets were abandoned by every robot
  kNoTargetsFound,     ///< landed; the coverage found no target
  kTimeLimit,          ///< the world's mission.time_limit (simulated)
  kWallClockLimit,     ///< --max-wall
  kInterrupted,        ///< Ctrl-C, SIGTERM
  kFailed,             ///< a failure: the simulation, a trajectory, no ground robot heard from
  kUavLost,            ///< (processes) the UAV's node was lost
  kStopped,            ///< (processes) the nodes stopped before the mission ended
};

/// Announced by the UAV on every phase change; `outcome` and `end_reason` are set with
/// kDone (the ground station ends it when the UAV is lost).
struct MissionPhase {
  TimeNs stamp_ns = 0;
  Phase phase = Phase::kIdle;
  std::string end_reason;
  MissionOutcome outcome = MissionOutcome::kNone;
};

/// The simulated time, as the twin's sim node publishes it on `clock` (rosgraph_msgs/Clock,
/// as Gazebo does): a node process follows it as ROS 2's use_sim_time.
struct SimClock {
  TimeNs stamp_ns = 0;
};

/// A node process announcing itself (airground_msgs/NodeStatus). A DDS bus also reports
/// kLost for a node whose liveliness lease ran out (its process died or its link is cut).
struct NodeStatus {
  enum class State : std::uint8_t { kRunning = 1, kStopped = 2, kLost = 3 };
  TimeNs stamp_ns = 0;
  std::string node;  ///< sim, uav, coordinator, gcs, ugv0, ...
  std::string role;  ///< sim | uav | coordinator | ugv | gcs
  std::uint32_t pid = 0;
  State state = State::kRunning;
};

/// Lower-case name of a phase, as logs and summary.json write it.
const char* phaseName(Phase phase);

/// Lower-case name of a mission outcome (all_targets_reached, time_limit, ...), as
/// summary.json writes it.
const char* missionOutcomeName(MissionOutcome outcome);

/// Lower-case name of a task outcome (reached, gave_up, abandoned), as events.csv writes it.
const char* outcomeName(TaskOutcome outcome);

/// The heading (yaw about I z) of a Hamilton quaternion.
double yawOf(const Quaternion& q);
/// The rotation by `yaw` about I z.
Quaternion quaternionFromYaw(double yaw);

}  // namespace airground::mission

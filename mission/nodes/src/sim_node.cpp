#include "airground/mission/sim_node.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace airground::mission {
namespace {

Vector3 toMessage(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
Quaternion toMessage(const Eigen::Quaterniond& q) { return {q.w(), q.x(), q.y(), q.z()}; }

Eigen::Vector3d gaussian3(std::mt19937_64& rng, double sigma) {
  if (sigma <= 0.0) return Eigen::Vector3d::Zero();
  std::normal_distribution<double> n(0.0, sigma);
  const double x = n(rng), y = n(rng), z = n(rng);
  return {x, y, z};
}

}  // namespace

control::ObstacleField obstacleField(const World& world) {
  control::ObstacleField field;
  for (const auto& o : world.obstacles) {
    switch (o.shape) {
      case Obstacle::Shape::kCircle: field.circles.push_back({o.center, o.radius}); break;
      case Obstacle::Shape::kBox: field.boxes.push_back({o.center, o.size / 2.0, o.yaw}); break;
      case Obstacle::Shape::kPolygon: field.polygons.push_back({o.vertices}); break;
    }
  }
  return field;
}

Result<std::unique_ptr<SimNode>> SimNode::create(Bus& bus, const World& world, SimParams params,
                                                 CameraRenderer camera) {
  control::QuadrotorParams qp;
  qp.mass = world.uav.mass;
  qp.inertia = world.uav.inertia;
  qp.max_integration_step = 1.0 / world.mission.dynamics_rate;
  auto uav_model = control::QuadrotorModel::create(qp);
  if (!uav_model) return makeError("world field 'uav': " + uav_model.error().message);
  std::vector<Ugv> ugvs;
  for (std::size_t i = 0; i < world.ugvs.size(); ++i) {
    const UgvSpec& g = world.ugvs[i];
    control::UnicycleParams up;
    up.max_linear_speed = g.max_linear_speed;
    up.max_angular_speed = g.max_angular_speed;
    up.max_linear_acceleration = g.max_linear_accel;
    up.max_angular_acceleration = g.max_angular_accel;
    auto model = control::UnicycleModel::create(up);
    if (!model) return makeError("world field 'ugvs[" + std::to_string(i) + "]': " + model.error().message);
    control::UnicycleState state;
    state.pose.position = g.start.head<2>();
    state.pose.heading = g.start.z();
    ugvs.push_back({g.name, g.radius, *model, state, {}});
  }
  control::ScanSimulatorParams sp;
  sp.beam_count = world.lidar.rays;
  sp.range_min = world.lidar.range_min;
  sp.range_max = world.lidar.range_max;
  sp.range_noise_stddev = world.lidar.range_noise;
  auto scanner = control::ScanSimulator::create(sp);
  if (!scanner) return makeError("world field 'lidar': " + scanner.error().message);
  return std::unique_ptr<SimNode>(new SimNode(bus, world, params, std::move(camera), *uav_model, std::move(ugvs), *scanner));
}

SimNode::SimNode(Bus& bus, const World& world, SimParams params, CameraRenderer camera,
                 control::QuadrotorModel uav_model, std::vector<Ugv> ugvs, control::ScanSimulator scanner)
    : bus_(bus), world_(world), params_(params), camera_(std::move(camera)), uav_model_(uav_model),
      ugvs_(std::move(ugvs)), scanner_(std::move(scanner)), obstacles_(obstacleField(world)),
      // The sim's own stream, apart from any other user of the world's seed.
      rng_(world.seed ^ 0x9E3779B97F4A7C15ull), clock_rng_(world.seed ^ 0xC10C0FF5E7ull) {
  uav_.position = world.uav.start;
  uav_.attitude = Eigen::Quaterniond(Eigen::AngleAxisd(world.uav.start_yaw, Eigen::Vector3d::UnitZ()));
  bus_.subscribe<ActuatorCommand>(topics::actuatorCommand(world.uav.name), [this](const ActuatorCommand& c) {
    uav_input_.thrust = c.thrust;
    uav_input_.torque = {c.torque.x, c.torque.y, c.torque.z};
  });
  for (auto& ugv : ugvs_)
    bus_.subscribe<VelocityCommand>(topics::velocityCommand(ugv.name), [this, &ugv](const VelocityCommand& c) {
      ugv.command = {c.linear, c.angular};
      ugv.command_at = now_;  // geometry_msgs/Twist has no stamp: the base times it on arrival
    });
}

std::vector<PeriodicTask> SimNode::tasks() {
  const double dt = 1.0 / world_.mission.dynamics_rate;
  std::vector<PeriodicTask> tasks = {
      {"sim/dynamics", world_.mission.dynamics_rate, [this, dt](TimeNs now) {
         now_ = now;
         stepDynamics(dt);
         const ErrorSources& e = world_.error_sources;
         if (e.time_offset_s > 0.0 || e.time_jitter_s > 0.0) {
           // Kept over the offset and five standard deviations of jitter, and a step more.
           const TimeNs keep = static_cast<TimeNs>((e.time_offset_s + 5.0 * e.time_jitter_s + 2.0 * dt) * 1e9);
           history_.push_back({now + static_cast<TimeNs>(dt * 1e9), uav_});
           while (history_.size() > 2 && history_.front().t < now - keep) history_.pop_front();
         }
       }},
      {"sim/motion_capture", world_.motion_capture.rate, [this](TimeNs now) { publishMotionCapture(now); }},
      {"sim/lidar", world_.lidar.rate, [this](TimeNs now) { publishScans(now); }},
  };
  if (camera_) tasks.push_back({"sim/camera", world_.camera.frame_rate, [this](TimeNs now) { publishCameraFrame(now); }});
  return tasks;
}

void SimNode::stepDynamics(double dt) {
  if (failure_) return;
  auto next = uav_model_.step(uav_, uav_input_, {}, dt);
  if (!next) {
    failure_ = "UAV dynamics: " + next.error().message;
    return;
  }
  uav_ = *next;
  if (uav_.position.z() <= 0.0) {
    // Resting on the floor: the ground holds it level and still until thrust lifts it.
    uav_.position.z() = 0.0;
    if (uav_.velocity.z() < 0.0) uav_.velocity.setZero();
    const double yaw = std::atan2(2.0 * (uav_.attitude.w() * uav_.attitude.z() + uav_.attitude.x() * uav_.attitude.y()),
                                  1.0 - 2.0 * (uav_.attitude.y() * uav_.attitude.y() + uav_.attitude.z() * uav_.attitude.z()));
    uav_.attitude = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
    uav_.angular_velocity.setZero();
  }
  const TimeNs timeout = static_cast<TimeNs>(world_.mission.command_timeout * 1e9);
  for (auto& ugv : ugvs_) {
    // A base drives on at its last command until the command times out, then stops (at
    // its acceleration limits), as diff_drive_controller does after cmd_vel_timeout: a
    // planner whose commands are lost, or that died, leaves its robot standing.
    if (now_ - ugv.command_at > timeout) ugv.command = {};
    auto state = ugv.model.step(ugv.state, ugv.command, dt);
    if (!state) {
      failure_ = ugv.name + " dynamics: " + state.error().message;
      return;
    }
    ugv.state = *state;
  }
}

void SimNode::publishMotionCapture(TimeNs now) {
  const MotionCaptureSpec& mc = world_.motion_capture;
  auto publish = [&](const std::string& robot, const Eigen::Vector3d& p, const Eigen::Quaterniond& q,
                     const Eigen::Vector3d& v, const Eigen::Vector3d& w) {
    RobotPose truth{now, robot, toMessage(p), toMessage(q), toMessage(v), toMessage(w)};
    bus_.publish(topics::truePose(robot), truth);
    const Eigen::Vector3d tilt = gaussian3(rng_, mc.orientation_noise);
    const Eigen::Quaterniond noisy_q = (q * Eigen::Quaterniond(Eigen::AngleAxisd(tilt.norm(),
        tilt.norm() > 0 ? Eigen::Vector3d(tilt.normalized()) : Eigen::Vector3d::UnitZ()))).normalized();
    RobotPose measured{now, robot, toMessage(p + gaussian3(rng_, mc.position_noise)), toMessage(noisy_q),
                       toMessage(v + gaussian3(rng_, params_.velocity_noise)),
                       toMessage(w + gaussian3(rng_, params_.angular_velocity_noise))};
    bus_.publish(topics::pose(robot), measured);
  };
  publish(world_.uav.name, uav_.position, uav_.attitude, uav_.velocity, uav_.angular_velocity);
  for (const auto& ugv : ugvs_) {
    const auto& s = ugv.state;
    const Eigen::Vector3d p(s.pose.position.x(), s.pose.position.y(), 0.0);
    const Eigen::Quaterniond q(Eigen::AngleAxisd(s.pose.heading, Eigen::Vector3d::UnitZ()));
    const Eigen::Vector3d v(s.velocity.linear * std::cos(s.pose.heading), s.velocity.linear * std::sin(s.pose.heading), 0.0);
    publish(ugv.name, p, q, v, Eigen::Vector3d(0.0, 0.0, s.velocity.angular));
  }
}

void SimNode::publishScans(TimeNs now) {
  for (std::size_t i = 0; i < ugvs_.size(); ++i) {
    control::ObstacleField field = obstacles_;
    for (std::size_t j = 0; j < ugvs_.size(); ++j)  // the other robots are obstacles too
      if (j != i) field.circles.push_back({ugvs_[j].state.pose.position, ugvs_[j].radius});
    const control::LidarScan scan = scanner_.simulate(ugvs_[i].state.pose, field, &rng_);
    LidarScan message{now, ugvs_[i].name, scan.angle_min, scan.angle_increment, scan.range_min, scan.range_max, {}};
    message.ranges.assign(scan.ranges.begin(), scan.ranges.end());
    bus_.publish(topics::scan(ugvs_[i].name), std::move(message));
  }
}

void SimNode::publishCameraFrame(TimeNs now) {
  // The instant the frame shows: now, or with a camera clock error (error_sources) `offset`
  // plus a jitter earlier, while it is stamped now — the UAV pairs it with the motion
  // capture's pose at its stamp.
  control::QuadrotorState shown = uav_;
  const ErrorSources& e = world_.error_sources;
  if ((e.time_offset_s > 0.0 || e.time_jitter_s > 0.0) && !history_.empty()) {
    double lag = e.time_offset_s;
    if (e.time_jitter_s > 0.0) lag += std::normal_distribution<double>(0.0, e.time_jitter_s)(clock_rng_);
    const TimeNs t = std::clamp(now - static_cast<TimeNs>(lag * 1e9), history_.front().t, now);
    // Linear between the two states around t (slerp for the attitude).
    std::size_t i = 1;
    while (i < history_.size() && history_[i].t < t) ++i;
    if (i >= history_.size()) {
      shown = history_.back().state;
    } else {
      const PastState& a = history_[i - 1];
      const PastState& b = history_[i];
      const double s = b.t > a.t ? std::clamp(double(t - a.t) / double(b.t - a.t), 0.0, 1.0) : 0.0;
      shown = a.state;
      shown.position = (1.0 - s) * a.state.position + s * b.state.position;
      shown.velocity = (1.0 - s) * a.state.velocity + s * b.state.velocity;
      shown.attitude = a.state.attitude.slerp(s, b.state.attitude);
    }
  }
  Eigen::Isometry3d i_T_b = Eigen::Isometry3d::Identity();
  i_T_b.linear() = shown.attitude.toRotationMatrix();
  i_T_b.translation() = shown.position;
  CameraFrame frame;
  frame.stamp_ns = now;
  frame.robot = world_.uav.name;
  camera_(i_T_b * world_.camera.body_T_camera, shown.velocity, frames_++, frame);
  bus_.publish(topics::image(world_.uav.name), std::move(frame));
}

}  // namespace airground::mission

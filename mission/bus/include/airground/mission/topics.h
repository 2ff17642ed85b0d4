#pragma once
// Named, typed topics. A `Topic<M>` binds a topic name to its message type at compile
// time, so a node can only publish or subscribe the type a topic carries. Names are
// relative ("ugv0/scan"); a DDS bus prefixes them with "rt/" as ROS 2 does, and carries
// each message as the ROS 2 type `MessageType<M>::name` (DDS type name
// "<pkg>::msg::dds_::<Name>_").

#include <string>

#include "airground/mission/messages.h"

namespace airground::mission {

template <class M>
struct Topic {
  std::string name;
};

/// The ROS 2 message type each message travels as on DDS ("package/msg/Name").
template <class M>
struct MessageType;
template <> struct MessageType<RobotPose> { static constexpr const char* name = "nav_msgs/msg/Odometry"; };
template <> struct MessageType<LidarScan> { static constexpr const char* name = "sensor_msgs/msg/LaserScan"; };
template <> struct MessageType<CameraFrame> { static constexpr const char* name = "sensor_msgs/msg/Image"; };
template <> struct MessageType<VelocityCommand> { static constexpr const char* name = "geometry_msgs/msg/Twist"; };
template <> struct MessageType<SimClock> { static constexpr const char* name = "rosgraph_msgs/msg/Clock"; };
template <> struct MessageType<ActuatorCommand> { static constexpr const char* name = "airground_msgs/msg/ActuatorCommand"; };
template <> struct MessageType<TargetObservation> { static constexpr const char* name = "airground_msgs/msg/TargetObservation"; };
template <> struct MessageType<TargetList> { static constexpr const char* name = "airground_msgs/msg/TargetList"; };
template <> struct MessageType<Assignment> { static constexpr const char* name = "airground_msgs/msg/Assignment"; };
template <> struct MessageType<ReachedEvent> { static constexpr const char* name = "airground_msgs/msg/ReachedEvent"; };
template <> struct MessageType<MissionPhase> { static constexpr const char* name = "airground_msgs/msg/MissionPhase"; };
template <> struct MessageType<NodeStatus> { static constexpr const char* name = "airground_msgs/msg/NodeStatus"; };

/// The DDS topic name ROS 2 uses for a topic: "rt/<name>".
template <class M>
std::string ddsTopicName(const Topic<M>& topic) { return "rt/" + topic.name; }

/// The DDS type name ROS 2 uses for a message type "pkg/msg/Name": "pkg::msg::dds_::Name_".
std::string ddsTypeName(const std::string& ros_type);

/// The mission's topics. `robot` is a robot name ("uav", "ugv0", ...).
namespace topics {
/// The robot's pose and velocity (motion capture in the paper; a TurtleBot3's own odom).
inline Topic<RobotPose> pose(const std::string& robot) { return {robot + "/odom"}; }
inline Topic<LidarScan> scan(const std::string& robot) { return {robot + "/scan"}; }
inline Topic<CameraFrame> image(const std::string& robot) { return {robot + "/camera/image"}; }
inline Topic<ActuatorCommand> actuatorCommand(const std::string& robot) { return {robot + "/cmd_actuators"}; }
inline Topic<VelocityCommand> velocityCommand(const std::string& robot) { return {robot + "/cmd_vel"}; }
inline Topic<Assignment> assignment(const std::string& robot) { return {robot + "/assignment"}; }
inline Topic<TargetObservation> targetObservations() { return {"targets/observations"}; }
inline Topic<TargetList> targetList() { return {"targets/list"}; }
inline Topic<ReachedEvent> reached() { return {"targets/reached"}; }
inline Topic<MissionPhase> missionPhase() { return {"mission/phase"}; }
/// The simulated time (the twin's sim node; ROS 2's /clock).
inline Topic<SimClock> clock() { return {"clock"}; }
/// Every node process's status and, through its liveliness, whether it is still there.
inline Topic<NodeStatus> nodes() { return {"airground/nodes"}; }
/// The UAV's desired state ξ_qd, ξ̇_qd (orientation: the desired yaw), for logs and plots.
inline Topic<RobotPose> desiredPose(const std::string& robot) { return {robot + "/desired_pose"}; }
/// Ground truth, published by the twin's sim node for the ground station's evaluation
/// only; no robot node subscribes to it (on robots there is no such topic).
inline Topic<RobotPose> truePose(const std::string& robot) { return {robot + "/true_pose"}; }
}  // namespace topics

}  // namespace airground::mission

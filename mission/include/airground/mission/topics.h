#pragma once
// Named, typed topics. A `Topic<M>` binds a topic name to its message type at compile
// time, so a node can only publish or subscribe the type a topic carries. Names are
// relative ("ugv0/scan"); a DDS bus prefixes them with "rt/" as ROS 2 does, and names
// the type from `MessageType<M>::name` as `airground::msg::dds_::<name>_`.

#include <string>

#include "airground/mission/messages.h"

namespace airground::mission {

template <class M>
struct Topic {
  std::string name;
};

/// The IDL type name of each message (without ROS 2's `dds_` namespace and `_` suffix).
template <class M>
struct MessageType;
template <> struct MessageType<RobotPose> { static constexpr const char* name = "RobotPose"; };
template <> struct MessageType<LidarScan> { static constexpr const char* name = "LidarScan"; };
template <> struct MessageType<CameraFrame> { static constexpr const char* name = "CameraFrame"; };
template <> struct MessageType<ActuatorCommand> { static constexpr const char* name = "ActuatorCommand"; };
template <> struct MessageType<VelocityCommand> { static constexpr const char* name = "VelocityCommand"; };
template <> struct MessageType<TargetObservation> { static constexpr const char* name = "TargetObservation"; };
template <> struct MessageType<TargetList> { static constexpr const char* name = "TargetList"; };
template <> struct MessageType<Assignment> { static constexpr const char* name = "Assignment"; };
template <> struct MessageType<ReachedEvent> { static constexpr const char* name = "ReachedEvent"; };
template <> struct MessageType<MissionPhase> { static constexpr const char* name = "MissionPhase"; };

/// The DDS topic name ROS 2 uses for a topic: "rt/<name>".
template <class M>
std::string ddsTopicName(const Topic<M>& topic) { return "rt/" + topic.name; }

/// The DDS type name ROS 2 uses for a message: "airground::msg::dds_::<Type>_".
template <class M>
std::string ddsTypeName() { return std::string("airground::msg::dds_::") + MessageType<M>::name + "_"; }

/// The mission's topics. `robot` is a robot name ("uav", "ugv0", ...).
namespace topics {
inline Topic<RobotPose> pose(const std::string& robot) { return {robot + "/pose"}; }
inline Topic<LidarScan> scan(const std::string& robot) { return {robot + "/scan"}; }
inline Topic<CameraFrame> image(const std::string& robot) { return {robot + "/camera/image"}; }
inline Topic<ActuatorCommand> actuatorCommand(const std::string& robot) { return {robot + "/cmd_actuators"}; }
inline Topic<VelocityCommand> velocityCommand(const std::string& robot) { return {robot + "/cmd_vel"}; }
inline Topic<Assignment> assignment(const std::string& robot) { return {robot + "/assignment"}; }
inline Topic<TargetObservation> targetObservations() { return {"targets/observations"}; }
inline Topic<TargetList> targetList() { return {"targets/list"}; }
inline Topic<ReachedEvent> reached() { return {"targets/reached"}; }
inline Topic<MissionPhase> missionPhase() { return {"mission/phase"}; }
/// The UAV's desired state ξ_qd, ξ̇_qd (orientation: the desired yaw), for logs and plots.
inline Topic<RobotPose> desiredPose(const std::string& robot) { return {robot + "/desired_pose"}; }
/// Ground truth, published by the twin's sim node for the ground station's evaluation
/// only; no robot node subscribes to it (on robots there is no such topic).
inline Topic<RobotPose> truePose(const std::string& robot) { return {robot + "/true_pose"}; }
}  // namespace topics

}  // namespace airground::mission

#include "airground/mission/messages.h"
#include "airground/mission/topics.h"

#include <cmath>

namespace airground::mission {

const char* phaseName(Phase phase) {
  switch (phase) {
    case Phase::kIdle: return "idle";
    case Phase::kTakeOff: return "take_off";
    case Phase::kCoverage: return "coverage";
    case Phase::kToCentroid: return "to_centroid";
    case Phase::kReaching: return "reaching";
    case Phase::kLanding: return "landing";
    case Phase::kDone: return "done";
  }
  return "unknown";
}

const char* outcomeName(TaskOutcome outcome) {
  switch (outcome) {
    case TaskOutcome::kReached: return "reached";
    case TaskOutcome::kGaveUp: return "gave_up";
    case TaskOutcome::kAbandoned: return "abandoned";
  }
  return "unknown";
}

const char* missionOutcomeName(MissionOutcome outcome) {
  switch (outcome) {
    case MissionOutcome::kNone: return "none";
    case MissionOutcome::kAllTargetsReached: return "all_targets_reached";
    case MissionOutcome::kTargetsGivenUp: return "targets_given_up";
    case MissionOutcome::kNoTargetsFound: return "no_targets_found";
    case MissionOutcome::kTimeLimit: return "time_limit";
    case MissionOutcome::kWallClockLimit: return "wall_clock_limit";
    case MissionOutcome::kInterrupted: return "interrupted";
    case MissionOutcome::kFailed: return "failed";
    case MissionOutcome::kUavLost: return "uav_lost";
    case MissionOutcome::kStopped: return "stopped";
  }
  return "unknown";
}

double yawOf(const Quaternion& q) {
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

Quaternion quaternionFromYaw(double yaw) { return {std::cos(yaw / 2.0), 0.0, 0.0, std::sin(yaw / 2.0)}; }

std::string ddsTypeName(const std::string& ros_type) {
  // "pkg/msg/Name" -> "pkg::msg::dds_::Name_" (rosidl_generator_dds_idl's scopes).
  const auto last = ros_type.rfind('/');
  std::string scopes = ros_type.substr(0, last == std::string::npos ? 0 : last);
  for (std::size_t at = 0; (at = scopes.find('/', at)) != std::string::npos; at += 2) scopes.replace(at, 1, "::");
  return scopes + "::dds_::" + ros_type.substr(last == std::string::npos ? 0 : last + 1) + "_";
}

}  // namespace airground::mission

#include "airground/mission/uav_state_machine.h"

namespace airground::mission {

UavTransition UavStateMachine::enter(Phase phase, UavAction action) {
  phase_ = phase;
  return {phase, action, MissionOutcome::kNone, ""};
}

std::optional<UavTransition> UavStateMachine::step(const UavSituation& s) {
  switch (phase_) {
    case Phase::kIdle: return enter(Phase::kTakeOff, UavAction::kClimb);
    case Phase::kTakeOff:
      if (s.trajectory_done) return enter(Phase::kCoverage, UavAction::kFlyCoverage);
      return std::nullopt;
    case Phase::kCoverage:
      if (!s.trajectory_done) return std::nullopt;
      if (!s.centroid_known) return end(MissionOutcome::kFailed, "no ground robot heard from");
      return enter(Phase::kToCentroid, UavAction::kFlyToCentroid);
    case Phase::kToCentroid:
      if (!s.trajectory_done) return std::nullopt;
      // Nothing was found: nothing to reach, land.
      if (s.targets == 0) return enter(Phase::kLanding, UavAction::kLandHere);
      return enter(Phase::kReaching, UavAction::kTrackCentroid);
    case Phase::kReaching:
      if (s.all_tasks_ended) return enter(Phase::kLanding, UavAction::kLandFromDesired);
      return std::nullopt;
    case Phase::kLanding: {
      if (!s.landed) return std::nullopt;
      UavTransition t = enter(Phase::kDone, UavAction::kStopMotors);
      if (s.targets == 0) {
        outcome_ = MissionOutcome::kNoTargetsFound;
        reason_ = "no targets found";
      } else if (s.given_up == 0) {
        outcome_ = MissionOutcome::kAllTargetsReached;
        reason_ = "all targets reached";
      } else {
        outcome_ = MissionOutcome::kTargetsGivenUp;
        reason_ = std::to_string(s.given_up) + " of " + std::to_string(s.targets) + " targets given up";
      }
      t.outcome = outcome_;
      t.reason = reason_;
      return t;
    }
    case Phase::kDone: return std::nullopt;
  }
  return std::nullopt;
}

std::optional<UavTransition> UavStateMachine::end(MissionOutcome outcome, std::string reason) {
  if (phase_ == Phase::kDone) return std::nullopt;
  phase_ = Phase::kDone;
  outcome_ = outcome;
  reason_ = std::move(reason);
  return UavTransition{Phase::kDone, UavAction::kNone, outcome_, reason_};
}

}  // namespace airground::mission

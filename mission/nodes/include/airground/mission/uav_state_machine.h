#pragma once
// The UAV's mission as a state machine (paper section III), apart from the node that flies
// it: take_off → coverage → to_centroid → reaching → landing → done. Each control tick the
// node tells it what it knows (`UavSituation`); the machine answers with the transition to
// make and what the node must do for it (`UavAction`), or nothing. It has no bus, clock or
// physics, so every transition is unit-tested on its own (tests/mission/uav_state_machine_test).

#include <cstddef>
#include <optional>
#include <string>

#include "airground/mission/messages.h"

namespace airground::mission {

/// What the UAV knows at a control tick.
struct UavSituation {
  bool trajectory_done = false;  ///< the current trajectory reached its end (or settled)
  bool landed = false;           ///< the landing trajectory is over and the UAV below touchdown
  bool centroid_known = false;   ///< some ground robot's pose has been heard
  std::size_t targets = 0;       ///< targets published so far
  std::size_t given_up = 0;      ///< targets abandoned by every robot
  bool all_tasks_ended = false;  ///< every target's task ended (reached or abandoned)
};

/// What the node does on a transition.
enum class UavAction {
  kClimb,              ///< fly straight up to the coverage altitude
  kFlyCoverage,        ///< fly the coverage lanes
  kFlyToCentroid,      ///< publish the targets, fly over the ground robots' centroid
  kTrackCentroid,      ///< follow the moving centroid (no trajectory)
  kLandHere,           ///< descend where it is (no target: nothing to reach)
  kLandFromDesired,    ///< descend from where it was tracking
  kStopMotors,         ///< landed: zero thrust
  kNone,               ///< the mission ended without a flight action (a failure, an abort)
};

struct UavTransition {
  Phase phase;     ///< entered
  UavAction action;
  MissionOutcome outcome = MissionOutcome::kNone;  ///< set with Phase::kDone
  std::string reason;                              ///< likewise
};

class UavStateMachine {
public:
  Phase phase() const { return phase_; }
  MissionOutcome outcome() const { return outcome_; }
  const std::string& reason() const { return reason_; }

  /// One control tick: the transition to make, or nullopt to stay in the phase.
  std::optional<UavTransition> step(const UavSituation& s);

  /// Ends the mission now with `outcome` and `reason` (a failure of the node's own, a time
  /// limit, a failure elsewhere); nullopt when it had already ended.
  std::optional<UavTransition> end(MissionOutcome outcome, std::string reason);

private:
  UavTransition enter(Phase phase, UavAction action);

  Phase phase_ = Phase::kIdle;
  MissionOutcome outcome_ = MissionOutcome::kNone;
  std::string reason_;
};

}  // namespace airground::mission

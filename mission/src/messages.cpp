#include "airground/mission/messages.h"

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

}  // namespace airground::mission

#pragma once
// The UAV's camera in the twin: the renderer that makes its frames from the true state,
// and the perception pipeline that finds the markers in them (the UAV node's
// MarkerLocator), both configured from the world's camera, markers and BTC.

#include "airground/core/result.h"
#include "airground/mission/mission_runner.h"
#include "airground/mission/world.h"

namespace airground::mission {

/// Fails naming the world field the renderer or the detector refuses.
Result<TwinCamera> makeTwinCamera(const World& world);

}  // namespace airground::mission

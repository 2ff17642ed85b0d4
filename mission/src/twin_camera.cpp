#include "airground/mission/twin_camera.h"

namespace airground::mission {

Result<TwinCamera> makeTwinCamera(const World& /*world*/) {
  // The renderer (datasets) and the pose/fusion stages (perception) plug in here when they
  // land; until then the UAV flies without camera frames and finds no targets.
  return TwinCamera{};
}

}  // namespace airground::mission

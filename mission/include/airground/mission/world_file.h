#pragma once
// Reading a world file (YAML, format in docs/mission.md, `version: 1`). Every problem is
// one line naming the file, the line when known and the field, e.g.
//   worlds/w.yaml:14: field 'camera.width' must be an integer, got 'wide'
//   worlds/w.yaml: field 'markers[2].position': marker 7 at (5.20, 1.00) is outside the search area
// Unknown keys are errors too, so a misspelt optional field is not silently ignored.

#include <string>

#include "airground/core/result.h"
#include "airground/mission/world.h"

namespace airground::mission {

/// Reads and validates a world file.
Result<World> loadWorldFile(const std::string& path);

/// Parses and validates world-file text; `source` names it in errors.
Result<World> parseWorld(const std::string& yaml_text, const std::string& source);

/// The checks a parsed world must pass (also run on generated worlds): ranges, unique ids
/// and names, markers inside the area and off obstacles, start poses inside the area, off
/// obstacles and not overlapping each other.
Status validateWorld(const World& world, const std::string& source);

}  // namespace airground::mission

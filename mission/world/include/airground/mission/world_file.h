#pragma once
// Reading a world file (YAML, format in docs/mission.md, `version: 1`). Every problem is
// one line naming the file, the line when known and the field, e.g.
//   worlds/w.yaml:14: field 'camera.width' must be an integer, got 'wide'
//   worlds/w.yaml:30: field 'lidar.rate' must be in [0.1, 1000], got '1e-12'
//   worlds/w.yaml: field 'markers[2].position': marker 7 at (5.20, 1.00) is outside the search area
// Unknown keys are errors too, so a misspelt optional field is not silently ignored; so are
// duplicated keys, a second document and values outside a field's range (core/yaml_reader.h).

#include <cstdint>
#include <string>

#include "airground/core/result.h"
#include "airground/mission/world.h"

namespace airground::mission {

/// Most memory a world may need in the twin (docs/mission.md, "Ranges"): 2 GiB.
inline constexpr std::uint64_t kMaxWorldMemoryBytes = std::uint64_t{2} << 30;

/// The twin's big allocations for this world, in bytes: the floor texture over the area
/// (2.5 mm texels) and the camera's image buffers.
std::uint64_t estimatedWorldMemory(const World& world);

/// Reads and validates a world file.
Result<World> loadWorldFile(const std::string& path);

/// Parses and validates world-file text; `source` names it in errors.
Result<World> parseWorld(const std::string& yaml_text, const std::string& source);

/// The checks a parsed world must pass (also run on generated worlds): ranges, unique ids
/// and names, markers inside the area and off obstacles, start poses inside the area, off
/// obstacles and not overlapping each other.
Status validateWorld(const World& world, const std::string& source);

}  // namespace airground::mission

// Fuzz target: world-file text (docs/mission.md) through the reader `airground mission
// --world` uses, parse and validation.
#include <cstdint>
#include <string>

#include "airground/mission/world_file.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  airground::fuzz::expectOkOrOneLineError(airground::mission::parseWorld(text, "fuzz_world.yaml"), "world");
  return 0;
}

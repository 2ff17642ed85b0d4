// Fuzz target: a custom ArUco dictionary file (docs/perception.md), read as `--dict` reads it.
#include <cstdint>

#include "airground/perception/marker_dictionary.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = airground::fuzz::writeInputFile("dictionary.yml", data, size);
  airground::fuzz::expectOkOrOneLineError(airground::perception::readDictionaryFile(path), "dictionary");
  return 0;
}

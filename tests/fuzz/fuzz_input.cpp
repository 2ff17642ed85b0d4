#include "fuzz_input.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "process_temp_dir.h"

namespace airground::fuzz {

std::string writeInputFile(const std::string& name, const std::uint8_t* data, std::size_t size) {
  const std::string path = (test::processTempDir() / name).string();
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) {
    std::fprintf(stderr, "fuzz: cannot write the input to %s\n", path.c_str());
    std::abort();
  }
  return path;
}

void expectOneLineError(const Error& error, const char* what) {
  const std::string& m = error.message;
  if (!m.empty() && m.find('\n') == std::string::npos && m.find('\r') == std::string::npos) return;
  std::string shown;  // control characters escaped, so the report shows where the line breaks
  for (const char c : m) {
    if (static_cast<unsigned char>(c) < 0x20) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\x%02x", static_cast<unsigned char>(c));
      shown += escaped;
    } else {
      shown += c;
    }
  }
  std::fprintf(stderr, "fuzz: %s: the error is not one non-empty line: [%s]\n", what, shown.c_str());
  std::abort();
}

}  // namespace airground::fuzz

#pragma once
// Test input files under this test process's own temporary folder. ctest -j runs tests of
// one binary in separate processes at once; a shared name under ::testing::TempDir() was
// rewritten by one test while another read it (CI saw an empty "two.xml").

#include <fstream>
#include <string>

#include "process_temp_dir.h"

namespace airground::perception::test {

/// The path `name` would have in this process's temporary folder.
inline std::string tempPath(const std::string& name) {
  return (airground::test::processTempDir() / name).string();
}

inline std::string writeTempFile(const std::string& name, const std::string& bytes) {
  const std::string path = tempPath(name);
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

}  // namespace airground::perception::test

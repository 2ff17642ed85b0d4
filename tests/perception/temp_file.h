#pragma once
// Writes a test input file under GoogleTest's temporary directory and returns its path.

#include <fstream>
#include <string>

#include <gtest/gtest.h>

namespace airground::perception::test {

inline std::string writeTempFile(const std::string& name, const std::string& bytes) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

}  // namespace airground::perception::test

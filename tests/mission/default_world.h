#pragma once
// The shipped default world, for the tests that run it.

#include <string>

#include <gtest/gtest.h>

#include "airground/mission/world_file.h"

namespace airground::mission::test {

inline World defaultWorld() {
  auto world = loadWorldFile(std::string(AIRGROUND_WORLDS_DIR) + "/default.yaml");
  EXPECT_TRUE(world.ok()) << world.error().message;
  return *world;
}

}  // namespace airground::mission::test

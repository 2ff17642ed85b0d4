#include "airground/mission/world_generator.h"

#include <gtest/gtest.h>

#include "airground/mission/world_file.h"

namespace airground::mission {
namespace {

TEST(RandomWorld, PassesValidationForEverySeed) {
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    const World w = randomWorld(seed);
    const Status s = validateWorld(w, "seed " + std::to_string(seed));
    EXPECT_TRUE(s.ok()) << s.error().message;
  }
}

TEST(RandomWorld, StaysInsideTheRequestedCounts) {
  const RandomWorldParams p;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    const World w = randomWorld(seed, p);
    EXPECT_GE(static_cast<int>(w.ugvs.size()), p.min_ugvs);
    EXPECT_LE(static_cast<int>(w.ugvs.size()), p.max_ugvs);
    EXPECT_GE(static_cast<int>(w.markers.size()), p.min_markers) << seed;
    EXPECT_LE(static_cast<int>(w.markers.size()), p.max_markers);
    EXPECT_LE(static_cast<int>(w.obstacles.size()), p.max_obstacles);
  }
}

TEST(RandomWorld, IsTheSameForTheSameSeed) {
  const World a = randomWorld(42);
  const World b = randomWorld(42);
  ASSERT_EQ(a.markers.size(), b.markers.size());
  for (std::size_t i = 0; i < a.markers.size(); ++i) {
    EXPECT_EQ(a.markers[i].id, b.markers[i].id);
    EXPECT_EQ(a.markers[i].position, b.markers[i].position);
  }
  EXPECT_EQ(a.obstacles.size(), b.obstacles.size());
}

TEST(RandomWorld, DiffersBetweenSeeds) {
  EXPECT_NE(randomWorld(1).markers[0].position, randomWorld(2).markers[0].position);
}

}  // namespace
}  // namespace airground::mission

#include <gtest/gtest.h>

#include "airground/control/evaluation/coverage_flight.h"

namespace airground::control {
namespace {

// The acceptance: the coverage trajectory at 1.0 m over 4 m × 4 m at ε = 0.2 m/s.
TEST(CoverageFlight, TracksTheCoverageTrajectoryWithinThreeCentimetres) {
  auto flight = flyCoverage();
  ASSERT_TRUE(flight.ok()) << flight.error().message;
  EXPECT_GT(flight->simulated_seconds, 60.0);
  EXPECT_LE(flight->rms_position_error, 0.03);
  EXPECT_LE(flight->max_altitude_error, 0.03);
}

TEST(CoverageFlight, RecoversFromAHalfNewtonLateralGustWithinTenCentimetres) {
  auto gust = flyGust();
  ASSERT_TRUE(gust.ok()) << gust.error().message;
  EXPECT_GT(gust->max_excursion, 0.0);
  EXPECT_LE(gust->max_excursion, 0.10);
  EXPECT_LT(gust->final_error, 0.01);  // back at hover
}

TEST(CoverageFlight, RejectsAnInvalidControlRate) {
  CoverageFlightParams p;
  p.control_rate = -1.0;
  auto flight = flyCoverage(p);
  ASSERT_FALSE(flight.ok());
  EXPECT_NE(flight.error().message.find("control_rate"), std::string::npos);
}

}  // namespace
}  // namespace airground::control

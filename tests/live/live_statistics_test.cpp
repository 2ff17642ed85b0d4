#include <gtest/gtest.h>

#include "airground/live/latency_histogram.h"
#include "airground/live/live_statistics.h"

namespace airground::live {
namespace {

TEST(LatencyHistogram, QuantilesAreExactToOneBin) {
  LatencyHistogram h;
  for (int i = 1; i <= 100; ++i) h.add(i * 1e-3 + 3e-6);  // 1..100 ms, inside their bins
  EXPECT_NEAR(h.quantile(0.5), 50.003e-3, 10e-6);
  EXPECT_NEAR(h.quantile(0.99), 99.003e-3, 10e-6);
  EXPECT_GE(h.quantile(0.99), 99.003e-3);  // the upper edge of the bin, never below
  EXPECT_DOUBLE_EQ(h.max(), 100.003e-3);
}

TEST(LatencyHistogram, LatencyAboveTheLastBinReportsTheMaximum) {
  LatencyHistogram h;
  h.add(1.5);
  EXPECT_DOUBLE_EQ(h.quantile(0.99), 1.5);
}

TEST(SampleQuantile, NearestRank) {
  EXPECT_DOUBLE_EQ(sampleQuantile({5, 1, 4, 2, 3}, 0.5), 3);
  EXPECT_DOUBLE_EQ(sampleQuantile({5, 1, 4, 2, 3}, 0.99), 5);
  EXPECT_DOUBLE_EQ(sampleQuantile({}, 0.5), 0);
}

TEST(LiveStatistics, WindowCountsRatesSinceTheLastWindow) {
  const auto t0 = LiveStatistics::Clock::time_point{};
  LiveStatistics s(t0);
  for (int i = 0; i < 30; ++i) s.countCaptured();
  for (int i = 0; i < 27; ++i) s.countProcessed(2e-3);
  for (int i = 0; i < 3; ++i) s.countDropped();
  const LiveWindow w = s.takeWindow(t0 + std::chrono::seconds(2));
  EXPECT_DOUBLE_EQ(w.fps_in, 15.0);
  EXPECT_DOUBLE_EQ(w.fps_processed, 13.5);
  EXPECT_EQ(w.dropped, 3u);
  EXPECT_DOUBLE_EQ(w.latency_p99_ms, 2.0);
  const LiveWindow next = s.takeWindow(t0 + std::chrono::seconds(3));
  EXPECT_EQ(next.dropped, 0u);
  EXPECT_DOUBLE_EQ(next.fps_in, 0.0);
  EXPECT_EQ(s.totals(t0 + std::chrono::seconds(3)).dropped, 3u);
}

}  // namespace
}  // namespace airground::live

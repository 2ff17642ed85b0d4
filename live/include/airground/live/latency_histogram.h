#pragma once
// Latencies of a whole run in fixed memory (a run may last days): 10 µs bins up to
// 200 ms and one overflow bin, so medians and p99 are exact to 10 µs below 200 ms.

#include <cstdint>
#include <vector>

namespace airground::live {

class LatencyHistogram {
public:
  LatencyHistogram();
  void add(double latency_s);
  std::uint64_t count() const { return count_; }
  /// The q-quantile (0 ≤ q ≤ 1) in seconds, at the upper edge of its bin; 0 when empty.
  double quantile(double q) const;
  double max() const { return max_s_; }

private:
  static constexpr double kBinS = 10e-6;
  static constexpr int kBins = 20000;
  std::vector<std::uint64_t> bins_;  ///< kBins bins then the overflow bin
  std::uint64_t count_ = 0;
  double max_s_ = 0.0;
};

/// The q-quantile of a sample (nearest rank), in the sample's unit; 0 when empty.
double sampleQuantile(std::vector<double> sample, double q);

}  // namespace airground::live

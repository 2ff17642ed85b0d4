#include "airground/live/latency_histogram.h"

#include <algorithm>
#include <cmath>

namespace airground::live {

LatencyHistogram::LatencyHistogram() : bins_(kBins + 1, 0) {}

void LatencyHistogram::add(double latency_s) {
  const double s = std::max(latency_s, 0.0);
  const int bin = std::min(static_cast<int>(s / kBinS), kBins);
  ++bins_[bin];
  ++count_;
  max_s_ = std::max(max_s_, s);
}

double LatencyHistogram::quantile(double q) const {
  if (count_ == 0) return 0.0;
  // Nearest rank: the smallest value with at least ceil(q·n) values at or below it.
  const auto rank = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::ceil(q * static_cast<double>(count_))));
  std::uint64_t seen = 0;
  for (int b = 0; b < kBins; ++b) {
    seen += bins_[b];
    if (seen >= rank) return std::min((b + 1) * kBinS, max_s_);
  }
  return max_s_;
}

double sampleQuantile(std::vector<double> sample, double q) {
  if (sample.empty()) return 0.0;
  const auto n = sample.size();
  std::size_t rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(n)));
  rank = std::clamp<std::size_t>(rank, 1, n);
  std::nth_element(sample.begin(), sample.begin() + static_cast<std::ptrdiff_t>(rank - 1), sample.end());
  return sample[rank - 1];
}

}  // namespace airground::live

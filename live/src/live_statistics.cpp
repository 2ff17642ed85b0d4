#include "airground/live/live_statistics.h"

#include <cstdio>

namespace airground::live {

LiveStatistics::LiveStatistics(Clock::time_point start) : start_(start), window_start_(start) {}

void LiveStatistics::countCaptured() {
  std::lock_guard<std::mutex> lock(mutex_);
  ++totals_.captured;
  ++window_captured_;
}

void LiveStatistics::countDropped() {
  std::lock_guard<std::mutex> lock(mutex_);
  ++totals_.dropped;
  ++window_dropped_;
}

void LiveStatistics::countProcessed(double latency_s) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++totals_.processed;
  latency_.add(latency_s);
  window_latency_s_.push_back(latency_s);
}

void LiveStatistics::countSourceFailure() {
  std::lock_guard<std::mutex> lock(mutex_);
  ++totals_.source_failures;
}

void LiveStatistics::countReopen() {
  std::lock_guard<std::mutex> lock(mutex_);
  ++totals_.reopens;
}

LiveWindow LiveStatistics::takeWindow(Clock::time_point now) {
  std::lock_guard<std::mutex> lock(mutex_);
  LiveWindow w;
  w.seconds = std::chrono::duration<double>(now - window_start_).count();
  if (w.seconds > 0.0) {
    w.fps_in = static_cast<double>(window_captured_) / w.seconds;
    w.fps_processed = static_cast<double>(window_latency_s_.size()) / w.seconds;
  }
  w.dropped = window_dropped_;
  w.latency_median_ms = 1e3 * sampleQuantile(window_latency_s_, 0.5);
  w.latency_p99_ms = 1e3 * sampleQuantile(window_latency_s_, 0.99);
  window_start_ = now;
  window_captured_ = 0;
  window_dropped_ = 0;
  window_latency_s_.clear();
  return w;
}

LiveTotals LiveStatistics::totals(Clock::time_point now) const {
  std::lock_guard<std::mutex> lock(mutex_);
  LiveTotals t = totals_;
  t.seconds = std::chrono::duration<double>(now - start_).count();
  t.latency_median_ms = 1e3 * latency_.quantile(0.5);
  t.latency_p99_ms = 1e3 * latency_.quantile(0.99);
  t.latency_max_ms = 1e3 * latency_.max();
  return t;
}

std::string describe(const LiveWindow& w) {
  char line[256];
  std::snprintf(line, sizeof line,
                "live: %.1f fps in, %.1f fps processed, %llu dropped, latency median %.2f ms p99 %.2f ms",
                w.fps_in, w.fps_processed, static_cast<unsigned long long>(w.dropped),
                w.latency_median_ms, w.latency_p99_ms);
  return line;
}

std::string describe(const LiveTotals& t) {
  char line[384];
  const double processed_pct = t.captured ? 100.0 * static_cast<double>(t.processed) / static_cast<double>(t.captured) : 0.0;
  std::snprintf(line, sizeof line,
                "live: summary: %.1f s, %llu frames in, %llu processed (%.2f%%), %llu dropped, "
                "%llu source failures, %llu re-opens, latency median %.2f ms p99 %.2f ms max %.2f ms",
                t.seconds, static_cast<unsigned long long>(t.captured),
                static_cast<unsigned long long>(t.processed), processed_pct,
                static_cast<unsigned long long>(t.dropped),
                static_cast<unsigned long long>(t.source_failures),
                static_cast<unsigned long long>(t.reopens), t.latency_median_ms, t.latency_p99_ms,
                t.latency_max_ms);
  return line;
}

}  // namespace airground::live

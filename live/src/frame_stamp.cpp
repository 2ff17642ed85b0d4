#include "airground/live/frame_stamp.h"

#include <time.h>

#include <algorithm>

namespace airground::live {

namespace {

double readClock(clockid_t id) {
  timespec ts{};
  ::clock_gettime(id, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace

SourceClocks SourceClocks::system() {
  return {[] { return readClock(CLOCK_MONOTONIC); }, [] { return readClock(CLOCK_REALTIME); }};
}

ClockOffset measureClockOffset(const SourceClocks& clocks) {
  const double before = clocks.monotonic_s();
  const double unix_s = clocks.unix_s();
  const double after = clocks.monotonic_s();
  return {unix_s - 0.5 * (before + after)};
}

FrameStamp frameStampFromDriver(double driver_ms, double dequeue_unix_s, const ClockOffset& offset, double max_age_s) {
  if (driver_ms > 0.0) {
    const double unix_s = 1e-3 * driver_ms + offset.unix_minus_monotonic_s;
    const double age_s = dequeue_unix_s - unix_s;
    // The offset is read to a few microseconds: a stamp that close after the dequeue is now.
    if (age_s >= -1e-3 && age_s <= max_age_s) return {unix_s, FrameStampOrigin::kDriver, std::max(age_s, 0.0)};
  }
  return {dequeue_unix_s, FrameStampOrigin::kDequeue, 0.0};
}

}  // namespace airground::live

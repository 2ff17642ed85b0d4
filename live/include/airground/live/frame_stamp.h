#pragma once
// A camera frame's time stamp on the clock the body poses use (UNIX time), from the V4L2
// driver's buffer time stamp when the back-end gives one. OpenCV's V4L2 back-end returns,
// as CAP_PROP_POS_MSEC, the v4l2_buffer timestamp of the frame last dequeued, in ms (0
// before the first frame): the driver's time of the frame (start of exposure or end of
// transfer, as the driver sets V4L2_BUF_FLAG_TSTAMP_SRC_*), on CLOCK_MONOTONIC for every
// driver that sets V4L2_BUF_FLAG_TIMESTAMP_MONOTONIC (all vb2 drivers, uvcvideo among
// them). The dequeue time, which the stamp replaces, is later by the frames OpenCV keeps
// queued (4 buffers: up to 133 ms at 30 fps).

#include <functional>
#include <string>

namespace airground::live {

/// The two clocks a camera frame involves, in seconds; tests put in their own.
struct SourceClocks {
  std::function<double()> monotonic_s;  ///< CLOCK_MONOTONIC, the V4L2 buffers' clock
  std::function<double()> unix_s;       ///< CLOCK_REALTIME, the clock of stamp_s and of the poses
  /// The system's clocks.
  static SourceClocks system();
};

/// UNIX time minus CLOCK_MONOTONIC at one instant.
struct ClockOffset {
  double unix_minus_monotonic_s = 0.0;
};

/// Reads the monotonic clock, the UNIX clock, the monotonic clock again, and pairs the UNIX
/// reading with the mean of the two monotonic ones (the instant it was most likely taken).
ClockOffset measureClockOffset(const SourceClocks& clocks);

enum class FrameStampOrigin {
  kDriver,  ///< the driver's buffer time stamp, converted to UNIX time
  kDequeue  ///< the moment the frame was dequeued (the back-end gave no usable stamp)
};

struct FrameStamp {
  double unix_s = 0.0;
  FrameStampOrigin origin = FrameStampOrigin::kDequeue;
  /// dequeue − stamp, seconds: how long before read() returned the frame was taken (0 at
  /// dequeue). The latency is counted from the stamp, so this is added to it.
  double age_s = 0.0;
};

/// The frame's stamp from the driver's buffer stamp driver_ms (CLOCK_MONOTONIC, ms, as
/// CAP_PROP_POS_MSEC gives it) and the offset measured at open: driver_ms / 1000 + offset.
/// Falls back to the dequeue time dequeue_unix_s when the back-end gives no stamp
/// (driver_ms <= 0) or one that cannot be on CLOCK_MONOTONIC: later than the dequeue (by
/// more than 1 ms, the offset's reading error), or more than max_age_s before it.
FrameStamp frameStampFromDriver(double driver_ms, double dequeue_unix_s, const ClockOffset& offset, double max_age_s);

}  // namespace airground::live

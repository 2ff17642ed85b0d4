#pragma once
// The newest time-stamped body poses of a stream, bounded (the oldest leaves when a new one
// comes in at capacity), kept in time order, and looked up at a frame's time stamp: what
// tf2's BufferCore keeps per frame, for one body. No thread, no clock: the UDP receiver
// locks around it.

#include <cstddef>
#include <deque>
#include <optional>

#include "airground/live/body_pose_interpolation.h"

namespace airground::live {

class BodyPoseBuffer {
public:
  explicit BodyPoseBuffer(std::size_t capacity);

  /// Adds a pose in time order (a datagram may overtake another). Refused, returning
  /// false, when its stamp is already held or it is older than all poses of a full buffer.
  bool insert(TimedBodyPose pose);
  /// ITB at t, interpolated between the two poses around it; nothing outside the poses
  /// held (no extrapolation, no hold), with the reason.
  BodyPoseLookup at(double t) const;
  /// Stamp of the newest pose, nothing while empty.
  std::optional<double> newestStamp() const;
  std::size_t size() const { return poses_.size(); }

private:
  std::size_t capacity_;
  std::deque<TimedBodyPose> poses_;
};

}  // namespace airground::live

#pragma once
// Body poses from a motion-capture bridge: UDP datagrams, each one or more pose lines
// (format in body_pose_source.h), received on a thread of their own into a bounded
// BodyPoseBuffer ordered by each line's t (the bridge's stamp, on the camera's clock).
//
// poseAt(stamp) interpolates at the frame's stamp between the two poses around it, as
// tf2's lookupTransform does. A frame newer than the newest pose waits, up to
// BodyPoseParams::udp_max_wait_s, for the pose that brackets it (tf2's timeout), then gets
// no pose and counts "into the future"; once a wait has timed out, the next frames do not
// wait again until a pose arrives (a stopped bridge costs one wait, not one per frame). A
// frame older than the oldest pose held gets no pose and counts "into the past". The pose
// is never extrapolated and the stale newest pose is never used for a later frame.

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "airground/live/body_pose_buffer.h"
#include "airground/live/body_pose_source.h"

namespace airground::live {

class UdpBodyPoseReceiver : public BodyPoseSource {
public:
  /// Binds HOST:PORT (PORT 0 picks a free one, see port()); fails naming the address.
  static Result<std::unique_ptr<UdpBodyPoseReceiver>> listen(const std::string& host, int port,
                                                             const BodyPoseParams& params = {});
  ~UdpBodyPoseReceiver() override;

  std::optional<vpHomogeneousMatrix> poseAt(double stamp_s) override;
  BodyPoseCounts counts() const override;
  std::string name() const override { return name_; }
  int port() const { return port_; }
  /// Pose lines taken into the buffer.
  std::uint64_t received() const { return received_; }
  /// Lines that were not pose lines, and poses whose stamp was held already or too old.
  std::uint64_t rejected() const { return rejected_; }

private:
  UdpBodyPoseReceiver(int fd, int port, std::string name, const BodyPoseParams& params);
  void receive();

  int fd_;
  int port_;
  std::string name_;
  double max_wait_s_;
  std::atomic<bool> stop_{false};
  std::atomic<std::uint64_t> received_{0};
  std::atomic<std::uint64_t> rejected_{0};
  mutable std::mutex mutex_;
  std::condition_variable arrived_;
  BodyPoseBuffer buffer_;
  BodyPoseCounts counts_;
  bool wait_timed_out_ = false;  ///< no pose has arrived since a frame's wait timed out
  std::thread thread_;
};

}  // namespace airground::live

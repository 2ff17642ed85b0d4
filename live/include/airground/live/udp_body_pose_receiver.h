#pragma once
// Body poses from a motion-capture bridge: UDP datagrams, each one or more pose lines
// (format in body_pose_source.h), received on a thread of their own. The newest pose is
// used for every frame while it is younger than max_age_s, since a bridge's clock is
// rarely the camera's.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "airground/live/body_pose_source.h"

namespace airground::live {

class UdpBodyPoseReceiver : public BodyPoseSource {
public:
  /// Binds HOST:PORT (PORT 0 picks a free one, see port()); fails naming the address.
  static Result<std::unique_ptr<UdpBodyPoseReceiver>> listen(const std::string& host, int port,
                                                             double max_age_s);
  ~UdpBodyPoseReceiver() override;

  std::optional<vpHomogeneousMatrix> poseAt(double stamp_s) override;
  std::string name() const override { return name_; }
  int port() const { return port_; }
  std::uint64_t received() const { return received_; }
  std::uint64_t rejected() const { return rejected_; }

private:
  UdpBodyPoseReceiver(int fd, int port, std::string name, double max_age_s);
  void receive();

  int fd_;
  int port_;
  std::string name_;
  double max_age_s_;
  std::atomic<bool> stop_{false};
  std::atomic<std::uint64_t> received_{0};
  std::atomic<std::uint64_t> rejected_{0};
  std::mutex mutex_;
  std::optional<TimedBodyPose> latest_;
  std::chrono::steady_clock::time_point latest_arrival_;
  std::thread thread_;
};

}  // namespace airground::live

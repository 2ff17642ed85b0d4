#include "airground/live/udp_body_pose_receiver.h"

#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cerrno>
#include <cstring>
#include <sstream>

#include "airground/live/endpoint.h"

namespace airground::live {

Result<std::unique_ptr<UdpBodyPoseReceiver>> UdpBodyPoseReceiver::listen(const std::string& host, int port,
                                                                         const BodyPoseParams& params) {
  Endpoint e{Endpoint::Protocol::kUdp, host, port};
  Result<SocketAddress> addr = resolve(e, true);
  if (!addr) return makeError("argument --pose-source: " + addr.error().message);
  const int fd = ::socket(addr->family, SOCK_DGRAM, 0);
  if (fd < 0) return makeError("argument --pose-source: " + e.url() + ": socket: " + std::strerror(errno));
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&addr->storage), addr->length) != 0) {
    const std::string why = std::strerror(errno);
    ::close(fd);
    return makeError("argument --pose-source: " + e.url() + ": cannot bind: " + why);
  }
  sockaddr_storage bound{};
  socklen_t len = sizeof bound;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&bound), &len);
  const int actual = bound.ss_family == AF_INET6 ? ntohs(reinterpret_cast<sockaddr_in6*>(&bound)->sin6_port)
                                                 : ntohs(reinterpret_cast<sockaddr_in*>(&bound)->sin_port);
  e.port = actual;
  return std::unique_ptr<UdpBodyPoseReceiver>(new UdpBodyPoseReceiver(fd, actual, e.url(), params));
}

UdpBodyPoseReceiver::UdpBodyPoseReceiver(int fd, int port, std::string name, const BodyPoseParams& params)
    : fd_(fd),
      port_(port),
      name_(std::move(name)),
      max_wait_s_(params.udp_max_wait_s),
      buffer_(params.udp_buffer_poses) {
  thread_ = std::thread([this] { receive(); });
}

UdpBodyPoseReceiver::~UdpBodyPoseReceiver() {
  stop_ = true;
  thread_.join();
  ::close(fd_);
}

void UdpBodyPoseReceiver::receive() {
  std::array<char, 65536> buf{};
  while (!stop_) {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, 50) <= 0) continue;  // wake up now and then to see stop_
    const ssize_t n = ::recv(fd_, buf.data(), buf.size(), 0);
    if (n <= 0) continue;
    std::stringstream lines(std::string(buf.data(), static_cast<std::size_t>(n)));
    std::string line;
    while (std::getline(lines, line)) {
      if (line.empty() || line[0] == '#' || line.rfind("t,", 0) == 0) continue;
      Result<TimedBodyPose> pose = parseBodyPoseLine(line, name_);
      if (!pose) {
        ++rejected_;
        continue;
      }
      std::lock_guard<std::mutex> lock(mutex_);
      if (!buffer_.insert(std::move(*pose))) {
        ++rejected_;
        continue;
      }
      ++received_;
      wait_timed_out_ = false;
      arrived_.notify_all();
    }
  }
}

std::optional<vpHomogeneousMatrix> UdpBodyPoseReceiver::poseAt(double stamp_s) {
  std::unique_lock<std::mutex> lock(mutex_);
  BodyPoseLookup found = buffer_.at(stamp_s);
  if (found.where == PoseLookup::kIntoTheFuture && !wait_timed_out_ && max_wait_s_ > 0.0) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                                  std::chrono::duration<double>(max_wait_s_));
    const bool bracketed = arrived_.wait_until(lock, deadline, [&] { return *buffer_.newestStamp() >= stamp_s; });
    if (bracketed) {
      found = buffer_.at(stamp_s);
      ++counts_.waited;
    } else {
      wait_timed_out_ = true;
    }
  }
  counts_.add(found.where);
  return found.iTb;
}

BodyPoseCounts UdpBodyPoseReceiver::counts() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return counts_;
}

}  // namespace airground::live

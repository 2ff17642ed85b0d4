#include "airground/live/udp_body_pose_receiver.h"

#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <sstream>

#include "airground/live/endpoint.h"

namespace airground::live {

Result<std::unique_ptr<UdpBodyPoseReceiver>> UdpBodyPoseReceiver::listen(const std::string& host, int port,
                                                                         double max_age_s) {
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
  return std::unique_ptr<UdpBodyPoseReceiver>(new UdpBodyPoseReceiver(fd, actual, e.url(), max_age_s));
}

UdpBodyPoseReceiver::UdpBodyPoseReceiver(int fd, int port, std::string name, double max_age_s)
    : fd_(fd), port_(port), name_(std::move(name)), max_age_s_(max_age_s) {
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
      latest_ = std::move(*pose);
      latest_arrival_ = std::chrono::steady_clock::now();
      ++received_;
    }
  }
}

std::optional<vpHomogeneousMatrix> UdpBodyPoseReceiver::poseAt(double /*stamp_s*/) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!latest_) return std::nullopt;
  const double age = std::chrono::duration<double>(std::chrono::steady_clock::now() - latest_arrival_).count();
  if (age > max_age_s_) return std::nullopt;
  return latest_->iTb;
}

}  // namespace airground::live

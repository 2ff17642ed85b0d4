#include "airground/live/stream_publisher.h"

#include <fcntl.h>
#include <linux/sockios.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>

namespace airground::live {

using Clock = std::chrono::steady_clock;

namespace {

/// Slice of every wait of the sender thread, so that close() never waits longer for it.
constexpr int kPollSliceMs = 20;

Clock::time_point after(double seconds) {
  return Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}

}  // namespace

Result<std::unique_ptr<StreamPublisher>> StreamPublisher::open(const Endpoint& endpoint,
                                                               const StreamPublisherParams& params) {
  Result<SocketAddress> address = resolve(endpoint, false);
  if (!address) return makeError("argument --publish: " + address.error().message);
  return std::unique_ptr<StreamPublisher>(new StreamPublisher(endpoint, *address, params));
}

StreamPublisher::StreamPublisher(Endpoint endpoint, SocketAddress address, StreamPublisherParams params)
    : endpoint_(std::move(endpoint)), address_(address), params_(params) {
  thread_ = std::thread([this] { send(); });
}

StreamPublisher::~StreamPublisher() { close(); }

void StreamPublisher::close() {
  if (!thread_.joinable()) return;
  flush();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  thread_.join();  // its waits are sliced: it ends within kPollSliceMs
  std::lock_guard<std::mutex> lock(mutex_);
  dropped_ += lines_.size() + unacked_.size();  // never sent, or sent but never acknowledged
  lines_.clear();
  unacked_.clear();
  unacked_bytes_ = 0;
}

void StreamPublisher::publish(std::string line) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stopping_) {
      ++dropped_;
      return;
    }
    if (lines_.size() >= params_.max_queued_lines) {
      lines_.pop_front();
      ++dropped_;
    }
    lines_.push_back(std::move(line));
  }
  changed_.notify_all();
}

bool StreamPublisher::flush() {
  std::unique_lock<std::mutex> lock(mutex_);
  return changed_.wait_for(lock, std::chrono::duration<double>(params_.flush_timeout_s),
                           [this] { return lines_.empty() && !in_flight_ && unacked_.empty(); });
}

std::uint64_t StreamPublisher::sent() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return sent_;
}

std::uint64_t StreamPublisher::dropped() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return dropped_;
}

bool StreamPublisher::isStopping() {
  std::lock_guard<std::mutex> lock(mutex_);
  return stopping_;
}

void StreamPublisher::disconnect() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  std::lock_guard<std::mutex> lock(mutex_);
  // Lines the station had not acknowledged when the connection broke are lost.
  dropped_ += unacked_.size();
  unacked_.clear();
  unacked_bytes_ = 0;
}

bool StreamPublisher::waitFor(short events, double timeout_s) {
  const auto until = after(timeout_s);
  while (!isStopping()) {
    pollfd p{fd_, events, 0};
    const int n = ::poll(&p, 1, kPollSliceMs);
    if (n > 0) return true;
    if (n < 0 && errno != EINTR) return false;
    if (Clock::now() >= until) return false;
  }
  return false;
}

bool StreamPublisher::connectIfNeeded() {
  if (fd_ >= 0) return true;
  const bool tcp = endpoint_.protocol == Endpoint::Protocol::kTcp;
  fd_ = ::socket(address_.family, (tcp ? SOCK_STREAM : SOCK_DGRAM) | SOCK_NONBLOCK, 0);
  if (fd_ < 0) return false;
  // Non-blocking, bounded: a station whose backlog is full drops the SYN, and a blocking
  // connect() would wait the kernel's two minutes of retries.
  if (::connect(fd_, reinterpret_cast<const sockaddr*>(&address_.storage), address_.length) != 0) {
    int error = errno;
    if (error == EINPROGRESS) {
      socklen_t length = sizeof error;
      if (!waitFor(POLLOUT, params_.connect_timeout_s) ||
          ::getsockopt(fd_, SOL_SOCKET, SO_ERROR, &error, &length) != 0)
        error = ETIMEDOUT;
    }
    if (error != 0) {
      disconnect();
      return false;
    }
  }
  if (tcp) {
    const int one = 1;  // lines are small and each one is due now
    ::setsockopt(fd_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  }
  return true;
}

bool StreamPublisher::sendLine(const std::string& line) {
  const std::string framed = line + '\n';
  std::size_t done = 0;
  while (done < framed.size()) {
    const ssize_t n = ::send(fd_, framed.data() + done, framed.size() - done, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    // A station that does not read fills the socket's buffer: wait at most send_timeout_s.
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      if (!waitFor(POLLOUT, params_.send_timeout_s)) return false;
      continue;
    }
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

bool StreamPublisher::settle() {
  if (endpoint_.protocol != Endpoint::Protocol::kTcp || fd_ < 0) return true;
  // A reset connection has dropped what it had not sent: its lines are lost, not delivered.
  char byte = 0;
  const ssize_t peeked = ::recv(fd_, &byte, 1, MSG_PEEK | MSG_DONTWAIT);
  const bool broken = peeked == 0 || (peeked < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR);
  int queued = 0;  // bytes the station's TCP has not acknowledged yet (SIOCOUTQ)
  if (!broken && ::ioctl(fd_, SIOCOUTQ, &queued) == 0) {
    std::lock_guard<std::mutex> lock(mutex_);
    while (!unacked_.empty() && unacked_bytes_ - unacked_.front() >= static_cast<std::size_t>(queued)) {
      unacked_bytes_ -= unacked_.front();
      unacked_.pop_front();
      ++sent_;
    }
  }
  return !broken;
}

void StreamPublisher::send() {
  double backoff_s = params_.reconnect_backoff_initial_s;
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    // With lines sent but not yet acknowledged, look again soon.
    if (unacked_.empty()) changed_.wait(lock, [this] { return stopping_ || !lines_.empty(); });
    else changed_.wait_for(lock, std::chrono::milliseconds(kPollSliceMs), [this] { return stopping_ || !lines_.empty(); });
    if (stopping_) break;
    if (!unacked_.empty()) {
      lock.unlock();
      if (!settle()) disconnect();
      lock.lock();
      changed_.notify_all();
      if (lines_.empty()) continue;
    }
    lock.unlock();
    const bool connected = connectIfNeeded();
    lock.lock();
    if (!connected) {
      // Keep the lines (up to max_queued_lines) for when the station comes up.
      changed_.wait_for(lock, std::chrono::duration<double>(backoff_s), [this] { return stopping_; });
      backoff_s = std::min(2.0 * backoff_s, params_.reconnect_backoff_max_s);
      continue;
    }
    backoff_s = params_.reconnect_backoff_initial_s;
    std::string line = std::move(lines_.front());
    lines_.pop_front();
    in_flight_ = true;
    lock.unlock();
    const bool ok = sendLine(line);
    lock.lock();
    in_flight_ = false;
    if (!ok) {
      ++dropped_;
      lock.unlock();
      disconnect();
      lock.lock();
    } else if (endpoint_.protocol == Endpoint::Protocol::kTcp) {
      unacked_.push_back(line.size() + 1);
      unacked_bytes_ += line.size() + 1;
    } else {
      ++sent_;
    }
    changed_.notify_all();
  }
  lock.unlock();
  if (fd_ >= 0 && !unacked_.empty()) settle();
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

}  // namespace airground::live

#include "airground/live/stream_publisher.h"

#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>

namespace airground::live {

using Clock = std::chrono::steady_clock;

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

StreamPublisher::~StreamPublisher() {
  flush();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
    dropped_ += lines_.size();
    lines_.clear();
  }
  changed_.notify_all();
  thread_.join();
  disconnect();
}

void StreamPublisher::publish(std::string line) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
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
                           [this] { return lines_.empty() && !in_flight_; });
}

std::uint64_t StreamPublisher::sent() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return sent_;
}

std::uint64_t StreamPublisher::dropped() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return dropped_;
}

void StreamPublisher::disconnect() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

bool StreamPublisher::connectIfNeeded() {
  if (fd_ >= 0) return true;
  const bool tcp = endpoint_.protocol == Endpoint::Protocol::kTcp;
  fd_ = ::socket(address_.family, tcp ? SOCK_STREAM : SOCK_DGRAM, 0);
  if (fd_ < 0) return false;
  if (::connect(fd_, reinterpret_cast<const sockaddr*>(&address_.storage), address_.length) != 0) {
    disconnect();
    return false;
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
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

void StreamPublisher::send() {
  double backoff_s = params_.reconnect_backoff_initial_s;
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    changed_.wait(lock, [this] { return stopping_ || !lines_.empty(); });
    if (stopping_) return;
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
    if (!ok) disconnect();
    lock.lock();
    in_flight_ = false;
    if (ok) ++sent_;
    else ++dropped_;
    changed_.notify_all();
  }
}

}  // namespace airground::live

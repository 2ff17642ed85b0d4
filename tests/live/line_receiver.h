#pragma once
// A ground station for tests: listens on 127.0.0.1 (TCP: accepts connections one after the
// other; UDP: takes datagrams) and keeps every line it receives. A TCP station can also be
// bound without listening: connections to its port are refused, yet no other program and no
// outgoing connection can take the port, until listen() opens it.

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace airground::live::testing {

class LineReceiver {
public:
  /// port 0 picks a free port; a given port that is taken leaves port() at 0.
  explicit LineReceiver(bool tcp, int port = 0, bool listen_now = true) : tcp_(tcp) {
    fd_ = ::socket(AF_INET, tcp ? SOCK_STREAM : SOCK_DGRAM, 0);
    const int one = 1;
    ::setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = htons(static_cast<std::uint16_t>(port));
    if (::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) a.sin_port = 0;
    socklen_t len = sizeof a;
    ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len);
    port_ = ntohs(a.sin_port);
    if (listen_now || !tcp) listen();
  }
  ~LineReceiver() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
    ::close(fd_);
  }
  /// Starts taking connections (TCP) or datagrams; the constructor calls it unless told not to.
  void listen() {
    if (thread_.joinable()) return;
    if (tcp_) ::listen(fd_, 4);
    thread_ = std::thread([this] { tcp_ ? acceptLoop() : datagramLoop(); });
  }
  int port() const { return port_; }
  std::vector<std::string> lines() {
    std::lock_guard<std::mutex> lock(mutex_);
    return lines_;
  }
  /// Waits (at most timeout) until n lines arrived; returns how many there are.
  std::size_t waitFor(std::size_t n, std::chrono::milliseconds timeout = std::chrono::seconds(10)) {
    const auto until = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < until) {
      if (lines().size() >= n) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return lines().size();
  }

private:
  bool readable(int fd) {
    pollfd p{fd, POLLIN, 0};
    return ::poll(&p, 1, 20) > 0;
  }
  void add(const std::string& chunk, std::string& partial) {
    partial += chunk;
    std::size_t nl;
    std::lock_guard<std::mutex> lock(mutex_);
    while ((nl = partial.find('\n')) != std::string::npos) {
      lines_.push_back(partial.substr(0, nl));
      partial.erase(0, nl + 1);
    }
  }
  void acceptLoop() {
    char buf[4096];
    while (!stop_) {
      if (!readable(fd_)) continue;
      const int c = ::accept(fd_, nullptr, nullptr);
      if (c < 0) continue;
      std::string partial;
      while (true) {
        if (!readable(c)) {
          if (stop_) break;
          continue;
        }
        const ssize_t n = ::recv(c, buf, sizeof buf, 0);
        if (n <= 0) break;
        add(std::string(buf, static_cast<std::size_t>(n)), partial);
      }
      ::close(c);
    }
  }
  void datagramLoop() {
    char buf[65536];
    std::string partial;
    while (!stop_) {
      if (!readable(fd_)) continue;
      const ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
      if (n > 0) add(std::string(buf, static_cast<std::size_t>(n)), partial);
    }
  }

  bool tcp_;
  int fd_ = -1;
  int port_ = 0;
  std::atomic<bool> stop_{false};
  std::mutex mutex_;
  std::vector<std::string> lines_;
  std::thread thread_;
};

}  // namespace airground::live::testing

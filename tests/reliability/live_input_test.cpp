// live's inputs and outputs on loopback (issue 16): a station that never answers or dies
// mid-stream, a pose source that is a device. Every line published is counted once, as sent
// or dropped, and closing never waits for the kernel's connection retries.

#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdint>
#include <string>
#include <thread>
#include <vector>

#include "airground/live/body_pose_file.h"
#include "airground/live/body_pose_source.h"
#include "airground/live/stream_publisher.h"

namespace airground::live {
namespace {

/// A loopback TCP socket bound to a free port.
int boundSocket(int& port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
  socklen_t len = sizeof a;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
  port = ntohs(a.sin_port);
  return fd;
}

sockaddr_in loopbackAddress(int port) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  return a;
}

TEST(ReliabilityLive, StationWhoseBacklogIsFullDoesNotHoldTheCloseAndEveryLineIsCounted) {
  // listen(0) and never accept, its backlog filled: later connection attempts get no answer
  // (the kernel retries a SYN for about two minutes).
  int port = 0;
  const int station = boundSocket(port);
  ASSERT_EQ(::listen(station, 0), 0);
  std::vector<int> fillers;
  for (int i = 0; i < 3; ++i) {
    const int f = ::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK, 0);
    const sockaddr_in a = loopbackAddress(port);
    ::connect(f, reinterpret_cast<const sockaddr*>(&a), sizeof a);
    fillers.push_back(f);
  }
  StreamPublisherParams params;
  params.flush_timeout_s = 0.2;
  params.connect_timeout_s = 0.2;
  auto publisher = StreamPublisher::open(Endpoint{Endpoint::Protocol::kTcp, "127.0.0.1", port}, params);
  ASSERT_TRUE(publisher);
  for (int i = 0; i < 5; ++i) (*publisher)->publish("{\"frame\":" + std::to_string(i) + "}");
  (*publisher)->close();  // before the fix: blocked in connect() until the kernel gave up
  EXPECT_EQ((*publisher)->sent() + (*publisher)->dropped(), 5u);
  for (int f : fillers) ::close(f);
  ::close(station);
}

TEST(ReliabilityLive, StationKilledMidStreamLosesNoLineFromTheCount) {
  int port = 0;
  const int station = boundSocket(port);
  ASSERT_EQ(::listen(station, 1), 0);
  // Accepts, reads some bytes, then resets the connection (SO_LINGER 0), as a killed station.
  std::thread killed([station] {
    const int c = ::accept(station, nullptr, nullptr);
    char buffer[256];
    std::size_t got = 0;
    while (got < 100) {
      const ssize_t n = ::recv(c, buffer, sizeof buffer, 0);
      if (n <= 0) break;
      got += static_cast<std::size_t>(n);
    }
    const linger reset{1, 0};
    ::setsockopt(c, SOL_SOCKET, SO_LINGER, &reset, sizeof reset);
    ::close(c);
    ::close(station);  // nobody listens any more: re-connections are refused
  });
  StreamPublisherParams params;
  params.flush_timeout_s = 0.5;
  params.reconnect_backoff_initial_s = 0.01;
  params.reconnect_backoff_max_s = 0.02;
  auto publisher = StreamPublisher::open(Endpoint{Endpoint::Protocol::kTcp, "127.0.0.1", port}, params);
  ASSERT_TRUE(publisher);
  const std::size_t published = 200;
  for (std::size_t i = 0; i < published; ++i) {
    (*publisher)->publish("{\"frame\":" + std::to_string(i) + "}");
    if (i == 20) killed.join();  // the rest go to a dead station
  }
  (*publisher)->close();
  EXPECT_EQ((*publisher)->sent() + (*publisher)->dropped(), published);
  EXPECT_GT((*publisher)->dropped(), 0u);
}

TEST(ReliabilityLive, PoseSourceThatIsADeviceIsRefusedByName) {
  const auto poses = BodyPoseFile::read("/dev/zero", 0.1);
  ASSERT_FALSE(poses);
  EXPECT_EQ(poses.error().message, "argument --pose-source: /dev/zero: is not a regular file (a fifo, device or socket)");
}


TEST(ReliabilityLive, PoseLineWithControlCharactersIsOneLineWithoutThem) {
  const auto pose = parseBodyPoseLine(std::string("\0y\rairgro8u,1,2,3,1,0,0,0", 23), "poses.csv:3");
  ASSERT_FALSE(pose);
  EXPECT_EQ(pose.error().message, "poses.csv:3: field 't' is not a number");
  EXPECT_EQ(parseBodyPoseLine("abc,1,2,3,1,0,0,0", "poses.csv:4").error().message,
            "poses.csv:4: field 't' is not a number: 'abc'");
}

}  // namespace
}  // namespace airground::live

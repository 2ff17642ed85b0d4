#include <gtest/gtest.h>

#include <string>

#include "airground/live/endpoint.h"
#include "airground/live/stream_publisher.h"
#include "line_receiver.h"

namespace airground::live {
namespace {

Endpoint loopback(Endpoint::Protocol p, int port) { return Endpoint{p, "127.0.0.1", port}; }

/// flush() returns as soon as the queue is empty; the long limit only matters when a loaded
/// machine starves the sender thread, where the default 2 s could fail the test.
StreamPublisherParams patientFlush() {
  StreamPublisherParams params;
  params.flush_timeout_s = 60.0;
  return params;
}

TEST(StreamPublisher, TcpReceiverGetsEveryPublishedLineInOrder) {
  testing::LineReceiver station(true);
  std::size_t sent = 0;
  {
    auto publisher = StreamPublisher::open(loopback(Endpoint::Protocol::kTcp, station.port()), patientFlush());
    ASSERT_TRUE(publisher) << publisher.error().message;
    for (int i = 0; i < 500; ++i) (*publisher)->publish("{\"frame\":" + std::to_string(i) + "}");
    EXPECT_TRUE((*publisher)->flush());
    sent = (*publisher)->sent();
    EXPECT_EQ((*publisher)->dropped(), 0u);
  }
  EXPECT_EQ(sent, 500u);
  ASSERT_EQ(station.waitFor(500), 500u);
  const auto lines = station.lines();
  for (int i = 0; i < 500; ++i) EXPECT_EQ(lines[i], "{\"frame\":" + std::to_string(i) + "}");
}

TEST(StreamPublisher, TcpLinesQueuedBeforeTheStationListensAreSentOnceItDoes) {
  // The station's port is bound but not listening yet: connections are refused.
  testing::LineReceiver late(true, 0, false);
  const int port = late.port();
  ASSERT_NE(port, 0);
  StreamPublisherParams params;
  params.reconnect_backoff_initial_s = 0.01;
  params.reconnect_backoff_max_s = 0.02;
  params.flush_timeout_s = 10.0;
  auto publisher = StreamPublisher::open(loopback(Endpoint::Protocol::kTcp, port), params);
  ASSERT_TRUE(publisher);
  (*publisher)->publish("first");
  (*publisher)->publish("second");
  late.listen();
  ASSERT_EQ(late.waitFor(2), 2u);
  EXPECT_EQ(late.lines(), (std::vector<std::string>{"first", "second"}));
}

TEST(StreamPublisher, UdpSendsOneDatagramPerLine) {
  testing::LineReceiver station(false);
  {
    auto publisher = StreamPublisher::open(loopback(Endpoint::Protocol::kUdp, station.port()), patientFlush());
    ASSERT_TRUE(publisher);
    for (int i = 0; i < 20; ++i) (*publisher)->publish("line " + std::to_string(i));
    EXPECT_TRUE((*publisher)->flush());
    EXPECT_EQ((*publisher)->sent(), 20u);
  }
  ASSERT_EQ(station.waitFor(20), 20u);
  EXPECT_EQ(station.lines().front(), "line 0");
}

TEST(StreamPublisher, CountsLinesThatFindTheQueueFull) {
  testing::LineReceiver refusing(true, 0, false);  // bound, never listening
  const int port = refusing.port();
  ASSERT_NE(port, 0);
  StreamPublisherParams params;
  params.max_queued_lines = 3;
  params.flush_timeout_s = 0.0;
  auto publisher = StreamPublisher::open(loopback(Endpoint::Protocol::kTcp, port), params);
  ASSERT_TRUE(publisher);
  for (int i = 0; i < 10; ++i) (*publisher)->publish("x");
  EXPECT_GE((*publisher)->dropped(), 6u);  // nobody listens: at most 3 wait, 1 may be in flight
}

TEST(Endpoint, ParsesTcpAndUdpUrls) {
  auto tcp = parseEndpoint("tcp://192.168.1.10:5600", "--publish");
  ASSERT_TRUE(tcp);
  EXPECT_EQ(tcp->protocol, Endpoint::Protocol::kTcp);
  EXPECT_EQ(tcp->host, "192.168.1.10");
  EXPECT_EQ(tcp->port, 5600);
  auto v6 = parseEndpoint("udp://[::1]:9", "--publish");
  ASSERT_TRUE(v6);
  EXPECT_EQ(v6->host, "::1");
  EXPECT_EQ(v6->url(), "udp://[::1]:9");
}

TEST(Endpoint, RejectsAUrlWithoutSchemeOrPort) {
  auto no_scheme = parseEndpoint("192.168.1.10:5600", "argument --publish");
  ASSERT_FALSE(no_scheme);
  EXPECT_EQ(no_scheme.error().message,
            "argument --publish: '192.168.1.10:5600' must start with tcp:// or udp://");
  EXPECT_FALSE(parseEndpoint("tcp://host", "--publish"));
  EXPECT_FALSE(parseEndpoint("tcp://host:99999", "--publish"));
  EXPECT_FALSE(parseEndpoint("tcp://host:12a", "--publish"));
}

}  // namespace
}  // namespace airground::live

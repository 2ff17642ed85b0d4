#pragma once
// Sends the JSON lines of a live run to a ground station: over TCP (one stream, lines ended
// by '\n'; the station listens, we connect, and re-connect with back-off when it goes away)
// or over UDP (one line per datagram). POSIX sockets on a sender thread of its own, so a
// slow or absent station never delays the pipeline: publish() only queues, and a line that
// finds the queue full, is lost with a broken connection or is still unsent at close() is
// counted as dropped. Over TCP a line counts as sent once the station's TCP acknowledged it
// (the socket's unacknowledged bytes, SIOCOUTQ, fell below it); lines a station's kernel
// acknowledged but its program never read cannot be seen from here.

#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "airground/core/result.h"
#include "airground/live/endpoint.h"

namespace airground::live {

struct StreamPublisherParams {
  /// Lines kept while the station is not connected or slow; older ones are dropped first.
  std::size_t max_queued_lines = 4096;
  /// First and longest wait between two TCP connection attempts, seconds.
  double reconnect_backoff_initial_s = 0.1;
  double reconnect_backoff_max_s = 2.0;
  /// At close, how long queued lines may still take to go out, seconds.
  double flush_timeout_s = 2.0;
  /// Longest TCP connection attempt (a station whose backlog is full never answers), and
  /// longest wait for room in the socket's buffer (a station that does not read), seconds.
  double connect_timeout_s = 1.0;
  double send_timeout_s = 1.0;
};

class StreamPublisher {
public:
  /// Resolves the endpoint; the TCP connection is made on the sender thread.
  static Result<std::unique_ptr<StreamPublisher>> open(const Endpoint& endpoint,
                                                       const StreamPublisherParams& params = {});
  /// close().
  ~StreamPublisher();
  /// Sends what is queued (at most flush_timeout_s, the sender's own waits end within
  /// 20 ms of it), then stops: what is still queued or unacknowledged counts as dropped.
  /// Later lines are dropped.
  void close();

  /// Queues one line (without its '\n'); never blocks.
  void publish(std::string line);
  /// Waits until every queued line went out or flush_timeout_s passed; true when empty.
  bool flush();

  std::uint64_t sent() const;
  std::uint64_t dropped() const;
  const Endpoint& endpoint() const { return endpoint_; }

private:
  StreamPublisher(Endpoint endpoint, SocketAddress address, StreamPublisherParams params);
  void send();
  bool connectIfNeeded();
  bool sendLine(const std::string& line);
  /// Counts the acknowledged lines as sent; false when the connection broke.
  bool settle();
  /// Polls fd_ for events in short slices until timeout_s or close(); true when ready.
  bool waitFor(short events, double timeout_s);
  bool isStopping();
  void disconnect();

  Endpoint endpoint_;
  SocketAddress address_;
  StreamPublisherParams params_;
  int fd_ = -1;  ///< sender thread only
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::string> lines_;
  std::deque<std::size_t> unacked_;  ///< bytes of each line sent, not yet acknowledged (TCP)
  std::size_t unacked_bytes_ = 0;
  bool in_flight_ = false;  ///< a line taken from the queue is being sent
  bool stopping_ = false;
  std::uint64_t sent_ = 0;
  std::uint64_t dropped_ = 0;
  std::thread thread_;
};

}  // namespace airground::live

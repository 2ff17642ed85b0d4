#pragma once
// The twin's bus: every node in one process. Published messages wait in one FIFO queue
// until `deliverPending()`, which hands each to the topic's subscribers in the order they
// subscribed; messages published by a callback join the end of the same queue. With the
// scheduler calling `deliverPending()` after every node step, the whole run is a fixed
// sequence of calls: the same seed gives the same run, bit for bit. Subscribing from
// inside a callback is refused (std::logic_error): nodes subscribe when they are built.

#include <cstddef>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "airground/mission/bus.h"

namespace airground::mission {

class InProcessBus final : public Bus {
public:
  /// Delivers every queued message (and those published meanwhile); returns how many.
  std::size_t deliverPending() override;

  /// Messages published so far on all topics (for logs and tests).
  std::size_t publishedCount() const { return published_count_; }

protected:
  void publishErased(const TopicKey& topic, std::shared_ptr<const void> message) override;
  void subscribeErased(const TopicKey& topic, std::function<void(const void*)> callback) override;

private:
  struct Channel {
    std::type_index type;
    std::vector<std::function<void(const void*)>> subscribers;
  };
  struct Pending {
    Channel* channel;
    std::shared_ptr<const void> message;
  };

  Channel& channel(const TopicKey& topic);

  std::map<std::string, Channel> channels_;  // std::map: nodes stay valid across inserts
  std::deque<Pending> queue_;
  std::size_t published_count_ = 0;
  bool delivering_ = false;
};

}  // namespace airground::mission

#include "airground/mission/in_process_bus.h"

#include <stdexcept>

namespace airground::mission {

InProcessBus::Channel& InProcessBus::channel(const TopicKey& topic) {
  auto it = channels_.find(topic.name);
  if (it == channels_.end()) it = channels_.emplace(topic.name, Channel{topic.type, {}}).first;
  // Topic<M> makes this unreachable from node code; it guards hand-made topics.
  if (it->second.type != topic.type)
    throw std::logic_error("topic '" + topic.name + "' used with two message types");
  return it->second;
}

void InProcessBus::publishErased(const TopicKey& topic, std::shared_ptr<const void> message) {
  Channel& ch = channel(topic);
  ++published_count_;
  if (!ch.subscribers.empty()) queue_.push_back({&ch, std::move(message)});
}

void InProcessBus::subscribeErased(const TopicKey& topic,
                                   std::function<void(const void*)> callback) {
  if (delivering_)
    throw std::logic_error("subscribe to '" + topic.name + "' from inside a callback");
  channel(topic).subscribers.push_back(std::move(callback));
}

std::size_t InProcessBus::deliverPending() {
  std::size_t delivered = 0;
  delivering_ = true;
  while (!queue_.empty()) {
    Pending next = std::move(queue_.front());
    queue_.pop_front();
    for (const auto& subscriber : next.channel->subscribers) subscriber(next.message.get());
    ++delivered;
  }
  delivering_ = false;
  return delivered;
}

}  // namespace airground::mission

#pragma once
// The bus every node talks through. Nodes publish and subscribe typed messages on named
// topics and never learn what carries them: `InProcessBus` in the twin (one process, one
// simulated clock, deterministic delivery), a DDS bus on robots (one process per robot).
//
// Contract for implementations:
// - `publish` never calls a subscriber from inside itself; messages are delivered later,
//   from the thread that drives the node (the scheduler's in the twin), so a node's
//   callbacks never run concurrently with its own step.
// - A subscriber receives the messages of one topic in the order they were published.
// - Subscriptions last as long as the bus; a node subscribes in its constructor.

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <typeindex>

#include "airground/mission/topics.h"

namespace airground::mission {

class Bus {
public:
  virtual ~Bus() = default;

  template <class M>
  void publish(const Topic<M>& topic, M message) {
    publishErased(key<M>(topic), std::make_shared<const M>(std::move(message)));
  }

  template <class M>
  void subscribe(const Topic<M>& topic, std::function<void(const M&)> callback) {
    subscribeErased(key<M>(topic), [callback = std::move(callback)](const void* message) {
      callback(*static_cast<const M*>(message));
    });
  }

  /// Hands every message that arrived since the last call to its subscribers, on the
  /// calling thread (the node's); returns how many. The scheduler calls it after each step.
  virtual std::size_t deliverPending() = 0;

  /// A topic with its message type, erased for the virtual interface; `type_name` is the
  /// ROS 2 type the message travels as on DDS ("pkg/msg/Name", see topics.h).
  struct TopicKey {
    std::string name;
    std::type_index type;
    const char* type_name;
  };

protected:
  virtual void publishErased(const TopicKey& topic, std::shared_ptr<const void> message) = 0;
  virtual void subscribeErased(const TopicKey& topic,
                               std::function<void(const void*)> callback) = 0;

private:
  template <class M>
  static TopicKey key(const Topic<M>& topic) {
    return {topic.name, std::type_index(typeid(M)), MessageType<M>::name};
  }
};

}  // namespace airground::mission

#pragma once
// SIGINT and SIGTERM as a stop flag, without a global: the signals are blocked in every
// thread (the mask is inherited by threads started later) and one watcher thread takes
// them with sigtimedwait. The previous mask comes back at destruction.

#include <signal.h>

#include <atomic>
#include <thread>

namespace airground::live {

class SignalWatch {
public:
  /// Call before starting any other thread of the run.
  explicit SignalWatch(std::atomic<bool>& stop);
  ~SignalWatch();
  /// The signal that set stop, 0 when none did.
  int signal() const { return signal_; }

private:
  std::atomic<bool>& stop_;
  std::atomic<bool> done_{false};
  std::atomic<int> signal_{0};
  sigset_t previous_{};
  std::thread thread_;
};

}  // namespace airground::live

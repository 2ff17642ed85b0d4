#pragma once
// SIGINT and SIGTERM as a stop flag, without a global: the signals are blocked in every
// thread (the mask is inherited by threads started later) and one watcher thread takes
// them with sigtimedwait. The previous mask comes back at destruction. Used by the
// long-running commands (`live`, `mission`) so that Ctrl-C ends the run cleanly and what
// it computed is still written.

#include <pthread.h>
#include <signal.h>
#include <time.h>

#include <atomic>
#include <thread>

namespace airground {

class SignalWatch {
public:
  /// Call before starting any other thread of the run.
  explicit SignalWatch(std::atomic<bool>& stop) : stop_(stop) {
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGINT);
    sigaddset(&set, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &set, &previous_);
    thread_ = std::thread([this, set] {
      const timespec tick{0, 50 * 1000 * 1000};
      while (!done_) {
        const int s = sigtimedwait(&set, nullptr, &tick);
        if (s == SIGINT || s == SIGTERM) {
          signal_ = s;
          stop_ = true;
        }
      }
    });
  }
  ~SignalWatch() {
    done_ = true;
    thread_.join();
    pthread_sigmask(SIG_SETMASK, &previous_, nullptr);
  }
  SignalWatch(const SignalWatch&) = delete;
  SignalWatch& operator=(const SignalWatch&) = delete;

  /// The signal that set stop, 0 when none did.
  int signal() const { return signal_; }

private:
  std::atomic<bool>& stop_;
  std::atomic<bool> done_{false};
  std::atomic<int> signal_{0};
  sigset_t previous_{};
  std::thread thread_;
};

}  // namespace airground

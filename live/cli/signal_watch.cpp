#include "signal_watch.h"

#include <pthread.h>
#include <time.h>

namespace airground::live {

SignalWatch::SignalWatch(std::atomic<bool>& stop) : stop_(stop) {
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

SignalWatch::~SignalWatch() {
  done_ = true;
  thread_.join();
  pthread_sigmask(SIG_SETMASK, &previous_, nullptr);
}

}  // namespace airground::live

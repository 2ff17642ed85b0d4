#include <gtest/gtest.h>

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <thread>

#include "airground/core/signal_watch.h"

namespace airground {
namespace {

// In a child process (EXPECT_EXIT forks), where no other thread could take the signal.
void stopOn(int signal_number) {
  std::atomic<bool> stop{false};
  SignalWatch watch(stop);
  ::kill(::getpid(), signal_number);
  for (int i = 0; i < 1000 && !stop; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  std::_Exit(stop && watch.signal() == signal_number ? 0 : 3);
}

TEST(SignalWatch, SigintSetsStopInsteadOfKillingTheProcess) {
  EXPECT_EXIT(stopOn(SIGINT), ::testing::ExitedWithCode(0), "");
}

TEST(SignalWatch, SigtermSetsStopInsteadOfKillingTheProcess) {
  EXPECT_EXIT(stopOn(SIGTERM), ::testing::ExitedWithCode(0), "");
}

}  // namespace
}  // namespace airground

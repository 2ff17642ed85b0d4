#include "airground/mission/in_process_bus.h"
#include "airground/mission/scheduler.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace airground::mission {
namespace {

TEST(Scheduler, StepsEachTaskAtItsOwnRate) {
  InProcessBus bus;
  Scheduler scheduler(bus);
  int dynamics = 0;
  int camera = 0;
  ASSERT_TRUE(scheduler.add({"sim/dynamics", 500.0, [&](TimeNs) { ++dynamics; }}));
  ASSERT_TRUE(scheduler.add({"sim/camera", 15.0, [&](TimeNs) { ++camera; }}));
  scheduler.runUntil(2 * kNanosecondsPerSecond);
  EXPECT_EQ(dynamics, 1001);  // t = 0, 2 ms, ..., 2 s
  EXPECT_EQ(camera, 31);      // t = 0, 1/15 s, ..., 2 s
}

TEST(Scheduler, PlacesTicksOfNonIntegerPeriodsWithoutDrift) {
  InProcessBus bus;
  Scheduler scheduler(bus);
  std::vector<TimeNs> times;
  scheduler.add({"camera", 15.0, [&](TimeNs t) { times.push_back(t); }});
  scheduler.runUntil(100 * kNanosecondsPerSecond);
  ASSERT_EQ(times.size(), 1501u);
  EXPECT_EQ(times[3], 200'000'000);
  EXPECT_EQ(times.back(), 100 * kNanosecondsPerSecond);
}

TEST(Scheduler, RunsTasksDueTogetherInTheOrderAdded) {
  InProcessBus bus;
  Scheduler scheduler(bus);
  std::vector<std::string> order;
  scheduler.add({"b", 10.0, [&](TimeNs t) { if (t == 100'000'000) order.push_back("b"); }});
  scheduler.add({"a", 100.0, [&](TimeNs t) { if (t == 100'000'000) order.push_back("a"); }});
  scheduler.runUntil(100'000'000);
  EXPECT_EQ(order, (std::vector<std::string>{"b", "a"}));
}

TEST(Scheduler, DeliversWhatAStepPublishedBeforeTheNextStep) {
  InProcessBus bus;
  Scheduler scheduler(bus);
  std::vector<TimeNs> seen_by_consumer;
  TimeNs last_received = -1;
  bus.subscribe<RobotPose>(topics::pose("uav"), [&](const RobotPose& p) { last_received = p.stamp_ns; });
  scheduler.add({"producer", 100.0, [&](TimeNs t) { RobotPose p; p.stamp_ns = t; bus.publish(topics::pose("uav"), p); }});
  scheduler.add({"consumer", 100.0, [&](TimeNs) { seen_by_consumer.push_back(last_received); }});
  scheduler.runUntil(20'000'000);
  EXPECT_EQ(seen_by_consumer, (std::vector<TimeNs>{0, 10'000'000, 20'000'000}));
}

TEST(Scheduler, ProfilesEachTaskAndTheDeliveries) {
  InProcessBus bus;
  Scheduler scheduler(bus);
  volatile double sink = 0.0;
  bus.subscribe<RobotPose>(topics::pose("uav"), [&](const RobotPose&) {});
  scheduler.add({"sim/dynamics", 500.0, [&](TimeNs t) { RobotPose p; p.stamp_ns = t; bus.publish(topics::pose("uav"), p); }});
  scheduler.add({"sim/camera", 15.0, [&](TimeNs) {
                   for (int k = 0; k < 200000; ++k) sink = sink + 1e-9 * k;  // a frame's worth of work
                 }});
  scheduler.runUntil(2 * kNanosecondsPerSecond);
  const auto profile = scheduler.profile();
  ASSERT_EQ(profile.size(), 3u);
  EXPECT_EQ(profile[0].first, "sim/dynamics");
  EXPECT_EQ(profile[1].first, "sim/camera");
  EXPECT_EQ(profile[2].first, "bus/delivery");
  for (const auto& [name, seconds] : profile) EXPECT_GE(seconds, 0.0) << name;
  EXPECT_GT(profile[1].second, 0.0);  // 31 steps of 200 000 additions take time on any clock
}

TEST(Scheduler, StopsBetweenInstantsWhenAsked) {
  InProcessBus bus;
  Scheduler scheduler(bus);
  int steps = 0;
  scheduler.add({"count", 100.0, [&](TimeNs) { ++steps; }});
  const TimeNs reached = scheduler.runUntil(10 * kNanosecondsPerSecond, [&] { return steps == 5; });
  EXPECT_EQ(steps, 5);
  EXPECT_EQ(reached, 40'000'000);
}

TEST(Scheduler, RefusesANonPositiveRate) {
  InProcessBus bus;
  Scheduler scheduler(bus);
  EXPECT_FALSE(scheduler.add({"bad", 0.0, [](TimeNs) {}}));
  EXPECT_FALSE(scheduler.add({"bad", -5.0, [](TimeNs) {}}));
  EXPECT_TRUE(scheduler.taskNames().empty());
}

TEST(Scheduler, GivesTheSameTraceOnEveryRun) {
  auto trace = [] {
    InProcessBus bus;
    Scheduler scheduler(bus);
    std::vector<std::string> log;
    scheduler.add({"dyn", 500.0, [&](TimeNs t) { log.push_back("d" + std::to_string(t)); }});
    scheduler.add({"cam", 15.0, [&](TimeNs t) { log.push_back("c" + std::to_string(t)); }});
    scheduler.add({"plan", 20.0, [&](TimeNs t) { log.push_back("p" + std::to_string(t)); }});
    scheduler.runUntil(kNanosecondsPerSecond);
    return log;
  };
  EXPECT_EQ(trace(), trace());
}

}  // namespace
}  // namespace airground::mission

#include "airground/mission/sim_node.h"

#include <vector>

#include <gtest/gtest.h>

#include "airground/control/planners/gd_dwa_planner.h"
#include "airground/mission/in_process_bus.h"
#include "airground/mission/scheduler.h"
#include "airground/mission/ugv_node.h"
#include "default_world.h"

namespace airground::mission {
namespace {

constexpr TimeNs kMs = 1'000'000;

// The default world's sim alone, ugv0 driven by hand: a command at 0 s, then (every
// `period_ms` until `until_ms`, when given) the same command again.
double ugv0SpeedAt(TimeNs at_ms, double command_timeout, TimeNs period_ms = 0, TimeNs until_ms = 0) {
  World world = test::defaultWorld();
  world.mission.command_timeout = command_timeout;
  InProcessBus bus;
  auto sim = SimNode::create(bus, world);
  if (!sim.ok()) {
    ADD_FAILURE() << sim.error().message;
    return -1.0;
  }
  Scheduler scheduler(bus);
  scheduler.add(**sim);
  if (period_ms > 0)
    scheduler.add({"driver", 1000.0 / static_cast<double>(period_ms), [&](TimeNs now) {
                     if (now <= until_ms * kMs) bus.publish(topics::velocityCommand("ugv0"), VelocityCommand{now, "ugv0", 0.2, 0.0});
                   }});
  else
    bus.publish(topics::velocityCommand("ugv0"), VelocityCommand{0, "ugv0", 0.2, 0.0});
  scheduler.runUntil(at_ms * kMs);
  return (*sim)->ugvState(0).velocity.linear;
}

TEST(SimNode, AGroundBaseStopsWhenItsCommandTimesOut) {
  // At 0.2 m/s after 0.1 s (2.5 m/s²); a command last heard at 0 s times out at 0.5 s and
  // the base brakes to a standstill in 0.08 s.
  EXPECT_NEAR(ugv0SpeedAt(300, 0.5), 0.2, 1e-9);
  EXPECT_EQ(ugv0SpeedAt(700, 0.5), 0.0);
  // A longer time-out keeps it going; commands every 0.1 s keep it going, until they stop.
  EXPECT_NEAR(ugv0SpeedAt(700, 2.0), 0.2, 1e-9);
  EXPECT_NEAR(ugv0SpeedAt(2000, 0.5, 100, 3000), 0.2, 1e-9);
  EXPECT_EQ(ugv0SpeedAt(2000, 0.5, 100, 1000), 0.0);
}

TEST(UgvNode, SendsItsNewestCommandAgainAtTheResendRate) {
  control::DynamicWindowParams w;
  auto planner = control::GdDwaPlanner::create(w);
  ASSERT_TRUE(planner.ok());
  for (const double resend : {0.0, 30.0}) {
    InProcessBus bus;
    int commands = 0;
    bus.subscribe<VelocityCommand>(topics::velocityCommand("ugv0"), [&](const VelocityCommand&) { ++commands; });
    UgvParams params;
    params.command_resend_rate = resend;
    UgvNode ugv(bus, "ugv0", *planner, {}, params);
    Scheduler scheduler(bus);
    scheduler.add(ugv);
    // Plans at 0, 0.1, ... 0.9 s; resends at 1/30 and 2/30 s after each (the tick that
    // falls on a plan sends nothing more).
    scheduler.runUntil(1000 * kMs - 1);
    EXPECT_EQ(commands, resend == 0.0 ? 10 : 30) << resend;
  }
}

TEST(UgvNode, ResendsOnlyTheCommandOfThisCycle) {
  // The node's tasks held back (as GuardedUgv does while the coordinator is lost): its last
  // command, from before, is not sent again once it is older than a period.
  control::DynamicWindowParams w;
  auto planner = control::GdDwaPlanner::create(w);
  ASSERT_TRUE(planner.ok());
  InProcessBus bus;
  std::vector<TimeNs> sent;
  bus.subscribe<VelocityCommand>(topics::velocityCommand("ugv0"), [&](const VelocityCommand& c) { sent.push_back(c.stamp_ns); });
  UgvParams params;
  params.command_resend_rate = 30.0;
  UgvNode ugv(bus, "ugv0", *planner, {}, params);
  std::vector<PeriodicTask> tasks = ugv.tasks();
  ASSERT_EQ(tasks.size(), 2u);
  tasks[0].step(0);             // plans at 0 s
  tasks[1].step(0);             // the same instant: nothing more
  tasks[1].step(33 * kMs);      // within the period: sent again
  tasks[1].step(500 * kMs);     // 0.5 s later, no plan since: not sent
  bus.deliverPending();
  EXPECT_EQ(sent, (std::vector<TimeNs>{0, 33 * kMs}));
}

}  // namespace
}  // namespace airground::mission

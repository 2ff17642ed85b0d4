// DdsBus: every message type through Cyclone DDS and back, the ROS 2 conventions, and the
// liveliness of a node cut off and restored. Two buses in this process, loopback only, on
// a domain of their own per test (ctest -j runs tests side by side).

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <optional>
#include <thread>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include "airground/mission/dds_bus.h"
#include "airground/mission/topics.h"

namespace airground::mission {
namespace {

using SteadyClock = std::chrono::steady_clock;

std::unique_ptr<DdsBus> makeBus(std::uint32_t domain, double lease_s = 1.0, double lost_after_s = 3.0) {
  DdsOptions o;
  o.lost_after_s = lost_after_s;
  o.domain_id = domain;
  o.loopback_only = true;
  o.liveliness_lease_s = lease_s;
  auto bus = DdsBus::create(o);
  EXPECT_TRUE(bus) << (bus ? "" : bus.error().message);
  return bus ? std::move(*bus) : nullptr;
}

/// Publishes `m` on `from` until `to` delivers something on the topic (discovery takes a
/// moment, and a volatile writer's first samples go to no one), at most 10 s.
template <class M>
std::optional<M> sendUntilReceived(DdsBus& from, DdsBus& to, const Topic<M>& topic, const M& m) {
  std::optional<M> got;
  to.subscribe<M>(topic, [&](const M& r) {
    if (!got) got = r;
  });
  const auto start = SteadyClock::now();
  while (!got && SteadyClock::now() - start < std::chrono::seconds(10)) {
    from.publish(topic, m);
    to.waitForData(0.05);
    to.deliverPending();
    from.deliverPending();
  }
  return got;
}

class DdsBusTest : public ::testing::Test {
protected:
  // A domain per test: the test's index in this suite keeps them apart under ctest -j.
  static std::uint32_t domain(std::uint32_t k) { return 150 + k; }
};

TEST_F(DdsBusTest, CarriesAGroundRobotsTopicsAsRos2Types) {
  auto a = makeBus(domain(0));
  auto b = makeBus(domain(0));
  ASSERT_TRUE(a && b);

  LidarScan scan;
  scan.stamp_ns = 12 * kNanosecondsPerSecond + 345;
  scan.robot = "ugv0";
  scan.angle_min = -M_PI;
  scan.angle_increment = 2 * M_PI / 360;
  scan.range_min = 0.12;
  scan.range_max = 3.5;
  for (int k = 0; k < 360; ++k) scan.ranges.push_back(0.5f + 0.01f * static_cast<float>(k));
  const auto s = sendUntilReceived(*a, *b, topics::scan("ugv0"), scan);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->stamp_ns, scan.stamp_ns);
  EXPECT_EQ(s->robot, "ugv0");  // from the topic's namespace
  EXPECT_FLOAT_EQ(static_cast<float>(s->angle_min), static_cast<float>(-M_PI));  // float32 on the wire
  EXPECT_FLOAT_EQ(static_cast<float>(s->angle_increment), static_cast<float>(2 * M_PI / 360));
  EXPECT_EQ(s->ranges, scan.ranges);

  // Twist has no stamp: the receiver's now stands in.
  b->setNow(777);
  VelocityCommand cmd{1, "ugv0", 0.22, -1.5};
  const auto c = sendUntilReceived(*a, *b, topics::velocityCommand("ugv0"), cmd);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->linear, 0.22);
  EXPECT_EQ(c->angular, -1.5);
  EXPECT_EQ(c->stamp_ns, 777);
  EXPECT_EQ(c->robot, "ugv0");

  // Odometry: the twist travels in the body frame and comes back in I.
  RobotPose pose;
  pose.stamp_ns = 5 * kNanosecondsPerSecond;
  pose.position = {1.0, 2.0, 0.0};
  pose.orientation = quaternionFromYaw(M_PI / 2);
  pose.linear_velocity = {0.0, 0.2, 0.0};  // forward, for a robot facing +y
  pose.angular_velocity = {0.0, 0.0, 0.3};
  const auto p = sendUntilReceived(*a, *b, topics::pose("ugv0"), pose);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->robot, "ugv0");
  EXPECT_EQ(p->position.y, 2.0);
  EXPECT_NEAR(yawOf(p->orientation), M_PI / 2, 1e-12);
  EXPECT_NEAR(p->linear_velocity.x, 0.0, 1e-12);
  EXPECT_NEAR(p->linear_velocity.y, 0.2, 1e-12);
  EXPECT_EQ(p->angular_velocity.z, 0.3);

  const auto t = sendUntilReceived(*a, *b, topics::clock(), SimClock{3 * kNanosecondsPerSecond + 999'999'999});
  ASSERT_TRUE(t);
  EXPECT_EQ(t->stamp_ns, 3 * kNanosecondsPerSecond + 999'999'999);
}

TEST_F(DdsBusTest, CarriesTheMissionMessages) {
  auto a = makeBus(domain(1));
  auto b = makeBus(domain(1));
  ASSERT_TRUE(a && b);

  TargetList list;
  list.stamp_ns = 42;
  list.targets = {{5, {1.0, 2.0, 0.0}, 7}, {39, {3.0, -1.0, 0.01}, 2}};
  const auto l = sendUntilReceived(*a, *b, topics::targetList(), list);
  ASSERT_TRUE(l);
  ASSERT_EQ(l->targets.size(), 2u);
  EXPECT_EQ(l->targets[1].marker_id, 39);
  EXPECT_EQ(l->targets[1].position.z, 0.01);
  EXPECT_EQ(l->targets[0].observation_count, 7u);

  Assignment as{10, 3, "ugv1", 39, {3.0, -1.0, 0.0}, true};
  const auto g = sendUntilReceived(*a, *b, topics::assignment("ugv1"), as);
  ASSERT_TRUE(g);
  EXPECT_EQ(g->round, 3u);
  EXPECT_EQ(g->robot, "ugv1");
  EXPECT_EQ(g->target_id, 39);
  EXPECT_TRUE(g->park);

  ReachedEvent e{11, "ugv1", 39, TaskOutcome::kGaveUp, {2.9, -1.0, 0.0}};
  const auto r = sendUntilReceived(*a, *b, topics::reached(), e);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->outcome, TaskOutcome::kGaveUp);
  EXPECT_EQ(r->position.x, 2.9);

  MissionPhase ph{12, Phase::kDone, "all targets reached"};
  const auto m = sendUntilReceived(*a, *b, topics::missionPhase(), ph);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->phase, Phase::kDone);
  EXPECT_EQ(m->end_reason, "all targets reached");

  TargetObservation o{13, "uav", 5, {1.0, 2.0, 0.0}, 0.25};
  const auto ob = sendUntilReceived(*a, *b, topics::targetObservations(), o);
  ASSERT_TRUE(ob);
  EXPECT_EQ(ob->robot, "uav");
  EXPECT_EQ(ob->reprojection_error_px, 0.25);

  ActuatorCommand u{14, "uav", 4.9, {0.01, -0.02, 0.0}};
  const auto ac = sendUntilReceived(*a, *b, topics::actuatorCommand("uav"), u);
  ASSERT_TRUE(ac);
  EXPECT_EQ(ac->thrust, 4.9);
  EXPECT_EQ(ac->torque.y, -0.02);

  CameraFrame f;
  f.stamp_ns = 15;
  f.width = 4;
  f.height = 2;
  f.step = 4;
  f.data = {0, 1, 2, 3, 250, 251, 252, 255};
  const auto fr = sendUntilReceived(*a, *b, topics::image("uav"), f);
  ASSERT_TRUE(fr);
  EXPECT_EQ(fr->data, f.data);
  EXPECT_EQ(fr->width, 4u);
  EXPECT_EQ(fr->robot, "uav");
}

TEST_F(DdsBusTest, AReaderMatchesAWriterOfAnyLease) {
  // A ROS 2 publisher offers an infinite lease: a reader asking for a finite one would not
  // match it. Here a writer offering 60 s and a reader's bus whose own lease is 0.5 s.
  auto writer = makeBus(domain(4), 60.0);
  auto reader = makeBus(domain(4), 0.5);
  ASSERT_TRUE(writer && reader);
  const auto got = sendUntilReceived(*writer, *reader, topics::velocityCommand("ugv0"), VelocityCommand{0, "ugv0", 0.1, 0.0});
  ASSERT_TRUE(got);
  EXPECT_EQ(got->linear, 0.1);
}

TEST_F(DdsBusTest, ALateSubscriberGetsTheLatestAssignment) {
  // Transient local: a coordinator restarted (or a robot joining late) reads the state.
  auto a = makeBus(domain(2));
  ASSERT_TRUE(a);
  a->publish(topics::assignment("ugv0"), Assignment{1, 1, "ugv0", 5, {}, false});
  a->publish(topics::assignment("ugv0"), Assignment{2, 2, "ugv0", 7, {}, false});
  auto b = makeBus(domain(2));
  ASSERT_TRUE(b);
  std::vector<std::uint32_t> rounds;
  b->subscribe<Assignment>(topics::assignment("ugv0"), [&](const Assignment& x) { rounds.push_back(x.round); });
  const auto start = SteadyClock::now();
  while (rounds.empty() && SteadyClock::now() - start < std::chrono::seconds(10)) {
    b->waitForData(0.05);
    b->deliverPending();
  }
  ASSERT_EQ(rounds.size(), 1u);  // keep-last 1: the current round only
  EXPECT_EQ(rounds[0], 2u);
}

TEST_F(DdsBusTest, ANodeCutOffIsLostAfterItsLeaseBackWhenItsLinkReturnsAndLostWhenKilled) {
  // The robot is another process (a cut link is per process: two buses of one process
  // share its domain, and deliver to each other without the network).
  // Started as a process of its own (exec, not a bare fork: this process may already run
  // Cyclone's threads), running RobotProcess.CutsItsLinkAtTwoSeconds below.
  const pid_t robot = fork();
  ASSERT_GE(robot, 0);
  if (robot == 0) {
    setenv("AIRGROUND_TEST_ROBOT_PROCESS", "1", 1);
    execl("/proc/self/exe", "test_distributed", "--gtest_filter=RobotProcess.CutsItsLinkAtTwoSeconds",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  auto watcher = makeBus(domain(3), 0.3, 0.6);  // lost 0.6 s after the last sign of life
  ASSERT_TRUE(watcher);
  std::vector<NodeStatus> seen;
  watcher->subscribe<NodeStatus>(topics::nodes(), [&](const NodeStatus& s) { seen.push_back(s); });
  auto waitFor = [&](NodeStatus::State state, double seconds) {
    const auto start = SteadyClock::now();
    while (std::chrono::duration<double>(SteadyClock::now() - start).count() < seconds) {
      watcher->waitForData(0.02);
      watcher->deliverPending();
      if (!seen.empty() && seen.back().state == state) return std::chrono::duration<double>(SteadyClock::now() - start).count();
    }
    return -1.0;
  };
  const bool running = waitFor(NodeStatus::State::kRunning, 10.0) >= 0.0;
  const bool lost = running && waitFor(NodeStatus::State::kLost, 5.0) >= 0.0;   // cut at 2 s
  const bool back = lost && waitFor(NodeStatus::State::kRunning, 10.0) >= 0.0;  // restored at 4 s
  const auto killed_at = SteadyClock::now();
  kill(robot, SIGKILL);
  waitpid(robot, nullptr, 0);
  const double lost_after_kill = back ? waitFor(NodeStatus::State::kLost, 5.0) : -1.0;
  (void)killed_at;
  EXPECT_TRUE(running);
  EXPECT_TRUE(lost) << "no kLost within 5 s of the cut";
  EXPECT_TRUE(back) << "not running again after the link came back";
  ASSERT_GE(lost_after_kill, 0.0) << "no kLost within 5 s of SIGKILL";
  EXPECT_GT(lost_after_kill, 0.4);  // not before lost_after_s…
  EXPECT_LT(lost_after_kill, 1.5);  // …and soon after
  EXPECT_EQ(seen.back().node, "ugv0");
  EXPECT_EQ(seen.back().pid, 1234u);
}

// The robot of the test above, in its own process: announces itself twice a second, cuts
// its link at 2 s for 2 s, and lives until it is killed (at most 30 s).
TEST(RobotProcess, CutsItsLinkAtTwoSeconds) {
  if (!std::getenv("AIRGROUND_TEST_ROBOT_PROCESS")) GTEST_SKIP() << "run by DdsBusTest.ANodeCutOff... only";
  auto bus = makeBus(150 + 3, 0.3);
  ASSERT_TRUE(bus);
  const auto start = SteadyClock::now();
  auto age = [&] { return std::chrono::duration<double>(SteadyClock::now() - start).count(); };
  bool cut = false;
  double beat = 0.0;
  while (age() < 30.0) {
    if (!cut && age() > 2.0) cut = static_cast<bool>(bus->cutLink(2.0));
    if (age() > beat) {  // a node process's heartbeat
      bus->publish(topics::nodes(), NodeStatus{0, "ugv0", "ugv", 1234, NodeStatus::State::kRunning});
      beat += 0.5;
    }
    bus->waitForData(0.05);
    bus->deliverPending();
  }
}

TEST(DdsOptions, RejectABadDomainAndConfiguration) {
  EXPECT_FALSE(checkDomainId(233, "--domain"));
  EXPECT_FALSE(checkDomainId(-1, "--domain"));
  EXPECT_TRUE(checkDomainId(232, "--domain"));
  EXPECT_EQ(checkDomainId(300, "--domain").error().message, "--domain: domain id 300 is outside 0..232");

  ::setenv("ROS_DOMAIN_ID", "30", 1);
  ASSERT_TRUE(rosDomainIdFromEnvironment());
  EXPECT_EQ(*rosDomainIdFromEnvironment(), 30u);
  ::setenv("ROS_DOMAIN_ID", "3x", 1);
  EXPECT_EQ(rosDomainIdFromEnvironment().error().message, "ROS_DOMAIN_ID: '3x' is not an integer");
  ::setenv("ROS_DOMAIN_ID", "999", 1);
  EXPECT_FALSE(rosDomainIdFromEnvironment());
  ::unsetenv("ROS_DOMAIN_ID");
  EXPECT_EQ(*rosDomainIdFromEnvironment(), 0u);

  DdsOptions o;
  o.domain_id = 160;
  o.config = "<CycloneDDS><Domain><General><NoSuchThing>1</NoSuchThing></General></Domain></CycloneDDS>";
  auto bus = DdsBus::create(o);
  ASSERT_FALSE(bus);
  EXPECT_NE(bus.error().message.find("NoSuchThing"), std::string::npos) << bus.error().message;
  EXPECT_EQ(bus.error().message.find('\n'), std::string::npos);
}

}  // namespace
}  // namespace airground::mission

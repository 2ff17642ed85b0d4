#include "airground/mission/in_process_bus.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace airground::mission {
namespace {

TEST(InProcessBus, DeliversNothingBeforeDeliverPending) {
  InProcessBus bus;
  int received = 0;
  bus.subscribe<RobotPose>(topics::pose("uav"), [&](const RobotPose&) { ++received; });
  bus.publish(topics::pose("uav"), RobotPose{});
  EXPECT_EQ(received, 0);
  EXPECT_EQ(bus.deliverPending(), 1u);
  EXPECT_EQ(received, 1);
}

TEST(InProcessBus, DeliversInPublicationOrderAcrossTopics) {
  InProcessBus bus;
  std::vector<std::string> order;
  bus.subscribe<RobotPose>(topics::pose("ugv0"), [&](const RobotPose& m) { order.push_back("pose " + m.robot); });
  bus.subscribe<VelocityCommand>(topics::velocityCommand("ugv0"),
                                 [&](const VelocityCommand& m) { order.push_back("cmd " + std::to_string(m.linear)); });
  bus.publish(topics::velocityCommand("ugv0"), VelocityCommand{0, "ugv0", 1.0, 0.0});
  RobotPose pose;
  pose.robot = "ugv0";
  bus.publish(topics::pose("ugv0"), pose);
  bus.publish(topics::velocityCommand("ugv0"), VelocityCommand{0, "ugv0", 2.0, 0.0});
  bus.deliverPending();
  EXPECT_EQ(order, (std::vector<std::string>{"cmd 1.000000", "pose ugv0", "cmd 2.000000"}));
}

TEST(InProcessBus, CallsSubscribersInSubscriptionOrder) {
  InProcessBus bus;
  std::vector<int> order;
  for (int i = 0; i < 3; ++i)
    bus.subscribe<ReachedEvent>(topics::reached(), [&order, i](const ReachedEvent&) { order.push_back(i); });
  bus.publish(topics::reached(), ReachedEvent{});
  bus.deliverPending();
  EXPECT_EQ(order, (std::vector<int>{0, 1, 2}));
}

TEST(InProcessBus, DeliversMessagesPublishedByCallbacksInTheSameCall) {
  InProcessBus bus;
  std::vector<std::uint32_t> rounds;
  bus.subscribe<ReachedEvent>(topics::reached(), [&](const ReachedEvent&) {
    bus.publish(topics::assignment("ugv0"), Assignment{0, 7, "ugv0", 3, {}});
  });
  bus.subscribe<Assignment>(topics::assignment("ugv0"), [&](const Assignment& a) { rounds.push_back(a.round); });
  bus.publish(topics::reached(), ReachedEvent{});
  EXPECT_EQ(bus.deliverPending(), 2u);
  EXPECT_EQ(rounds, (std::vector<std::uint32_t>{7}));
}

TEST(InProcessBus, KeepsTopicsOfDifferentRobotsApart) {
  InProcessBus bus;
  int ugv0 = 0;
  int ugv1 = 0;
  bus.subscribe<LidarScan>(topics::scan("ugv0"), [&](const LidarScan&) { ++ugv0; });
  bus.subscribe<LidarScan>(topics::scan("ugv1"), [&](const LidarScan&) { ++ugv1; });
  bus.publish(topics::scan("ugv1"), LidarScan{});
  bus.deliverPending();
  EXPECT_EQ(ugv0, 0);
  EXPECT_EQ(ugv1, 1);
}

TEST(InProcessBus, RefusesOneTopicNameWithTwoTypes) {
  InProcessBus bus;
  bus.subscribe<RobotPose>(Topic<RobotPose>{"x"}, [](const RobotPose&) {});
  EXPECT_THROW(bus.publish(Topic<LidarScan>{"x"}, LidarScan{}), std::logic_error);
}

TEST(InProcessBus, RefusesSubscribingFromACallback) {
  InProcessBus bus;
  bool threw = false;
  bus.subscribe<ReachedEvent>(topics::reached(), [&](const ReachedEvent&) {
    try {
      bus.subscribe<ReachedEvent>(topics::reached(), [](const ReachedEvent&) {});
    } catch (const std::logic_error&) {
      threw = true;
    }
  });
  bus.publish(topics::reached(), ReachedEvent{});
  bus.deliverPending();
  EXPECT_TRUE(threw);
}

TEST(Topics, NameDdsTopicsAndTypesAsRos2Does) {
  EXPECT_EQ(ddsTopicName(topics::scan("ugv1")), "rt/ugv1/scan");
  EXPECT_EQ(ddsTopicName(topics::pose("ugv1")), "rt/ugv1/odom");
  EXPECT_EQ(ddsTopicName(topics::clock()), "rt/clock");
  EXPECT_EQ(ddsTypeName(MessageType<LidarScan>::name), "sensor_msgs::msg::dds_::LaserScan_");
  EXPECT_EQ(ddsTypeName(MessageType<VelocityCommand>::name), "geometry_msgs::msg::dds_::Twist_");
  EXPECT_EQ(ddsTypeName(MessageType<Assignment>::name), "airground_msgs::msg::dds_::Assignment_");
}

}  // namespace
}  // namespace airground::mission

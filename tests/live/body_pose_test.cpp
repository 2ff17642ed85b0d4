#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <filesystem>
#include <fstream>
#include <thread>

#include <visp3/core/vpQuaternionVector.h>

#include "process_temp_dir.h"
#include "airground/live/body_pose_buffer.h"
#include "airground/live/body_pose_file.h"
#include "airground/live/udp_body_pose_receiver.h"

namespace airground::live {
namespace {
namespace fs = std::filesystem;

std::string writeFile(const std::string& name, const std::string& text) {
  const fs::path p = airground::test::processTempDir() / ("live_" + name);
  std::ofstream(p) << text;
  return p.string();
}

TEST(BodyPoseFile, InterpolatesPositionAndOrientationBetweenSamples) {
  // yaw 0 at t = 0, yaw 90° at t = 1 (quaternion (cos 45°, 0, 0, sin 45°))
  const std::string path = writeFile("poses.csv",
                                     "# airground body poses v1\n"
                                     "t,x,y,z,qw,qx,qy,qz\n"
                                     "0.0, 0, 0, 2, 1, 0, 0, 0\n"
                                     "1.0, 2, 0, 4, 0.7071067811865476, 0, 0, 0.7071067811865476\n");
  auto file = BodyPoseFile::read(path, 0.05);
  ASSERT_TRUE(file) << file.error().message;
  auto mid = file->poseAt(0.5);
  ASSERT_TRUE(mid);
  EXPECT_NEAR((*mid)[0][3], 1.0, 1e-12);
  EXPECT_NEAR((*mid)[2][3], 3.0, 1e-12);
  vpQuaternionVector q;
  mid->extract(q);
  EXPECT_NEAR(std::abs(q.z()), std::sin(M_PI / 8), 1e-9);  // halfway: yaw 45°
}

TEST(BodyPoseFile, AnswersNothingFarOutsideItsTimeRange) {
  const std::string path = writeFile("poses_range.csv", "0,0,0,1,1,0,0,0\n1,0,0,1,1,0,0,0\n");
  auto file = BodyPoseFile::read(path, 0.05);
  ASSERT_TRUE(file);
  EXPECT_TRUE(file->poseAt(1.04));
  EXPECT_FALSE(file->poseAt(1.2));
  EXPECT_FALSE(file->poseAt(-0.1));
}

TEST(BodyPoseFile, BadLineIsAnErrorNamingFileLineAndField) {
  const std::string path = writeFile("poses_bad.csv", "0,0,0,1,1,0,0,0\n0.1,0,zero,1,1,0,0,0\n");
  auto file = BodyPoseFile::read(path, 0.05);
  ASSERT_FALSE(file);
  EXPECT_EQ(file.error().message, path + ":2: field 'y' is not a number: 'zero'");
}

TEST(BodyPoseFile, TimesThatDoNotIncreaseAreAnError) {
  const std::string path = writeFile("poses_order.csv", "1,0,0,1,1,0,0,0\n0.5,0,0,1,1,0,0,0\n");
  auto file = BodyPoseFile::read(path, 0.05);
  ASSERT_FALSE(file);
  EXPECT_EQ(file.error().message, path + ":2: field 't' does not increase");
}

TEST(BodyPoseLine, NonUnitQuaternionIsAnError) {
  auto p = parseBodyPoseLine("0,0,0,0,2,0,0,0", "udp");
  ASSERT_FALSE(p);
  EXPECT_NE(p.error().message.find("not unit"), std::string::npos);
}

/// Sends one datagram to the receiver on the loopback interface and waits (bounded) until
/// it has taken `expected` poses and rejected `rejected` lines in all.
void sendPoses(const UdpBodyPoseReceiver& receiver, const std::string& datagram, std::uint64_t expected,
               std::uint64_t rejected = 0) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = htons(static_cast<uint16_t>(receiver.port()));
  ::sendto(fd, datagram.data(), datagram.size(), 0, reinterpret_cast<sockaddr*>(&a), sizeof a);
  ::close(fd);
  for (int i = 0; i < 1000 && receiver.received() + receiver.rejected() < expected + rejected; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_EQ(receiver.received(), expected);
  ASSERT_EQ(receiver.rejected(), rejected);
}

std::unique_ptr<UdpBodyPoseReceiver> listenLocally(double max_wait_s, std::size_t buffer_poses = 512) {
  BodyPoseParams params;
  params.udp_max_wait_s = max_wait_s;
  params.udp_buffer_poses = buffer_poses;
  auto receiver = UdpBodyPoseReceiver::listen("127.0.0.1", 0, params);
  EXPECT_TRUE(receiver) << receiver.error().message;
  return receiver ? std::move(*receiver) : nullptr;
}

TEST(UdpBodyPoseReceiver, InterpolatesAtTheFrameStampBetweenTheTwoPosesAroundIt) {
  auto receiver = listenLocally(0.0);
  ASSERT_TRUE(receiver);
  // yaw 0 at t = 5.0, yaw 90° at t = 5.1; the frame at 5.025 is a quarter of the way
  sendPoses(*receiver, "5.0,1,2,3,1,0,0,0\n5.1,5,2,7,0.7071067811865476,0,0,0.7071067811865476\n", 2);
  auto pose = receiver->poseAt(5.025);
  ASSERT_TRUE(pose);
  EXPECT_NEAR((*pose)[0][3], 2.0, 1e-9);
  EXPECT_NEAR((*pose)[2][3], 4.0, 1e-9);
  vpQuaternionVector q;
  pose->extract(q);
  EXPECT_NEAR(std::abs(q.z()), std::sin(M_PI / 16), 1e-9);  // yaw 22.5°
  EXPECT_EQ(receiver->counts().found, 1u);
}

TEST(UdpBodyPoseReceiver, PosesThatArriveOutOfOrderAreInterpolatedInTimeOrder) {
  auto receiver = listenLocally(0.0);
  ASSERT_TRUE(receiver);
  sendPoses(*receiver, "2.0,2,0,0,1,0,0,0\n", 1);
  sendPoses(*receiver, "1.0,0,0,0,1,0,0,0\n", 2);
  auto pose = receiver->poseAt(1.5);
  ASSERT_TRUE(pose);
  EXPECT_NEAR((*pose)[0][3], 1.0, 1e-12);
}

TEST(UdpBodyPoseReceiver, FrameNewerThanTheNewestPoseGetsNoPoseAndCountsIntoTheFuture) {
  auto receiver = listenLocally(0.0);  // no wait: the stale newest pose must not be used
  ASSERT_TRUE(receiver);
  sendPoses(*receiver, "5.0,1,2,3,1,0,0,0\n5.1,4,5,6,1,0,0,0\n", 2);
  EXPECT_FALSE(receiver->poseAt(5.2));
  EXPECT_TRUE(receiver->poseAt(5.1));  // the newest pose itself is not extrapolated
  const BodyPoseCounts c = receiver->counts();
  EXPECT_EQ(c.into_the_future, 1u);
  EXPECT_EQ(c.found, 1u);
}

TEST(UdpBodyPoseReceiver, FrameNewerThanTheNewestPoseWaitsForThePoseThatBracketsIt) {
  auto receiver = listenLocally(60.0);  // bounded, but far longer than the loopback needs
  ASSERT_TRUE(receiver);
  sendPoses(*receiver, "5.0,0,0,1,1,0,0,0\n", 1);
  std::optional<vpHomogeneousMatrix> pose;
  std::thread frame([&] { pose = receiver->poseAt(5.05); });
  std::this_thread::sleep_for(std::chrono::milliseconds(20));  // lets the frame start waiting
  sendPoses(*receiver, "5.1,2,0,1,1,0,0,0\n", 2);
  frame.join();
  ASSERT_TRUE(pose);
  EXPECT_NEAR((*pose)[0][3], 1.0, 1e-9);
  EXPECT_EQ(receiver->counts().found, 1u);
  EXPECT_EQ(receiver->counts().into_the_future, 0u);
}

TEST(UdpBodyPoseReceiver, FrameOlderThanThePosesKeptGetsNoPoseAndCountsIntoThePast) {
  auto receiver = listenLocally(0.0, 2);  // keeps the 2 newest poses
  ASSERT_TRUE(receiver);
  sendPoses(*receiver, "1.0,0,0,1,1,0,0,0\n2.0,1,0,1,1,0,0,0\n3.0,2,0,1,1,0,0,0\n", 3);
  EXPECT_FALSE(receiver->poseAt(1.5));  // 1.0 has left the buffer
  auto pose = receiver->poseAt(2.5);
  ASSERT_TRUE(pose);
  EXPECT_NEAR((*pose)[0][3], 1.5, 1e-12);
  EXPECT_EQ(receiver->counts().into_the_past, 1u);
  EXPECT_EQ(receiver->counts().found, 1u);
}

TEST(UdpBodyPoseReceiver, FrameBeforeTheFirstPoseCountsNoPose) {
  auto receiver = listenLocally(60.0);  // does not wait: there is no stream to wait for
  ASSERT_TRUE(receiver);
  EXPECT_FALSE(receiver->poseAt(0.0));
  EXPECT_EQ(receiver->counts().no_pose, 1u);
}

TEST(UdpBodyPoseReceiver, LineThatIsNotAPoseOrRepeatsAStampIsRejected) {
  auto receiver = listenLocally(0.0);
  ASSERT_TRUE(receiver);
  sendPoses(*receiver, "1.0,0,0,1,1,0,0,0\nnot,a,pose\n1.0,5,0,1,1,0,0,0\n", 1, 2);
  auto pose = receiver->poseAt(1.0);
  ASSERT_TRUE(pose);
  EXPECT_DOUBLE_EQ((*pose)[0][3], 0.0);  // the first pose of that stamp stays
}

TEST(BodyPoseBuffer, RefusesAPoseOlderThanAllPosesOfAFullBuffer) {
  BodyPoseBuffer buffer(2);
  EXPECT_TRUE(buffer.insert({2.0, vpHomogeneousMatrix()}));
  EXPECT_TRUE(buffer.insert({3.0, vpHomogeneousMatrix()}));
  EXPECT_FALSE(buffer.insert({1.0, vpHomogeneousMatrix()}));
  EXPECT_TRUE(buffer.insert({2.5, vpHomogeneousMatrix()}));
  EXPECT_EQ(buffer.size(), 2u);
  EXPECT_EQ(buffer.at(2.2).where, PoseLookup::kIntoThePast);
  EXPECT_EQ(buffer.at(2.7).where, PoseLookup::kFound);
}

}  // namespace
}  // namespace airground::live

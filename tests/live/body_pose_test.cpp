#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include <visp3/core/vpQuaternionVector.h>

#include "process_temp_dir.h"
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

TEST(UdpBodyPoseReceiver, UsesTheNewestPoseFromTheBridge) {
  auto receiver = UdpBodyPoseReceiver::listen("127.0.0.1", 0, 10.0);
  ASSERT_TRUE(receiver) << receiver.error().message;
  EXPECT_FALSE((*receiver)->poseAt(0.0));
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = htons(static_cast<uint16_t>((*receiver)->port()));
  const std::string datagram = "5.0,1,2,3,1,0,0,0\n5.1,4,5,6,1,0,0,0\n";
  ::sendto(fd, datagram.data(), datagram.size(), 0, reinterpret_cast<sockaddr*>(&a), sizeof a);
  ::close(fd);
  for (int i = 0; i < 400 && (*receiver)->received() < 2; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_EQ((*receiver)->received(), 2u);
  auto pose = (*receiver)->poseAt(0.0);
  ASSERT_TRUE(pose);
  EXPECT_DOUBLE_EQ((*pose)[0][3], 4.0);
}

}  // namespace
}  // namespace airground::live

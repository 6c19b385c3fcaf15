// The robot interface over UDP (hw/udp_robot.h) against a bare protocol peer on loopback:
// connect (hello until the first state), sensors from the newest state, commands answering
// it, the reset-request mode once after RequestReset(), and stale / lost robots.
#include "hector/hw/udp_robot.h"

#include <gtest/gtest.h>

#include <thread>

#include "hector/hw/udp_link.h"

namespace hector::hw {
namespace {

StateMessage State(std::uint32_t sequence, double t) {
  StateMessage s;
  s.header.sequence = sequence;
  s.header.robot_time = t;
  s.num_joints = 10;
  for (int j = 0; j < 10; ++j) s.joints.q(j) = 0.1 * j + t;
  s.imu.gyro_B = Vec3(0.1, 0.2, 0.3);
  return s;
}

TEST(UdpRobotTest, ConnectsReadsStatesAndAnswersThem) {
  UdpSocket peer_socket("127.0.0.1", 0);
  MessageLink peer(&peer_socket);
  UdpRobotOptions options;
  options.lockstep = true;
  options.state_timeout_s = 0.05;
  options.connect_timeout_s = 5.0;
  options.bind_host = "127.0.0.1";
  UdpRobot robot(UdpAddress{"127.0.0.1", peer_socket.local_port()}, options);
  // the robot side: answers the first hello with a state
  std::thread robot_side([&] {
    CommandMessage hello;
    ASSERT_EQ(peer.Receive(&hello, 5.0, 0.0), ReceiveStatus::kData);
    EXPECT_EQ(hello.mode, CommandMode::kPassive);
    EXPECT_EQ(hello.state_sequence, 0u);
    peer.Send(State(1, 0.0), 0.0);
  });
  ASSERT_TRUE(robot.Connect());
  robot_side.join();
  EXPECT_EQ(robot.num_joints(), 10);
  robot::Sensors sensors;
  robot.ReadSensors(&sensors);
  EXPECT_EQ(sensors.time, 0.0);
  EXPECT_EQ(sensors.joints.q(4), 0.4);
  EXPECT_EQ(sensors.imu.gyro_B.y(), 0.2);

  // a command answers the newest state
  robot::JointCommand command;
  command.tau_ff(2) = 1.5;
  robot.WriteCommand(command);
  CommandMessage got;
  while (peer.Receive(&got, 0.5, 0.0) == ReceiveStatus::kData && got.state_sequence == 0) {
  }
  EXPECT_EQ(got.state_sequence, 1u);
  EXPECT_EQ(got.mode, CommandMode::kNormal);
  EXPECT_EQ(got.command.tau_ff(2), 1.5);
  EXPECT_EQ(got.num_joints, 10);

  // the next state; then a reset request goes out once
  peer.Send(State(2, 0.001), 0.0);
  ASSERT_TRUE(robot.Advance());
  EXPECT_TRUE(robot.fresh());
  robot.ReadSensors(&sensors);
  EXPECT_EQ(sensors.time, 0.001);
  robot.RequestReset();
  robot.WriteCommand(command);
  ASSERT_EQ(peer.Receive(&got, 0.5, 0.0), ReceiveStatus::kData);
  EXPECT_EQ(got.mode, CommandMode::kResetRequest);
  EXPECT_EQ(got.state_sequence, 2u);
  robot.WriteCommand(command);
  ASSERT_EQ(peer.Receive(&got, 0.5, 0.0), ReceiveStatus::kData);
  EXPECT_EQ(got.mode, CommandMode::kNormal);

  // no new state: the old one is held, counted stale
  ASSERT_TRUE(robot.Advance());
  EXPECT_FALSE(robot.fresh());
  EXPECT_EQ(robot.stale_ticks(), 1);
  robot.ReadSensors(&sensors);
  EXPECT_EQ(sensors.time, 0.001);
  // a duplicate is not a new state
  peer.Send(State(2, 0.001), 0.0);
  ASSERT_TRUE(robot.Advance());
  EXPECT_FALSE(robot.fresh());
  EXPECT_EQ(robot.stats().duplicated, 1u);
}

TEST(UdpRobotTest, ARobotSilentForLongerThanLostAfterIsGone) {
  UdpSocket peer_socket("127.0.0.1", 0);
  UdpRobotOptions options;
  options.lockstep = true;
  options.state_timeout_s = 0.01;
  options.lost_after_s = 0.05;
  options.connect_timeout_s = 0.1;
  options.bind_host = "127.0.0.1";
  UdpRobot robot(UdpAddress{"127.0.0.1", peer_socket.local_port()}, options);
  EXPECT_FALSE(robot.Connect()) << "nobody answers";
  bool alive = true;
  for (int i = 0; i < 20 && alive; ++i) alive = robot.Advance();
  EXPECT_FALSE(alive);
}

}  // namespace
}  // namespace hector::hw

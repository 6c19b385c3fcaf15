// The simulated robot behind the link (hw/robot_server.h) on loopback, driven by a bare
// protocol client: the watchdog damps within its time + 2 ticks when commands stop, and bad
// commands (NaN, beyond the peak torque, negative gains) are rejected robot-side and never
// reach the plant; the state message carries the status.
#include "hector/hw/robot_server.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "hector/hw/udp_link.h"
#include "hector/scenario/runner.h"

namespace hector::hw {
namespace {

scenario::RunConfig StandConfig() {
  return scenario::LoadRunConfig(std::string(HECTOR_SOURCE_DIR) + "/scenarios/stand.yaml", {});
}

// a robot server and a bare client on two loopback sockets, lockstep
struct Link {
  scenario::PlantSide plant_side;
  UdpSocket server_socket{"127.0.0.1", 0};
  UdpSocket client_socket{"127.0.0.1", 0};
  MessageLink client{&client_socket};
  RobotServer server;
  StateMessage state;

  static scenario::ClosedLoopOptions Options() {
    scenario::ClosedLoopOptions o;
    o.record = false;
    return o;
  }
  static RobotServerOptions ServerOptions() {
    RobotServerOptions o;
    o.lockstep = true;
    o.command_timeout_s = 0.002;
    return o;
  }
  Link()
      : plant_side(StandConfig(), Options()),
        server(&plant_side, &server_socket, ServerOptions()) {
    server_socket.SetPeer("127.0.0.1", client_socket.local_port());
    client_socket.SetPeer("127.0.0.1", server_socket.local_port());
  }
  // the robot's state of this tick, as the client receives it
  void SendAndReceiveState() {
    server.SendState();
    ASSERT_EQ(client.Receive(&state, 0.5, 0.0), ReceiveStatus::kData);
  }
  // a joint PD holding the measured pose, answering the last state
  CommandMessage Hold() const {
    CommandMessage c;
    c.header.sequence = next_sequence;
    c.state_sequence = state.header.sequence;
    c.num_joints = state.num_joints;
    for (int j = 0; j < state.num_joints; ++j) {
      c.command.q_des(j) = state.joints.q(j);
      c.command.kp(j) = 100.0;
      c.command.kd(j) = 2.0;
    }
    return c;
  }
  void Send(CommandMessage c) {
    c.header.sequence = next_sequence++;
    ASSERT_TRUE(client.Send(c, 0.0));
  }
  std::uint32_t next_sequence = 0;
};

TEST(RobotServerTest, WatchdogDampsWithinItsTimePlusTwoTicksWhenCommandsStop) {
  Link link;
  for (int tick = 0; tick < 50; ++tick) {
    link.SendAndReceiveState();
    link.Send(link.Hold());
    ASSERT_TRUE(link.server.ReceiveAndAdvance());
    ASSERT_EQ(link.server.safety().applied_mode(), CommandMode::kNormal);
  }
  // commands stop: the held command goes on until the watchdog (10 ticks) trips
  const int watchdog_ticks = 10;
  int damped_after = -1;
  for (int missing = 1; missing <= watchdog_ticks + 5; ++missing) {
    link.SendAndReceiveState();
    ASSERT_TRUE(link.server.ReceiveAndAdvance());
    if (damped_after < 0 && link.server.safety().applied_mode() == CommandMode::kDamping) {
      damped_after = missing;
    }
  }
  ASSERT_GT(damped_after, 0);
  EXPECT_LE(damped_after, watchdog_ticks + 2);
  EXPECT_GE(damped_after, watchdog_ticks - 1) << "not before the watchdog time";
  // damping on every joint reaches the plant; the state message says so
  const robot::JointCommand& applied = link.server.applied();
  EXPECT_EQ(applied.tau_ff.norm() + applied.kp.norm(), 0.0);
  EXPECT_GT(applied.kd(3), 0.0);
  link.SendAndReceiveState();
  EXPECT_TRUE(link.state.status.watchdog_tripped);
  EXPECT_TRUE(link.state.status.damping_active);
  EXPECT_EQ(link.state.status.watchdog_trips, 1u);
  EXPECT_EQ(link.state.applied_mode, CommandMode::kDamping);
  ASSERT_TRUE(link.server.ReceiveAndAdvance());
  // the way back: a reset request, then commands are applied again
  link.SendAndReceiveState();
  CommandMessage reset = link.Hold();
  reset.mode = CommandMode::kResetRequest;
  link.Send(reset);
  ASSERT_TRUE(link.server.ReceiveAndAdvance());
  EXPECT_EQ(link.server.safety().applied_mode(), CommandMode::kPassive);
  link.SendAndReceiveState();
  link.Send(link.Hold());
  ASSERT_TRUE(link.server.ReceiveAndAdvance());
  EXPECT_EQ(link.server.safety().applied_mode(), CommandMode::kNormal);
}

TEST(RobotServerTest, BadCommandsAreRejectedAndNeverReachThePlant) {
  Link link;
  const model::RobotModel& model = link.plant_side.plant().robot_model();
  const std::array<JointSafetyLimits, kMaxJoints> limits = SafetyLimitsOf(model);
  const int n = model.num_joints();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  int bad_sent = 0;
  for (int tick = 0; tick < 60; ++tick) {
    link.SendAndReceiveState();
    CommandMessage c = link.Hold();
    if (tick >= 20 && tick < 44 && tick % 2 == 0) {
      // one bad value of each kind, on purpose, every other tick (a good command between:
      // the watchdog does not trip)
      switch ((tick / 2) % 4) {
        case 0: c.command.tau_ff(tick % n) = nan; break;
        case 1: c.command.tau_ff(tick % n) = 2.0 * limits[tick % n].tau_max; break;
        case 2: c.command.kp(tick % n) = -5.0; break;
        case 3: c.command.kd(tick % n) = std::numeric_limits<double>::infinity(); break;
      }
      ++bad_sent;
    }
    link.Send(c);
    ASSERT_TRUE(link.server.ReceiveAndAdvance());
    // what the plant got this tick passes every check, and the plant's torques are finite
    EXPECT_EQ(CheckCommand(link.server.applied(), n, limits, RobotSafetyConfig{}),
              CommandCheck::kOk)
        << "tick " << tick;
    for (int j = 0; j < n; ++j) {
      EXPECT_TRUE(std::isfinite(link.plant_side.plant().torque_record().applied(j)));
      EXPECT_LE(std::abs(link.plant_side.plant().torque_record().applied(j)),
                limits[j].tau_max * (1 + 1e-9));
    }
  }
  EXPECT_EQ(link.server.unsafe_applied(), 0u);
  link.SendAndReceiveState();
  EXPECT_EQ(link.state.status.rejected_commands, static_cast<std::uint32_t>(bad_sent));
  EXPECT_FALSE(link.state.status.watchdog_tripped) << "good commands in between";
  // the robot stood through it: the held good command was applied instead
  EXPECT_FALSE(link.plant_side.plant().ground_truth().body_touches_ground);
}

}  // namespace
}  // namespace hector::hw

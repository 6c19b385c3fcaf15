// The robot as the controller sees it, across the hardware link (issue 17 item 2, SPEC
// section 12): a robot::RobotInterface over UDP, so HectorController and the scenario's
// ControlSide run unchanged against any robot speaking the protocol (hw/protocol.h).
//   ReadSensors   the newest accepted state message (held when none new arrived: the
//                 controller's staleness check, ControllerConfig::max_state_age_s, sees its
//                 time stop)
//   WriteCommand  one command message answering that state; mode kNormal, or kResetRequest
//                 once after RequestReset() (the way back from a latched robot-side damping)
//   Advance       lockstep: waits for the next state (the robot steps once per exchange);
//                 real time: takes whatever arrived (the caller paces with hw::RealTimeLoop).
//                 Returns false when no state arrived for lost_after_s (the robot is gone).
// No heap after Connect().
#pragma once

#include <cstdint>

#include "hector/hw/link_stats.h"
#include "hector/hw/protocol.h"
#include "hector/hw/udp_link.h"
#include "hector/robot/robot_interface.h"

namespace hector::hw {

class FaultInjector;

/// Options of the controller's end of the link.
struct UdpRobotOptions {
  bool lockstep = true;           // wait for each state (deterministic runs); false: real time
  double control_period = 0.001;  // s
  double state_timeout_s = 0.25;  // s (wall), lockstep: longest wait for the next state
  double lost_after_s = 5.0;      // s (wall) without any state: the robot is gone
  double connect_timeout_s = 20.0;  // s (wall), Connect(): wait for the first state
  std::string bind_host = "0.0.0.0";
  int bind_port = 0;              // 0: ephemeral
};

/// See the file comment. Not copyable.
class UdpRobot : public robot::RobotInterface {
 public:
  /// Binds the local socket and aims it at `robot`. outgoing / incoming: optional fault
  /// injectors on the commands sent / states received (not owned). Throws ConfigError.
  UdpRobot(const UdpAddress& robot, const UdpRobotOptions& options,
           FaultInjector* outgoing = nullptr, FaultInjector* incoming = nullptr);

  /// Sends hello commands (mode kPassive, answering no state) until the first state arrives;
  /// learns num_joints. Returns false after connect_timeout_s.
  bool Connect();

  int num_joints() const override { return num_joints_; }
  double control_period() const override { return options_.control_period; }
  void ReadSensors(robot::Sensors* sensors) override;
  void WriteCommand(const robot::JointCommand& command) override;
  bool Advance() override;

  /// The next command asks the robot to leave its latched damping (CommandMode::kResetRequest).
  void RequestReset() { reset_requested_ = true; }
  /// The newest accepted state message.
  const StateMessage& state() const { return state_; }
  /// True when the last Advance() brought a new state.
  bool fresh() const { return fresh_; }
  /// Ticks (Advance calls) without a new state in a row.
  std::int64_t stale_ticks() const { return stale_ticks_; }
  /// Packet statistics of the received states and the socket's send counters.
  const LinkStats& stats() const { return link_.stats(); }
  const UdpSocket& socket() const { return socket_; }
  std::uint64_t commands_sent() const { return command_sequence_; }

 private:
  // the clock the link's injectors and tracker use: robot time in lockstep, wall otherwise
  double Now() const;

  UdpRobotOptions options_;
  UdpSocket socket_;
  MessageLink link_;
  int num_joints_ = 0;
  StateMessage state_;
  StateMessage incoming_;
  CommandMessage command_;
  std::uint32_t command_sequence_ = 0;
  bool reset_requested_ = false;
  bool fresh_ = false;
  std::int64_t stale_ticks_ = 0;
  double last_state_wall_s_ = 0.0;
};

/// Wall-clock seconds on CLOCK_MONOTONIC.
double MonotonicSeconds();

}  // namespace hector::hw

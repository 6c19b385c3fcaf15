// The simulated robot behind the hardware link (issue 17 item 2, SPEC section 12): the
// scenario's MuJoCo plant (scenario::PlantSide: disturbances, payloads, ground-truth metrics
// and log), the robot-side safety layer (hw/robot_safety.h) and the robot's end of the link.
// One robot tick:
//   SendState()         sensors of this tick -> state message (status, last command, robot
//                       tick; sensor faults applied when an injector is given) -> sent
//   ReceiveAndAdvance() lockstep: waits for the command answering that state (at most
//                       command_timeout_s; then goes on, the held command and the watchdog
//                       counting); real time: takes what arrived. Each accepted command goes
//                       through RobotSafety; the result (actuator fault applied after it, as
//                       a real joint would lose it) drives the plant one tick.
// `hector robot-sim` calls Step() (both); the soak calls the two halves around the
// controller's tick in one thread. What reaches the plant is re-checked independently
// (unsafe_applied(): must stay 0). No heap in a tick.
#pragma once

#include <cstdint>

#include "hector/hw/robot_safety.h"
#include "hector/hw/rt_loop.h"
#include "hector/io/json_writer.h"
#include "hector/hw/udp_link.h"
#include "hector/scenario/closed_loop.h"

namespace hector::hw {

class FaultInjector;
class SensorFaultInjector;

/// Options of the robot's end of the link.
struct RobotServerOptions {
  bool lockstep = true;            // one plant tick per state/command exchange
  double command_timeout_s = 0.05; // s (wall), lockstep: longest wait for a command
  double controller_lost_s = 3.0;  // s (wall) without any command: Step() returns false
  RobotSafetyConfig safety;
};

/// See the file comment. Not copyable.
class RobotServer {
 public:
  /// plant_side and socket must outlive the server. outgoing: optional injector on the state
  /// datagrams; sensor_faults: optional sensor/actuator faults (not owned).
  RobotServer(scenario::PlantSide* plant_side, UdpSocket* socket,
              const RobotServerOptions& options, FaultInjector* outgoing = nullptr,
              SensorFaultInjector* sensor_faults = nullptr);

  /// Waits for the controller's first datagram (its address becomes the peer). Returns
  /// false after timeout_s.
  bool WaitForController(double timeout_s);
  /// SendState() then ReceiveAndAdvance().
  bool Step();
  /// Sends this tick's state.
  void SendState();
  /// Takes the command(s), applies the safety layer and advances the plant one tick. Returns
  /// false when the plant stopped or (lockstep) the controller was silent controller_lost_s.
  bool ReceiveAndAdvance();

  /// Puts the robot back at a keyframe (the soak's reset); the robot time stays monotonic
  /// (the plant restarts at 0, the offset keeps counting). The safety layer is not reset: a
  /// latched damping still needs the controller's reset request.
  void ResetPlant(const std::string& keyframe);

  /// Robot time [s] of the current tick (plant time + the offset of earlier resets).
  double robot_time() const;
  const RobotSafety& safety() const { return safety_; }
  const LinkStats& command_stats() const { return link_.stats(); }
  /// Ticks whose applied command failed CheckCommand (must stay 0).
  std::uint64_t unsafe_applied() const { return unsafe_applied_; }
  /// Ticks in which no new command was accepted.
  std::uint64_t ticks_without_command() const { return ticks_without_command_; }
  std::uint64_t ticks() const { return robot_tick_; }
  /// The command the plant got last tick.
  const robot::JointCommand& applied() const { return applied_; }
  scenario::PlantSide& plant_side() { return *plant_side_; }

 private:
  scenario::PlantSide* plant_side_;
  UdpSocket* socket_;
  RobotServerOptions options_;
  MessageLink link_;
  SensorFaultInjector* sensor_faults_;
  RobotSafety safety_;
  std::array<JointSafetyLimits, kMaxJoints> limits_{};
  robot::Sensors sensors_;
  StateMessage state_;
  CommandMessage command_;
  robot::JointCommand applied_;
  std::uint32_t state_sequence_ = 0;
  std::uint32_t last_command_sequence_ = 0;
  std::uint64_t robot_tick_ = 0;
  std::uint64_t unsafe_applied_ = 0;
  std::uint64_t ticks_without_command_ = 0;
  double time_offset_ = 0.0;
  double last_command_wall_s_ = 0.0;
};

/// Writes a link's packet counters as a JSON object (the metrics files of robot-sim, control
/// and soak).
void WriteLinkStatsJson(const LinkStats& stats, io::JsonWriter* json);
/// Writes a real-time loop's timing statistics as a JSON object (control_metrics.json of
/// `hector control`, link.json of `hector robot-sim`).
void WriteLoopTimingJson(const LoopTimingStats& timing, io::JsonWriter* json);
/// Writes the robot-side status counters as a JSON object.
void WriteRobotStatusJson(const RobotStatus& status, io::JsonWriter* json);

/// The safety limits of a robot model (position range, peak speed and torque per joint).
std::array<JointSafetyLimits, kMaxJoints> SafetyLimitsOf(const model::RobotModel& robot);

}  // namespace hector::hw

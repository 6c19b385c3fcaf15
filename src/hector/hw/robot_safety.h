// Robot-side safety of the hardware link (issue 17 item 3, SPEC section 12), independent of the
// controller: what a motor-board supervisor does between the link and the actuators.
//   watchdog   no valid command for longer than watchdog_s (counted in robot ticks, so the
//              lockstep simulation counts simulated time) -> damping, latched until a command
//              with mode kResetRequest arrives (the way back; the robot applies passive then)
//   checks     a command with a non-finite value, a negative or too large gain, a feed-forward
//              torque beyond the joint's peak torque or a position target outside the joint's
//              range (with kp > 0) is rejected whole: the previous valid command is held
//   limits     at every tick, a joint beyond its position range or its peak speed (by the
//              margins of RobotSafetyConfig) gets no torque pushing it further out: that
//              joint is damped instead (clamped)
// Everything is counted in the RobotStatus the state message carries. No heap after
// construction.
#pragma once

#include <array>
#include <cstdint>

#include "hector/common/types.h"
#include "hector/common/visit.h"
#include "hector/hw/protocol.h"
#include "hector/robot/robot_interface.h"

namespace hector::hw {

/// Robot-side safety settings (robot-sim's `safety` keys).
struct RobotSafetyConfig {
  double watchdog_s = 0.010;   // s, no valid command for longer than this -> damping
  double damping_kd = 3.0;     // N m s/rad, the robot's own damping (watchdog, kDamping mode)
  double max_kp = 2000.0;      // N m/rad, largest accepted position gain
  double max_kd = 100.0;       // N m s/rad, largest accepted velocity gain
  double torque_tolerance = 1e-9;  // relative slack on the peak torque check
  // the per-tick guard acts this far beyond a joint's range and peak speed (inside it, the
  // joint's end stop and the actuator's torque-speed envelope act, as on the motor boards;
  // the encoders' noise must not trip it)
  double range_margin = 0.05;   // rad
  double speed_margin = 0.10;   // fraction of the peak speed

  template <typename Archive>
  void Visit(Archive* a) {
    a->Visit("watchdog_s", &watchdog_s, "damping when no valid command arrived this long [s]",
             Range{0.001, 10.0});
    a->Visit("damping_kd", &damping_kd, "robot-side damping gain [N m s/rad]", Range{0, 200});
    a->Visit("max_kp", &max_kp, "largest accepted kp [N m/rad]", Range{0, 1e5});
    a->Visit("max_kd", &max_kd, "largest accepted kd [N m s/rad]", Range{0, 1e4});
    a->Visit("torque_tolerance", &torque_tolerance,
             "relative slack on the feed-forward peak torque check", Range{0, 0.1});
    a->Visit("range_margin", &range_margin, "guard acts this far beyond a joint's range [rad]",
             Range{0, 1});
    a->Visit("speed_margin", &speed_margin,
             "guard acts this fraction beyond a joint's peak speed", Range{0, 1});
  }
};

/// Limits of one joint, joint side (the robot model's, model::JointLimits).
struct JointSafetyLimits {
  double q_min = 0.0;    // rad
  double q_max = 0.0;    // rad
  double qd_max = 0.0;   // rad/s, peak speed
  double tau_max = 0.0;  // N m, peak torque
};

/// Why a command was rejected (the first failed check).
enum class CommandCheck { kOk, kNonFinite, kBadGain, kTorqueLimit, kPositionLimit, kBadJoints };

/// Checks one command against the limits (first num_joints joints). No allocation.
CommandCheck CheckCommand(const robot::JointCommand& command, int num_joints,
                          const std::array<JointSafetyLimits, kMaxJoints>& limits,
                          const RobotSafetyConfig& config);

/// The robot-side supervisor (see the file comment). One per robot; not copyable.
class RobotSafety {
 public:
  /// tick_s: the robot's control period [s]; limits of the first num_joints joints.
  RobotSafety(const RobotSafetyConfig& config, int num_joints,
              const std::array<JointSafetyLimits, kMaxJoints>& limits, double tick_s);

  /// A command that arrived this tick (decoded and in order). Checks it: accepted commands
  /// feed the watchdog and become the held command; returns the check's result.
  CommandCheck OnCommand(const robot::JointCommand& command, CommandMode mode);

  /// One robot tick, before the plant steps: counts the watchdog and writes the command the
  /// actuators get at joint state q [rad], qd [rad/s]. No allocation.
  void Apply(const JointVector& q, const JointVector& qd, robot::JointCommand* out);

  /// Back to the start: no command yet (damping until the first one), counters kept.
  void Restart();

  const RobotStatus& status() const { return status_; }
  /// The mode applied by the last Apply().
  CommandMode applied_mode() const { return applied_mode_; }
  /// Robot ticks since the last accepted command.
  std::int64_t ticks_since_command() const { return ticks_since_command_; }
  const RobotSafetyConfig& config() const { return config_; }

 private:
  RobotSafetyConfig config_;
  int num_joints_ = 0;
  std::array<JointSafetyLimits, kMaxJoints> limits_{};
  std::int64_t watchdog_ticks_ = 10;   // ticks without a command that trip the watchdog
  std::int64_t ticks_since_command_ = 0;
  bool have_command_ = false;          // a command was accepted since the start
  bool latched_ = false;               // watchdog damping, until a reset request
  bool rejected_this_tick_ = false;
  robot::JointCommand held_;           // the last accepted command
  CommandMode held_mode_ = CommandMode::kNormal;
  CommandMode applied_mode_ = CommandMode::kDamping;
  RobotStatus status_;
};

}  // namespace hector::hw

#include "hector/hw/robot_safety.h"

#include <algorithm>
#include <cmath>

#include "hector/common/error.h"

namespace hector::hw {
namespace {

bool Finite(const JointVector& v, int n) {
  for (int j = 0; j < n; ++j) {
    if (!std::isfinite(v(j))) return false;
  }
  return true;
}

// damping on joint j only: tau = -kd qd
void DampJoint(int j, double kd, robot::JointCommand* c) {
  c->tau_ff(j) = 0.0;
  c->q_des(j) = 0.0;
  c->qd_des(j) = 0.0;
  c->kp(j) = 0.0;
  c->kd(j) = kd;
}

}  // namespace

CommandCheck CheckCommand(const robot::JointCommand& c, int n,
                          const std::array<JointSafetyLimits, kMaxJoints>& limits,
                          const RobotSafetyConfig& config) {
  if (n < 0 || n > kMaxJoints) return CommandCheck::kBadJoints;
  if (!Finite(c.tau_ff, n) || !Finite(c.q_des, n) || !Finite(c.qd_des, n) || !Finite(c.kp, n) ||
      !Finite(c.kd, n)) {
    return CommandCheck::kNonFinite;
  }
  for (int j = 0; j < n; ++j) {
    if (c.kp(j) < 0.0 || c.kd(j) < 0.0 || c.kp(j) > config.max_kp || c.kd(j) > config.max_kd) {
      return CommandCheck::kBadGain;
    }
  }
  for (int j = 0; j < n; ++j) {
    if (std::abs(c.tau_ff(j)) > limits[j].tau_max * (1.0 + config.torque_tolerance)) {
      return CommandCheck::kTorqueLimit;
    }
  }
  for (int j = 0; j < n; ++j) {
    // a position target only matters with a position gain
    if (c.kp(j) > 0.0 && (c.q_des(j) < limits[j].q_min || c.q_des(j) > limits[j].q_max)) {
      return CommandCheck::kPositionLimit;
    }
  }
  return CommandCheck::kOk;
}

RobotSafety::RobotSafety(const RobotSafetyConfig& config, int num_joints,
                         const std::array<JointSafetyLimits, kMaxJoints>& limits, double tick_s)
    : config_(config), num_joints_(num_joints), limits_(limits) {
  HECTOR_DEMAND(num_joints >= 0 && num_joints <= kMaxJoints);
  HECTOR_DEMAND(tick_s > 0.0);
  watchdog_ticks_ = std::max<std::int64_t>(1, std::llround(config.watchdog_s / tick_s));
  Restart();
}

void RobotSafety::Restart() {
  ticks_since_command_ = 0;
  have_command_ = false;
  latched_ = false;
  rejected_this_tick_ = false;
  held_ = robot::JointCommand{};
  held_mode_ = CommandMode::kNormal;
  applied_mode_ = CommandMode::kDamping;
  status_.watchdog_tripped = false;
  status_.damping_active = true;
  status_.command_rejected = false;
  status_.limit_clamped = false;
}

CommandCheck RobotSafety::OnCommand(const robot::JointCommand& command, CommandMode mode) {
  // the values only matter in normal mode; the other modes carry no torque
  const CommandCheck check = mode == CommandMode::kNormal
                                 ? CheckCommand(command, num_joints_, limits_, config_)
                                 : CommandCheck::kOk;
  if (check != CommandCheck::kOk) {
    rejected_this_tick_ = true;
    ++status_.rejected_commands;
    return check;
  }
  ticks_since_command_ = -1;  // Apply() of this tick counts it back to 0
  have_command_ = true;
  if (mode == CommandMode::kResetRequest) {
    // the way back: leave the latch, passive until the next command
    latched_ = false;
    status_.watchdog_tripped = false;
    held_mode_ = CommandMode::kPassive;
    return check;
  }
  held_ = command;
  held_mode_ = mode;
  return check;
}

void RobotSafety::Apply(const JointVector& q, const JointVector& qd, robot::JointCommand* out) {
  // watchdog, in robot ticks
  ++ticks_since_command_;
  if (have_command_ && !latched_ && ticks_since_command_ >= watchdog_ticks_) {
    latched_ = true;
    status_.watchdog_tripped = true;
    ++status_.watchdog_trips;
  }
  status_.command_rejected = rejected_this_tick_;
  rejected_this_tick_ = false;

  // the mode: damping without a command or when latched, else the held command's
  CommandMode mode = held_mode_;
  if (!have_command_ || latched_) mode = CommandMode::kDamping;
  applied_mode_ = mode;
  status_.damping_active = mode == CommandMode::kDamping;
  *out = robot::JointCommand{};
  if (mode == CommandMode::kPassive) {
    status_.limit_clamped = false;
    return;
  }
  if (mode == CommandMode::kDamping) {
    for (int j = 0; j < num_joints_; ++j) out->kd(j) = config_.damping_kd;
    status_.limit_clamped = false;
    return;
  }

  // normal: the held command, with no torque pushing a joint further out of its range or
  // beyond its peak speed (estimated at this tick's state)
  *out = held_;
  bool clamped = false;
  for (int j = 0; j < num_joints_; ++j) {
    const JointSafetyLimits& l = limits_[j];
    const double tau = held_.tau_ff(j) + held_.kp(j) * (held_.q_des(j) - q(j)) +
                       held_.kd(j) * (held_.qd_des(j) - qd(j));
    const double q_hi = l.q_max + config_.range_margin, q_lo = l.q_min - config_.range_margin;
    const double qd_hi = l.qd_max * (1.0 + config_.speed_margin);
    const bool out_of_range = (q(j) > q_hi && tau > 0.0) || (q(j) < q_lo && tau < 0.0);
    const bool too_fast = (qd(j) > qd_hi && tau > 0.0) || (qd(j) < -qd_hi && tau < 0.0);
    if (out_of_range || too_fast) {
      DampJoint(j, config_.damping_kd, out);
      clamped = true;
    }
  }
  status_.limit_clamped = clamped;
  if (clamped) ++status_.clamped_commands;
}

}  // namespace hector::hw

#include "hector/control/joint_limits.h"

#include <algorithm>
#include <cmath>

#include "hector/common/error.h"

namespace hector::control {

JointLimiter::JointLimiter(const model::RobotModel& model, const LimitsConfig& config)
    : config_(config), num_joints_(model.num_joints()) {
  for (int j = 0; j < num_joints_; ++j) {
    const model::JointLimits& l = model::JointLimitsOf(model, j);
    HECTOR_DEMAND(l.q_min < l.q_max && l.tau_max > 0.0);
    q_min_[j] = l.q_min;
    q_max_[j] = l.q_max;
    qd_max_[j] = l.qd_max;
    tau_max_[j] = config_.torque_fraction * l.tau_max;
  }
}

bool JointLimiter::Clamp(JointVector* tau) const {
  bool clamped = false;
  for (int j = 0; j < num_joints_; ++j) {
    const double t = std::clamp((*tau)[j], -tau_max_[j], tau_max_[j]);
    if (t != (*tau)[j]) clamped = true;
    (*tau)[j] = t;
  }
  for (int j = num_joints_; j < kMaxJoints; ++j) (*tau)[j] = 0.0;
  return clamped;
}

void JointLimiter::Apply(const JointVector& q, const JointVector& qd, JointVector* tau,
                         LimitsReport* report) const {
  HECTOR_ASSERT(tau != nullptr);
  LimitsReport local;
  LimitsReport& r = report != nullptr ? *report : local;
  r.tau_requested = *tau;
  r.range_guard_active = false;
  r.velocity_guard_active = false;
  r.num_saturated = 0;
  r.max_torque_ratio = 0.0;
  r.saturated.fill(false);
  r.tau_limit.setZero();
  for (int j = 0; j < num_joints_; ++j) {
    double t = (*tau)[j];
    // NaN never reaches a motor
    if (!std::isfinite(t)) t = 0.0;
    // range guard: spring and damper inside the margin at either end
    if (config_.range_guard) {
      const double lo = q_min_[j] + config_.range_margin;
      const double hi = q_max_[j] - config_.range_margin;
      if (q[j] < lo) {
        t += config_.range_stiffness * (lo - q[j]) - config_.range_damping * std::min(qd[j], 0.0);
        r.range_guard_active = true;
      } else if (q[j] > hi) {
        t -= config_.range_stiffness * (q[j] - hi) + config_.range_damping * std::max(qd[j], 0.0);
        r.range_guard_active = true;
      }
    }
    // velocity guard: beyond the guard speed keep only torque that slows the joint
    if (config_.velocity_guard && qd_max_[j] > 0.0 &&
        std::abs(qd[j]) > config_.velocity_fraction * qd_max_[j] && t * qd[j] > 0.0) {
      t = 0.0;
      r.velocity_guard_active = true;
    }
    r.tau_pre_clamp[j] = t;
    r.tau_limit[j] = tau_max_[j];
    r.max_torque_ratio = std::max(r.max_torque_ratio, std::abs(t) / tau_max_[j]);
    // torque clamp, last and always
    const double clamped = std::clamp(t, -tau_max_[j], tau_max_[j]);
    r.saturated[j] = clamped != t;
    if (r.saturated[j]) ++r.num_saturated;
    (*tau)[j] = clamped;
  }
  for (int j = num_joints_; j < kMaxJoints; ++j) {
    (*tau)[j] = 0.0;
    r.tau_pre_clamp[j] = 0.0;
  }
}

}  // namespace hector::control

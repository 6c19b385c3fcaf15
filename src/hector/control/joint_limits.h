// Joint limits before the actuators (SPEC sections 3 and 7): a soft joint-range guard, a
// velocity guard and the peak-torque clamp, applied last and always. Reports what saturated
// and the torque before the clamp (for the "torques within limits" metric). No heap.
#pragma once

#include <array>

#include "hector/common/types.h"
#include "hector/common/visit.h"
#include "hector/model/robot_model.h"

namespace hector::control {

/// Limit options (config/gains.yaml, key "limits").
struct LimitsConfig {
  bool range_guard = true;        // soft spring near the joint range ends
  double range_margin = 0.05;     // rad, guarded zone inside each end of the range
  double range_stiffness = 100.0; // N m/rad, per rad of penetration into the margin
  double range_damping = 1.0;     // N m s/rad, on velocity towards the limit inside the margin
  bool velocity_guard = true;     // no torque that speeds a joint up beyond the guard speed
  double velocity_fraction = 0.95;  // guard speed as a fraction of the peak speed qd_max
  double torque_fraction = 1.0;   // clamp at this fraction of the peak torque tau_max

  template <typename Archive>
  void Visit(Archive* a) {
    a->Visit("range_guard", &range_guard, "soft spring near the joint range ends");
    a->Visit("range_margin", &range_margin, "width of the guarded zone at each end [rad]",
             Range{0, 0.5});
    a->Visit("range_stiffness", &range_stiffness, "guard spring [N m/rad]", Range{0, 1e4});
    a->Visit("range_damping", &range_damping, "guard damping [N m s/rad]", Range{0, 100});
    a->Visit("velocity_guard", &velocity_guard,
             "remove torque that accelerates a joint beyond the guard speed");
    a->Visit("velocity_fraction", &velocity_fraction, "guard speed / peak speed",
             Range{0.1, 1.0});
    a->Visit("torque_fraction", &torque_fraction, "torque clamp / peak torque",
             Range{0.0, 1.0});
  }
};

/// What the limits did in one tick (joint order of robot_interface.h).
struct LimitsReport {
  JointVector tau_requested = JointVector::Zero();  // N m, input of Apply()
  JointVector tau_pre_clamp = JointVector::Zero();  // N m, after the guards, before the clamp
  JointVector tau_limit = JointVector::Zero();      // N m, clamp value per joint
  std::array<bool, kMaxJoints> saturated{};         // clamp active on that joint
  int num_saturated = 0;                            // joints clamped this tick
  bool range_guard_active = false;                  // some joint inside its guarded zone
  bool velocity_guard_active = false;               // some torque removed by the velocity guard
  double max_torque_ratio = 0.0;                    // max |tau_pre_clamp| / tau_limit
  bool any_saturated() const { return num_saturated > 0; }
};

/// Applies the limits of a RobotModel. Construct at setup; Apply() does not allocate.
class JointLimiter {
 public:
  JointLimiter(const model::RobotModel& model, const LimitsConfig& config);

  /// Limits tau (first num_joints entries) in place for joint angles q [rad] and velocities
  /// qd [rad/s]: range guard (added spring/damper), velocity guard, then the torque clamp
  /// |tau| <= torque_fraction * tau_max, last. Fills report if not null.
  void Apply(const JointVector& q, const JointVector& qd, JointVector* tau,
             LimitsReport* report) const;

  /// Only the torque clamp (for callers that want no guards). Returns true if it clamped.
  bool Clamp(JointVector* tau) const;

  int num_joints() const { return num_joints_; }
  const LimitsConfig& config() const { return config_; }

 private:
  LimitsConfig config_;
  int num_joints_ = 0;
  JointVector q_min_ = JointVector::Zero();
  JointVector q_max_ = JointVector::Zero();
  JointVector qd_max_ = JointVector::Zero();
  JointVector tau_max_ = JointVector::Zero();
};

}  // namespace hector::control

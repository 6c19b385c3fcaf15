// Joint side <-> motor side of HECTOR's transmissions (issue 17 item 1; SPEC section 3, the
// paper's Table 2; numbers and the linkage derivation in docs/hw_protocol.md).
// The wire protocol carries joint-side values; a motor board works on the motor side.
//
//   every joint    one QDD actuator with a planetary gear  N = gear (9.1)
//   knee           the same actuator and a belt on top     n_k = N * knee_belt (9.1 x 1.55)
//   ankle          a motor on the thigh drives the foot through a parallelogram linkage of
//                  ratio L (1:1) across the knee, so the motor sets the foot's angle relative
//                  to the THIGH: theta_a = n_a (q_ankle + c q_knee), n_a = N * L, c = 1
//                  (ankle_knee_coupling; 0 models an ankle motor on the shank)
//
// As a linear map theta = G q (motor order = joint order, robot/robot_interface.h), with G
// block-diagonal per leg and diagonal elsewhere:
//   positions and velocities  theta = G q,          qd_m = G qd
//   torques (power-conserving: tau_m . qd_m = tau . qd)  tau_m = G^-T tau,  tau = G^T tau_m
//   PD gains  each motor's gain is the joint-space stiffness seen through G with the other
//             motors held: k_m,i = (G^-T K G^-1)_ii (exact for every joint but the knee/ankle
//             pair, whose full motor-space stiffness has the off-diagonal term
//             -c k_ankle / (n_k n_a) that a per-motor PD cannot apply)
// The diagonal gain map is invertible, so gains round-trip exactly.
#pragma once

#include "hector/common/types.h"
#include "hector/common/visit.h"
#include "hector/robot/robot_interface.h"

namespace hector::hw {

/// Transmission ratios (defaults: HECTOR, SPEC section 3).
struct TransmissionConfig {
  double gear = 9.1;                 // planetary gear of every actuator (motor turns per output)
  double knee_belt = 1.55;           // knee belt on top of the gear
  double ankle_linkage = 1.0;        // parallelogram ratio, motor output per foot-to-thigh turn
  double ankle_knee_coupling = 1.0;  // c in theta_a = n_a (q_ankle + c q_knee)

  template <typename Archive>
  void Visit(Archive* a) {
    a->Visit("gear", &gear, "planetary gear ratio of every actuator", Range{0.1, 1000});
    a->Visit("knee_belt", &knee_belt, "knee belt ratio on top of the gear", Range{0.1, 100});
    a->Visit("ankle_linkage", &ankle_linkage, "ankle linkage ratio", Range{0.1, 100});
    a->Visit("ankle_knee_coupling", &ankle_knee_coupling,
             "ankle motor angle per knee angle (1: motor on the thigh, 0: on the shank)",
             Range{-2, 2});
  }
};

/// The joint <-> motor mapping of all kMaxJoints slots (a biped uses the first 10; the
/// arm slots map with the gear alone). Vectors are in joint order on both sides: slot i of a
/// motor vector is the motor of joint i. No allocation.
class Transmission {
 public:
  explicit Transmission(const TransmissionConfig& config = {});

  /// theta = G q (rad at the motor rotor). Also velocities (rad/s).
  void JointToMotorPosition(const JointVector& q, JointVector* theta) const;
  /// q = G^-1 theta.
  void MotorToJointPosition(const JointVector& theta, JointVector* q) const;
  /// tau_m = G^-T tau (N m at the motor rotor).
  void JointToMotorTorque(const JointVector& tau, JointVector* tau_m) const;
  /// tau = G^T tau_m.
  void MotorToJointTorque(const JointVector& tau_m, JointVector* tau) const;
  /// Per-motor PD gain of joint-space gains (kp in N m/rad, kd in N m s/rad, same rule):
  /// k_m,i = (G^-T diag(k) G^-1)_ii.
  void JointToMotorGains(const JointVector& k, JointVector* k_m) const;
  /// The inverse of JointToMotorGains.
  void MotorToJointGains(const JointVector& k_m, JointVector* k) const;

  /// A whole joint-side command (tau_ff, q_des, qd_des, kp, kd) as a motor board takes it.
  void JointToMotor(const robot::JointCommand& joint, robot::JointCommand* motor) const;
  /// A motor-side command back to the joint side.
  void MotorToJoint(const robot::JointCommand& motor, robot::JointCommand* joint) const;
  /// Motor-side encoder and torque readings (rotor angle, velocity, torque) to the joint side.
  void MotorToJoint(const robot::JointReading& motor, robot::JointReading* joint) const;
  /// Joint-side readings to what the motor boards would report.
  void JointToMotor(const robot::JointReading& joint, robot::JointReading* motor) const;

  /// Overall ratio of joint i's own motor (d theta_i / d q_i): 9.1, 14.105 for the knee.
  double ratio(int joint) const { return ratio_[joint]; }
  const TransmissionConfig& config() const { return config_; }

 private:
  TransmissionConfig config_;
  JointVector ratio_;  // diagonal of G
  double coupling_;    // G(ankle, knee) = n_a c
};

}  // namespace hector::hw

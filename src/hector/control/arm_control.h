// Arm control (SPEC section 7): Cartesian PD of each hand to a position in the trunk frame B
// through the linear rows of the 6x3 hand Jacobian, plus gravity holding of the arm links
// (and of a held load at the hand), with a joint-space PD fallback:
//   tau = J_v,B^T F_B + sum_i J_Ci,B^T (m_i g e_z),
//   F_B = Kp (p_BE,des - p_BE) + Kd (v_BE,des - J_v,B qd),
// all in B (the hand relative to the trunk; the trunk's own motion is the legs' business).
// The fallback, tau = Kp_q (q_des - q) - Kd_q qd + gravity, is used on request or when the
// hand Jacobian is near singular (arm stretched). No heap after construction.
#pragma once

#include <array>

#include "hector/common/types.h"
#include "hector/common/visit.h"
#include "hector/model/kinematics.h"
#include "hector/model/robot_model.h"

namespace hector::control {

/// Arm gains (config/gains.yaml, key "arm").
struct ArmConfig {
  Vec3 kp = Vec3(500.0, 500.0, 500.0);  // N/m, hand position gain per B axis (stiff)
  Vec3 kd = Vec3(20.0, 20.0, 20.0);     // N s/m
  Vec3 joint_kp = Vec3(40.0, 40.0, 30.0);  // N m/rad, fallback per arm joint
  Vec3 joint_kd = Vec3(1.0, 1.0, 0.8);     // N m s/rad
  bool gravity_compensation = true;     // hold the arm links (and a held load) up
  double min_singular_value = 0.02;     // m/rad, below it the Cartesian PD falls back to joints
  double max_force = 80.0;              // N, Cartesian PD force clamp (before the J^T map)

  template <typename Archive>
  void Visit(Archive* a) {
    a->Visit("kp", &kp, "hand position gain per B axis [N/m]", Range{0, 1e5});
    a->Visit("kd", &kd, "hand velocity gain per B axis [N s/m]", Range{0, 1e4});
    a->Visit("joint_kp", &joint_kp, "joint fallback stiffness [N m/rad]", Range{0, 1e4});
    a->Visit("joint_kd", &joint_kd, "joint fallback damping [N m s/rad]", Range{0, 1e3});
    a->Visit("gravity_compensation", &gravity_compensation, "hold the arm links up");
    a->Visit("min_singular_value", &min_singular_value,
             "smallest hand Jacobian singular value before the joint fallback [m/rad]",
             Range{0, 1});
    a->Visit("max_force", &max_force, "Cartesian PD force clamp [N]", Range{0, 1e4});
  }
};

/// Which law an arm uses.
enum class ArmMode { kCartesian, kJoint };

/// One tick of arm targets and measurements, per arm (kLeft / kRight).
struct ArmInput {
  Mat3 R_WB = Mat3::Identity();  // trunk orientation (gravity direction in B)
  std::array<ArmMode, kNumArms> mode{ArmMode::kCartesian, ArmMode::kCartesian};
  std::array<Vec3, kNumArms> q{Vec3::Zero(), Vec3::Zero()};       // rad
  std::array<Vec3, kNumArms> qd{Vec3::Zero(), Vec3::Zero()};      // rad/s
  std::array<Vec3, kNumArms> p_BE_des{Vec3::Zero(), Vec3::Zero()};  // m, hand target in B
  std::array<Vec3, kNumArms> v_BE_des{Vec3::Zero(), Vec3::Zero()};  // m/s, in B
  std::array<Vec3, kNumArms> q_des{Vec3::Zero(), Vec3::Zero()};     // rad, joint fallback
  std::array<double, kNumArms> load_mass{0.0, 0.0};  // kg held at each hand (payload share)
};

/// Results per arm.
struct ArmOutput {
  std::array<Vec3, kNumArms> tau{Vec3::Zero(), Vec3::Zero()};   // N m
  std::array<Vec3, kNumArms> p_BE{Vec3::Zero(), Vec3::Zero()};  // m, hand in B
  std::array<Vec3, kNumArms> F_B{Vec3::Zero(), Vec3::Zero()};   // N, Cartesian PD force
  std::array<bool, kNumArms> used_joint_fallback{false, false};
};

/// Arm controller for a humanoid RobotModel (has_arms).
class ArmController {
 public:
  ArmController(const model::RobotModel& model, const ArmConfig& config);

  /// Torques of both arms. No heap.
  void Compute(const ArmInput& input, ArmOutput* output);

  /// Hand position in B at joint angles q of arm `arm` (e.g. the nominal hand targets).
  Vec3 HandPosition(int arm, const Vec3& q) const;

  /// Fraction of the full arm length (upper arm plus forearm) a target may ask for: a target
  /// beyond it is pulled back onto that sphere (the arm stays off the stretched singularity).
  static constexpr double kReachFraction = 0.97;
  /// Centre of arm `arm`'s reach sphere in B: the shoulder yaw joint's origin [m].
  Vec3 ShoulderPosition(int arm) const { return shoulder_B_[arm]; }
  /// Radius [m] of the reach sphere about ShoulderPosition: sqrt(d^2 + (kReachFraction l)^2),
  /// d the shoulder's lateral offset to the pitch joints' plane, l = upper arm + forearm (a
  /// yaw-pitch-pitch arm: its pitch plane sits d off the yaw axis).
  double max_reach(int arm) const { return max_reach_[arm]; }
  /// Moves *p_BE [m, B] onto the reach sphere of arm `arm` when it lies outside; true if it
  /// did.
  bool ClampToReach(int arm, Vec3* p_BE) const;
  const ArmConfig& config() const { return config_; }

 private:
  const model::RobotModel* model_;
  ArmConfig config_;
  model::ArmKinematics kin_;
  std::array<Vec3, kNumArms> shoulder_B_{Vec3::Zero(), Vec3::Zero()};
  std::array<double, kNumArms> max_reach_{0.0, 0.0};
};

}  // namespace hector::control

// Leg motion from foot motion, and the legs' momentum (issue #12: what the SRBD misses).
//
// The SRBD of the MPC (SPEC section 4) is one rigid body. On HECTOR the legs below the hip
// yaw joints carry about half the mass (4.1 of 16 kg each, motors included), and while
// turning they do not rotate with the trunk: a stance leg stays with its foot on the ground,
// a swing leg swings ahead to the next touchdown yaw. Their angular momentum about the
// robot's CoM is therefore computed here from the legs' own motion, so that the MPC can take
// the rate of change of it as a known moment (control/leg_momentum_plan.h).
//
// - SolveLegIk: joint angles of a leg that put its foot frame F (sole, at the ankle
//   projection) at a position and a flat orientation of given yaw relative to the trunk B.
//   A 5-DoF leg sets 5 task coordinates: foot position (3), foot pitch (flat) and foot yaw;
//   the foot roll follows (swing_leg.h explains why). Damped Gauss-Newton from a start guess
//   on the model's own forward kinematics (kinematics.h), joint limits enforced.
// - LegJointRates: the joint rates that produce a foot velocity relative to the trunk (the
//   same 5 task rows).
// - ComputeLegMomentum: linear and angular momentum of the leg's links (hip yaw link to foot,
//   with their motor housings) about a point, from the joint angles and rates and the trunk's
//   pose and velocity.
// Fixed-size Eigen types only: no heap.
#pragma once

#include "hector/common/types.h"
#include "hector/model/kinematics.h"
#include "hector/model/robot_model.h"

namespace hector::model {

/// Settings of SolveLegIk.
struct LegIkOptions {
  int max_iterations = 20;
  double tolerance = 1e-7;   // m and rad, largest task error at convergence
  double damping = 1e-6;     // Levenberg-Marquardt damping of the 5x5 normal equations
};

/// Result of SolveLegIk.
struct LegIkResult {
  Vec5 q = Vec5::Zero();     // rad, joint angles (within the joint limits)
  double error = 0.0;        // largest task error left (m / rad)
  int iterations = 0;
  bool converged = false;    // error <= tolerance
};

/// Joint angles of leg `leg` placing its foot frame at p_BF_des (m, in B) with orientation
/// R_BF_des as far as 5 joints can: position (3) and the foot-frame y and z components of
/// the orientation error log(R_BF^T R_BF_des) (foot pitch and yaw; the roll follows),
/// starting from q_start (rad). The joint limits of the model are enforced; an unreachable
/// target gives the closest reachable pose with converged = false. No heap.
LegIkResult SolveLegIk(const RobotModel& model, int leg, const Vec3& p_BF_des,
                       const Mat3& R_BF_des, const Vec5& q_start,
                       const LegIkOptions& options = {});

/// Joint rates (rad/s) of leg `leg` at q (rad) that give its foot frame the linear velocity
/// v_BF (m/s) and the pitch and yaw components (foot frame) of the angular velocity w_BF
/// (rad/s), both relative to the trunk and expressed in B (the 5 task rows of SolveLegIk).
Vec5 LegJointRates(const RobotModel& model, int leg, const Vec5& q, const Vec3& v_BF,
                   const Vec3& w_BF);

/// Joint-space inertia matrix (5 x 5, kg m^2) of leg `leg` at q with the trunk held fixed:
/// M = sum_i m_i J_v,i^T J_v,i + J_w,i^T I_i J_w,i over the leg's links (J of each link's CoM
/// and rotation relative to B). Rotor armature is not included (the plant adds it).
Eigen::Matrix<double, 5, 5> LegMassMatrix(const RobotModel& model, int leg, const Vec5& q);

/// Joint accelerations (rad/s^2) of leg `leg` at q for a foot acceleration a_BF (m/s^2) and
/// the foot-frame pitch and yaw components of the angular acceleration dw_BF (rad/s^2),
/// relative to the trunk, in B, neglecting the velocity product terms (J-dot q-dot).
Vec5 LegJointAccelerations(const RobotModel& model, int leg, const Vec5& q, const Vec3& a_BF,
                           const Vec3& dw_BF);

/// Pose and velocity of the trunk frame B in W.
struct TrunkMotion {
  Vec3 p_WB = Vec3::Zero();     // m
  Mat3 R_WB = Mat3::Identity();
  Vec3 v_WB = Vec3::Zero();     // m/s, trunk origin velocity in W
  Vec3 w_W = Vec3::Zero();      // rad/s, trunk angular velocity in W
};

/// Momentum of one leg's links (every link of the leg chain with its welded housings).
struct LegMomentum {
  double mass = 0.0;            // kg
  Vec3 p_WC = Vec3::Zero();     // m, the leg's CoM in W
  Vec3 linear_W = Vec3::Zero(); // kg m/s, sum m_i v_i
  Vec3 angular_W = Vec3::Zero();  // kg m^2/s, about the given point p_WO, moving with v_WO:
                                  // sum (p_i - p_WO) x m_i (v_i - v_WO) + R_i I_i R_i^T w_i
};

/// Momentum of leg `leg` at joint angles q and rates qd, for the trunk motion `trunk`, about
/// the point p_WO moving with velocity v_WO (for the centroidal momentum: the robot's CoM
/// and its velocity). No heap.
LegMomentum ComputeLegMomentum(const RobotModel& model, int leg, const Vec5& q, const Vec5& qd,
                               const TrunkMotion& trunk, const Vec3& p_WO, const Vec3& v_WO);

}  // namespace hector::model

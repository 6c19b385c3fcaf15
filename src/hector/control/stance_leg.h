// Stance leg torques (SPEC section 7, STYLE.md section 3):
//   tau = -J_W^T [F_W; M_W]  (+ gravity holding of the leg's own links)  - d qd
// J_W is the 6x5 contact-point Jacobian (rows [v; omega], joint columns, world frame, from
// model::ComputeLegKinematics with the trunk pose) and [F_W; M_W] the MPC's wrench in W: the
// ground's force and moment ON the robot at the foot contact point. The leg pushes the ground
// with the opposite wrench, hence the minus. No heap.
//
// Gravity holding (on by default): in static equilibrium the joint rows of the dynamics give
// tau = -J^T f + sum_i J_Ci^T (m_i g e_z), so with it the measured contact wrench equals the
// commanded one; without it each foot also carries the share of its own leg links' weight
// that the MPC, whose mass is the whole robot's, has already counted.
#pragma once

#include <Eigen/Core>

#include "hector/common/types.h"
#include "hector/common/visit.h"
#include "hector/model/kinematics.h"
#include "hector/model/robot_model.h"

namespace hector::control {

/// Stance leg options (config/gains.yaml, key "stance").
struct StanceConfig {
  double joint_damping = 0.0;         // N m s/rad, d in -d qd (small; 0 = off)
  bool gravity_compensation = true;   // add the leg links' gravity-holding torques

  template <typename Archive>
  void Visit(Archive* a) {
    a->Visit("joint_damping", &joint_damping, "stance joint damping [N m s/rad]", Range{0, 20});
    a->Visit("gravity_compensation", &gravity_compensation,
             "hold the leg's own links against gravity");
  }
};

/// [F; M] of leg `leg` (kLeft / kRight) out of the MPC input u = [F1; F2; M1; M2] (W).
Vec6 LegWrenchOf(const Eigen::Matrix<double, 12, 1>& u, int leg);

/// tau = -J_W^T wrench_W [N m], J_W 6x5 and wrench_W = [F; M] both in W.
Vec5 StanceTorqueFromWrench(const LegJacobian& J_W, const Vec6& wrench_W);

/// Full stance torque of leg `leg`: -J_W^T wrench_W, plus the gravity holding of the leg's
/// links (config.gravity_compensation; kin must hold the B-frame results at the same q and R_WB
/// the trunk orientation), minus config.joint_damping * qd.
Vec5 StanceLegTorque(const StanceConfig& config, const model::RobotModel& model, int leg,
                     const model::LegKinematics& kin, const Mat3& R_WB, const Vec6& wrench_W,
                     const Vec5& qd);

}  // namespace hector::control

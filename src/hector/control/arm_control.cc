#include "hector/control/arm_control.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "hector/common/error.h"
#include "hector/control/chain_gravity.h"

namespace hector::control {

ArmController::ArmController(const model::RobotModel& model, const ArmConfig& config)
    : model_(&model), config_(config) {
  HECTOR_DEMAND(model.has_arms);
  for (int arm = 0; arm < kNumArms; ++arm) {
    const model::ArmChain& chain = model.arms[arm];
    shoulder_B_[arm] = chain.links[0].p_PL;
    const double lateral = chain.links[1].p_PL.norm();
    const double length = chain.links[2].p_PL.norm() + chain.p_LE.norm();
    max_reach_[arm] = std::hypot(lateral, kReachFraction * length);
  }
}

bool ArmController::ClampToReach(int arm, Vec3* p_BE) const {
  const Vec3 r = *p_BE - shoulder_B_[arm];
  const double n = r.norm();
  if (n <= max_reach_[arm]) return false;
  *p_BE = shoulder_B_[arm] + (max_reach_[arm] / n) * r;
  return true;
}

Vec3 ArmController::HandPosition(int arm, const Vec3& q) const {
  model::ArmKinematics kin;
  model::ComputeArmKinematics(*model_, arm, q, &kin);
  return kin.p_BE;
}

void ArmController::Compute(const ArmInput& in, ArmOutput* out) {
  HECTOR_ASSERT(out != nullptr);
  for (int arm = 0; arm < kNumArms; ++arm) {
    model::ComputeArmKinematics(*model_, arm, in.q[arm], &kin_);
    out->p_BE[arm] = kin_.p_BE;
    const Mat3 J_v = kin_.J_B.topRows<3>();
    Vec3 tau = Vec3::Zero();
    bool joint_mode = in.mode[arm] == ArmMode::kJoint;
    if (!joint_mode) {
      // near a singularity the Cartesian PD would ask for large joint torques
      // smallest singular value of J_v = sqrt of the smallest eigenvalue of J_v^T J_v
      Eigen::SelfAdjointEigenSolver<Mat3> eig;
      eig.computeDirect(J_v.transpose() * J_v, Eigen::EigenvaluesOnly);
      const double sigma_min = std::sqrt(std::max(eig.eigenvalues()(0), 0.0));
      joint_mode = sigma_min < config_.min_singular_value;
    }
    out->used_joint_fallback[arm] = joint_mode;
    if (joint_mode) {
      // joint-space PD to q_des
      tau = config_.joint_kp.cwiseProduct(in.q_des[arm] - in.q[arm]) -
            config_.joint_kd.cwiseProduct(in.qd[arm]);
      out->F_B[arm].setZero();
    } else {
      // Cartesian PD of the hand in B, force mapped through J_v^T (no minus)
      const Vec3 v_BE = J_v * in.qd[arm];
      Vec3 F_B = config_.kp.cwiseProduct(in.p_BE_des[arm] - kin_.p_BE) +
                 config_.kd.cwiseProduct(in.v_BE_des[arm] - v_BE);
      const double norm = F_B.norm();
      if (norm > config_.max_force) F_B *= config_.max_force / norm;
      out->F_B[arm] = F_B;
      tau.noalias() = J_v.transpose() * F_B;
    }
    // gravity holding of the arm links and the load at the hand
    if (config_.gravity_compensation) {
      tau += ChainGravityTorque(model_->arms[arm], kin_, in.R_WB, in.load_mass[arm]);
    }
    out->tau[arm] = tau;
  }
}

}  // namespace hector::control

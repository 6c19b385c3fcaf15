#include "hector/control/stance_leg.h"

#include "hector/common/error.h"
#include "hector/control/chain_gravity.h"

namespace hector::control {

Vec6 LegWrenchOf(const Eigen::Matrix<double, 12, 1>& u, int leg) {
  HECTOR_ASSERT(leg == kLeft || leg == kRight);
  Vec6 w;
  w.head<3>() = u.segment<3>(3 * leg);      // F_leg
  w.tail<3>() = u.segment<3>(6 + 3 * leg);  // M_leg
  return w;
}

Vec5 StanceTorqueFromWrench(const LegJacobian& J_W, const Vec6& wrench_W) {
  // SPEC section 7: the leg pushes the ground with -wrench (J and wrench both in W)
  Vec5 tau;
  tau.noalias() = -J_W.transpose() * wrench_W;
  return tau;
}

Vec5 StanceLegTorque(const StanceConfig& config, const model::RobotModel& model, int leg,
                     const model::LegKinematics& kin, const Mat3& R_WB, const Vec6& wrench_W,
                     const Vec5& qd) {
  Vec5 tau = StanceTorqueFromWrench(kin.J_W, wrench_W);
  // the leg's own weight, which the MPC's whole-robot mass already counts
  if (config.gravity_compensation) tau += ChainGravityTorque(model.legs[leg], kin, R_WB);
  // small joint damping
  tau -= config.joint_damping * qd;
  return tau;
}

}  // namespace hector::control

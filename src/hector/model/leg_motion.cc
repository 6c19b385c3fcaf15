#include "hector/model/leg_motion.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include "hector/common/error.h"

namespace hector::model {
namespace {

using Mat5 = Eigen::Matrix<double, 5, 5>;

// the 5 task rows at the current kinematics: foot velocity (3, in B) and the foot-frame
// pitch and yaw rates, as functions of the joint rates
Mat5 TaskJacobian(const LegKinematics& kin) {
  Mat5 J;
  J.topRows<3>() = kin.J_B.topRows<3>();
  const Eigen::Matrix<double, 3, kLegJoints> Jw_F = kin.R_BE.transpose() * kin.J_B.bottomRows<3>();
  J.bottomRows<2>() = Jw_F.bottomRows<2>();
  return J;
}

// rotation vector of R (axis * angle), in the frame R is expressed in
Vec3 RotationVector(const Mat3& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

}  // namespace

LegIkResult SolveLegIk(const RobotModel& model, int leg, const Vec3& p_BF_des,
                       const Mat3& R_BF_des, const Vec5& q_start, const LegIkOptions& options) {
  HECTOR_ASSERT(leg == kLeft || leg == kRight);
  const LegChain& chain = model.legs[leg];
  LegIkResult out;
  out.q = q_start;
  for (int j = 0; j < kLegJoints; ++j) {
    out.q(j) = std::clamp(out.q(j), chain.links[j].limits.q_min, chain.links[j].limits.q_max);
  }
  LegKinematics kin;
  for (int it = 0; it <= options.max_iterations; ++it) {
    ComputeLegKinematics(model, leg, out.q, &kin);
    // task error: position in B, orientation error in the foot frame (pitch and yaw rows)
    Vec5 e;
    e.head<3>() = p_BF_des - kin.p_BE;
    const Vec3 e_R_F = RotationVector(kin.R_BE.transpose() * R_BF_des);
    e.tail<2>() = e_R_F.tail<2>();
    out.error = e.cwiseAbs().maxCoeff();
    out.iterations = it;
    if (out.error <= options.tolerance) {
      out.converged = true;
      return out;
    }
    if (it == options.max_iterations) break;
    // damped Gauss-Newton step on the 5x5 task Jacobian, clamped to the joint limits
    const Mat5 J = TaskJacobian(kin);
    const Mat5 N = J.transpose() * J + options.damping * Mat5::Identity();
    const Vec5 dq = N.partialPivLu().solve(J.transpose() * e);
    out.q += dq;
    for (int j = 0; j < kLegJoints; ++j) {
      out.q(j) = std::clamp(out.q(j), chain.links[j].limits.q_min, chain.links[j].limits.q_max);
    }
  }
  return out;
}

Vec5 LegJointRates(const RobotModel& model, int leg, const Vec5& q, const Vec3& v_BF,
                   const Vec3& w_BF) {
  LegKinematics kin;
  ComputeLegKinematics(model, leg, q, &kin);
  const Mat5 J = TaskJacobian(kin);
  Vec5 task;
  task.head<3>() = v_BF;
  task.tail<2>() = (kin.R_BE.transpose() * w_BF).tail<2>();
  return J.partialPivLu().solve(task);
}

Eigen::Matrix<double, 5, 5> LegMassMatrix(const RobotModel& model, int leg, const Vec5& q) {
  HECTOR_ASSERT(leg == kLeft || leg == kRight);
  const LegChain& chain = model.legs[leg];
  LegKinematics kin;
  ComputeLegKinematics(model, leg, q, &kin);
  std::array<Vec3, kLegJoints> axis_B;
  for (int j = 0; j < kLegJoints; ++j) axis_B[j] = kin.R_BL[j] * chain.links[j].axis_L;
  Mat5 M = Mat5::Zero();
  for (int i = 0; i < kLegJoints; ++i) {
    const LinkInertia& link = chain.links[i].inertia;
    const Vec3 p_BCi = kin.p_BL[i] + kin.R_BL[i] * link.p_LC;
    // Jacobians of link i's CoM velocity and angular velocity (joints 0..i move it)
    Eigen::Matrix<double, 3, kLegJoints> Jv = Eigen::Matrix<double, 3, kLegJoints>::Zero();
    Eigen::Matrix<double, 3, kLegJoints> Jw = Eigen::Matrix<double, 3, kLegJoints>::Zero();
    for (int j = 0; j <= i; ++j) {
      Jv.col(j) = axis_B[j].cross(p_BCi - kin.p_BL[j]);
      Jw.col(j) = axis_B[j];
    }
    const Mat3 I_B = kin.R_BL[i] * link.inertia_C * kin.R_BL[i].transpose();
    M.noalias() += link.mass * Jv.transpose() * Jv;
    M.noalias() += Jw.transpose() * I_B * Jw;
  }
  return M;
}

Vec5 LegJointAccelerations(const RobotModel& model, int leg, const Vec5& q, const Vec3& a_BF,
                           const Vec3& dw_BF) {
  // the same task rows as the joint rates (the velocity products are left out)
  return LegJointRates(model, leg, q, a_BF, dw_BF);
}

LegMomentum ComputeLegMomentum(const RobotModel& model, int leg, const Vec5& q, const Vec5& qd,
                               const TrunkMotion& trunk, const Vec3& p_WO, const Vec3& v_WO) {
  HECTOR_ASSERT(leg == kLeft || leg == kRight);
  const LegChain& chain = model.legs[leg];
  LegKinematics kin;
  ComputeLegKinematics(model, leg, q, &kin);
  // joint axes in B (the chain walk of kinematics.cc: the axis before the joint's rotation
  // equals the axis after it, since a rotation keeps its own axis)
  std::array<Vec3, kLegJoints> axis_B;
  for (int j = 0; j < kLegJoints; ++j) axis_B[j] = kin.R_BL[j] * chain.links[j].axis_L;
  LegMomentum out;
  Vec3 mass_moment = Vec3::Zero();
  Vec3 w_rel_B = Vec3::Zero();  // link angular velocity relative to the trunk, in B
  for (int i = 0; i < kLegJoints; ++i) {
    const LinkInertia& link = chain.links[i].inertia;
    w_rel_B += axis_B[i] * qd(i);
    const Vec3 p_BCi = kin.p_BL[i] + kin.R_BL[i] * link.p_LC;
    // link CoM velocity relative to the trunk: joints 0..i, v = sum a_j x (p - p_j) qd_j
    Vec3 v_rel_B = Vec3::Zero();
    for (int j = 0; j <= i; ++j) v_rel_B += axis_B[j].cross(p_BCi - kin.p_BL[j]) * qd(j);
    // world frame
    const Vec3 r_W = trunk.R_WB * p_BCi;
    const Vec3 p_W = trunk.p_WB + r_W;
    const Vec3 v_W = trunk.v_WB + trunk.w_W.cross(r_W) + trunk.R_WB * v_rel_B;
    const Vec3 w_W = trunk.w_W + trunk.R_WB * w_rel_B;
    const Mat3 R_WL = trunk.R_WB * kin.R_BL[i];
    out.mass += link.mass;
    mass_moment += link.mass * p_W;
    out.linear_W += link.mass * v_W;
    out.angular_W += (p_W - p_WO).cross(link.mass * (v_W - v_WO)) +
                     R_WL * (link.inertia_C * (R_WL.transpose() * w_W));
  }
  out.p_WC = out.mass > 0.0 ? Vec3(mass_moment / out.mass) : trunk.p_WB;
  return out;
}

}  // namespace hector::model

#include "hector/model/kinematics.h"

#include <Eigen/Geometry>

#include "hector/common/error.h"

namespace hector::model {
namespace {

// rotation by `angle` about the unit axis `axis` (Rodrigues)
Mat3 AxisRotation(const Vec3& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis).toRotationMatrix();
}

}  // namespace

template <int N>
void ComputeChainKinematics(const Chain<N>& chain, const Eigen::Matrix<double, N, 1>& q,
                            ChainKinematics<N>* data) {
  HECTOR_ASSERT(data != nullptr);
  // walk the chain from B: each joint frame at its fixed offset, then its rotation
  Vec3 p_BL = Vec3::Zero();
  Mat3 R_BL = Mat3::Identity();
  std::array<Vec3, N> axis_B;
  for (int j = 0; j < N; ++j) {
    const ChainLink& link = chain.links[j];
    p_BL += R_BL * link.p_PL;
    R_BL = R_BL * link.R_PL;
    axis_B[j] = R_BL * link.axis_L;
    R_BL = R_BL * AxisRotation(link.axis_L, q(j));
    data->p_BL[j] = p_BL;
    data->R_BL[j] = R_BL;
  }
  data->p_BE = p_BL + R_BL * chain.p_LE;
  data->R_BE = R_BL * chain.R_LE;
  // revolute joint j: v = a_j x (p_BE - p_BLj), w = a_j
  for (int j = 0; j < N; ++j) {
    data->J_B.template block<3, 1>(0, j) = axis_B[j].cross(data->p_BE - data->p_BL[j]);
    data->J_B.template block<3, 1>(3, j) = axis_B[j];
  }
}

template <int N>
void ExpressChainInWorld(const Vec3& p_WB, const Mat3& R_WB, ChainKinematics<N>* data) {
  data->p_WE = p_WB + R_WB * data->p_BE;
  data->R_WE = R_WB * data->R_BE;
  data->J_W.template topRows<3>().noalias() = R_WB * data->J_B.template topRows<3>();
  data->J_W.template bottomRows<3>().noalias() = R_WB * data->J_B.template bottomRows<3>();
}

template void ComputeChainKinematics<kLegJoints>(const LegChain&, const Vec5&, LegKinematics*);
template void ComputeChainKinematics<kArmJoints>(const ArmChain&, const Vec3&, ArmKinematics*);
template void ExpressChainInWorld<kLegJoints>(const Vec3&, const Mat3&, LegKinematics*);
template void ExpressChainInWorld<kArmJoints>(const Vec3&, const Mat3&, ArmKinematics*);

void ComputeLegKinematics(const RobotModel& model, int leg, const Vec5& q, LegKinematics* data) {
  HECTOR_ASSERT(leg == kLeft || leg == kRight);
  ComputeChainKinematics(model.legs[leg], q, data);
}

void ComputeLegKinematics(const RobotModel& model, int leg, const Vec5& q, const Vec3& p_WB,
                          const Mat3& R_WB, LegKinematics* data) {
  ComputeLegKinematics(model, leg, q, data);
  ExpressChainInWorld(p_WB, R_WB, data);
}

void ComputeArmKinematics(const RobotModel& model, int arm, const Vec3& q, ArmKinematics* data) {
  HECTOR_ASSERT(model.has_arms);
  HECTOR_ASSERT(arm == kLeft || arm == kRight);
  ComputeChainKinematics(model.arms[arm], q, data);
}

void ComputeArmKinematics(const RobotModel& model, int arm, const Vec3& q, const Vec3& p_WB,
                          const Mat3& R_WB, ArmKinematics* data) {
  ComputeArmKinematics(model, arm, q, data);
  ExpressChainInWorld(p_WB, R_WB, data);
}

}  // namespace hector::model

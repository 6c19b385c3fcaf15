#include "hector/model/robot_model.h"

#include <cmath>

#include "hector/common/error.h"
#include "hector/model/kinematics.h"
#include "hector/model/srbd_params.h"

namespace hector::model {
namespace {

bool IsRotation(const Mat3& R) {
  return (R.transpose() * R - Mat3::Identity()).norm() < 1e-9 && std::abs(R.determinant() - 1.0) < 1e-9;
}

void CheckInertia(const LinkInertia& link) {
  HECTOR_DEMAND(link.mass > 0.0);
  HECTOR_DEMAND((link.inertia_C - link.inertia_C.transpose()).norm() < 1e-12);
}

template <int N>
void CheckChain(const Chain<N>& chain) {
  for (const ChainLink& link : chain.links) {
    HECTOR_DEMAND(std::abs(link.axis_L.norm() - 1.0) < 1e-9);
    HECTOR_DEMAND(IsRotation(link.R_PL));
    HECTOR_DEMAND(link.limits.q_min < link.limits.q_max);
    HECTOR_DEMAND(link.limits.tau_max > 0.0 && link.limits.qd_max > 0.0);
    CheckInertia(link.inertia);
  }
  HECTOR_DEMAND(IsRotation(chain.R_LE));
}

}  // namespace

const ChainLink& JointOf(const RobotModel& model, int index) {
  HECTOR_DEMAND(index >= 0 && index < model.num_joints());
  if (index < kLegJointsTotal) {
    return model.legs[index / kLegJoints].links[index % kLegJoints];
  }
  const int a = index - kLegJointsTotal;
  return model.arms[a / kArmJoints].links[a % kArmJoints];
}

const JointLimits& JointLimitsOf(const RobotModel& model, int index) {
  return JointOf(model, index).limits;
}

void FinalizeRobotModel(RobotModel* model) {
  HECTOR_DEMAND(model != nullptr);
  CheckInertia(model->trunk);
  for (const LegChain& leg : model->legs) CheckChain(leg);
  if (model->has_arms) {
    for (const ArmChain& arm : model->arms) CheckChain(arm);
  }
  HECTOR_DEMAND(model->toe_length > 0.0 && model->heel_length > 0.0);

  // whole-robot mass properties at the nominal stance
  const MassProperties whole = ComputeMassProperties(*model, model->q_nominal);
  model->total_mass = whole.mass;
  model->p_BC_nominal = whole.p_BC;
  model->composite_inertia_B = whole.inertia_B;

  // heights above the soles with the trunk level: the soles are at the lower foot point
  double sole_z = 0.0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    LegKinematics kin;
    ComputeLegKinematics(*model, leg, LegJointsOf(model->q_nominal, leg), &kin);
    sole_z += 0.5 * kin.p_BE.z();
  }
  model->nominal_trunk_height = -sole_z;
  model->nominal_com_height = whole.p_BC.z() - sole_z;
}

}  // namespace hector::model

#include "hector/model/srbd_params.h"

#include "hector/common/error.h"
#include "hector/model/kinematics.h"

namespace hector::model {
namespace {

// one link's mass, CoM in B and rotational inertia about its own CoM in B
struct LinkInB {
  double mass;
  Vec3 p_BC;
  Mat3 inertia_B;
};

LinkInB PlaceLink(const LinkInertia& link, const Vec3& p_BL, const Mat3& R_BL) {
  return {link.mass, p_BL + R_BL * link.p_LC, R_BL * link.inertia_C * R_BL.transpose()};
}

template <int N>
bool InSrbd(int joint_index);
template <>
bool InSrbd<kLegJoints>(int j) {
  return j == kHipYaw || j == kHipRoll || j == kThigh;
}
template <>
bool InSrbd<kArmJoints>(int j) {
  return j == kShoulderYaw;
}

// visits the links of the chosen set with their pose in B
template <typename Visitor>
void VisitLinks(const RobotModel& model, const JointVector& q, LinkSet set, Visitor&& visit) {
  visit(PlaceLink(model.trunk, Vec3::Zero(), Mat3::Identity()));
  for (int leg = 0; leg < kNumLegs && set != LinkSet::kUpperBody; ++leg) {
    LegKinematics kin;
    ComputeLegKinematics(model, leg, LegJointsOf(q, leg), &kin);
    for (int j = 0; j < kLegJoints; ++j) {
      if (set == LinkSet::kSrbdOnly && !InSrbd<kLegJoints>(j)) continue;
      visit(PlaceLink(model.legs[leg].links[j].inertia, kin.p_BL[j], kin.R_BL[j]));
    }
  }
  if (!model.has_arms) return;
  for (int arm = 0; arm < kNumArms; ++arm) {
    ArmKinematics kin;
    ComputeArmKinematics(model, arm, ArmJointsOf(q, arm), &kin);
    for (int j = 0; j < kArmJoints; ++j) {
      if (set == LinkSet::kSrbdOnly && !InSrbd<kArmJoints>(j)) continue;
      visit(PlaceLink(model.arms[arm].links[j].inertia, kin.p_BL[j], kin.R_BL[j]));
    }
  }
}

}  // namespace

Mat3 PointMassInertia(double mass, const Vec3& r) {
  return mass * (r.squaredNorm() * Mat3::Identity() - r * r.transpose());
}

Mat3 InertiaAbout(const MassProperties& mp, const Vec3& p_BO) {
  return mp.inertia_B + PointMassInertia(mp.mass, mp.p_BC - p_BO);
}

MassProperties ComputeMassProperties(const RobotModel& model, const JointVector& q,
                                     LinkSet links) {
  // first pass: total mass and CoM
  MassProperties out;
  Vec3 moment = Vec3::Zero();
  VisitLinks(model, q, links, [&](const LinkInB& l) {
    out.mass += l.mass;
    moment += l.mass * l.p_BC;
  });
  HECTOR_DEMAND(out.mass > 0.0);
  out.p_BC = moment / out.mass;
  // second pass: own inertias plus parallel-axis terms about the common CoM
  VisitLinks(model, q, links, [&](const LinkInB& l) {
    out.inertia_B += l.inertia_B + PointMassInertia(l.mass, l.p_BC - out.p_BC);
  });
  return out;
}

SrbdParameters ComputeSrbdParameters(const RobotModel& model) {
  SrbdParameters out;
  const MassProperties whole = ComputeMassProperties(model, model.q_nominal);
  out.mass = whole.mass;
  out.p_BC = whole.p_BC;
  out.inertia_B = whole.inertia_B;
  out.srbd_only = ComputeMassProperties(model, model.q_nominal, LinkSet::kSrbdOnly);
  out.upper_body = ComputeMassProperties(model, model.q_nominal, LinkSet::kUpperBody);
  return out;
}

}  // namespace hector::model

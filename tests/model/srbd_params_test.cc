// SRBD parameters and composite inertia of the RobotModel against MuJoCo's own mass data.
#include "hector/model/srbd_params.h"

#include <gtest/gtest.h>

#include <iostream>
#include <random>

#include "hector/common/rotation.h"
#include "model/model_test_util.h"

namespace hector::model {
namespace {

using test::LoadedModel;

// composite mass properties summed by hand from mjData at the current qpos, in B
MassProperties MujocoMassProperties(const mjModel& m, const mjData& d) {
  const int trunk = mj_name2id(&m, mjOBJ_BODY, "trunk");
  Mat3 R_WB;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R_WB(r, c) = d.xmat[9 * trunk + 3 * r + c];
  const Vec3 p_WB(d.xpos[3 * trunk], d.xpos[3 * trunk + 1], d.xpos[3 * trunk + 2]);
  MassProperties out;
  Vec3 moment = Vec3::Zero();
  for (int b = 1; b < m.nbody; ++b) {
    out.mass += m.body_mass[b];
    moment += m.body_mass[b] * Vec3(d.xipos[3 * b], d.xipos[3 * b + 1], d.xipos[3 * b + 2]);
  }
  const Vec3 p_WC = moment / out.mass;
  Mat3 I_W = Mat3::Zero();
  for (int b = 1; b < m.nbody; ++b) {
    Mat3 R_WI;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) R_WI(r, c) = d.ximat[9 * b + 3 * r + c];
    const Vec3 J(m.body_inertia[3 * b], m.body_inertia[3 * b + 1], m.body_inertia[3 * b + 2]);
    const Vec3 p(d.xipos[3 * b], d.xipos[3 * b + 1], d.xipos[3 * b + 2]);
    I_W += R_WI * J.asDiagonal() * R_WI.transpose() + PointMassInertia(m.body_mass[b], p - p_WC);
  }
  out.p_BC = R_WB.transpose() * (p_WC - p_WB);
  out.inertia_B = R_WB.transpose() * I_W * R_WB;
  return out;
}

TEST(SrbdParamsTest, CompositeInertiaEqualsMujocoAtStance) {
  for (bool humanoid : {true, false}) {
    LoadedModel h(humanoid);
    const SrbdParameters srbd = ComputeSrbdParameters(h.robot);
    const sim::MeasuredInertia mj = sim::MeasureCompositeInertia(*h.mj, "stand");
    EXPECT_NEAR(srbd.mass, mj.mass, 1e-12);
    EXPECT_LT((srbd.inertia_B - mj.inertia_B).norm(), 1e-9);
    EXPECT_LT((srbd.p_BC - mj.R_WB.transpose() * (mj.p_WC - mj.p_WB)).norm(), 1e-9);
    EXPECT_LT((srbd.inertia_B - h.robot.composite_inertia_B).norm(), 1e-12);
    const Mat3& S = srbd.srbd_only.inertia_B;
    std::cout << "[srbd] " << h.robot.name << ": mass " << srbd.mass << " kg, composite (B) "
              << srbd.inertia_B(0, 0) << " " << srbd.inertia_B(1, 1) << " "
              << srbd.inertia_B(2, 2) << " (Ixz " << srbd.inertia_B(0, 2) << "), MuJoCo "
              << mj.inertia_B(0, 0) << " " << mj.inertia_B(1, 1) << " " << mj.inertia_B(2, 2)
              << "; SRBD-only " << srbd.srbd_only.mass << " kg: " << S(0, 0) << " " << S(1, 1)
              << " " << S(2, 2) << "\n";
    // the SRBD alone is lighter and less inertial than the whole robot
    EXPECT_LT(srbd.srbd_only.mass, srbd.mass);
    for (int i = 0; i < 3; ++i) EXPECT_LT(S(i, i), srbd.inertia_B(i, i));
  }
}

TEST(SrbdParamsTest, CompositeInertiaEqualsMujocoAtRandomConfigurations) {
  LoadedModel h(true);
  const mjModel& m = *h.mj;
  sim::DataPtr d(mj_makeData(&m));
  std::mt19937 rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    const JointVector q = test::RandomJoints(h.robot, &rng);
    const Vec4 quat = test::RandomQuat(&rng);
    test::SetQpos(m, h.robot, Vec3(0.4, -0.3, 0.7), quat, q, d.get());
    mj_kinematics(&m, d.get());
    const MassProperties expected = MujocoMassProperties(m, *d);
    const MassProperties got = ComputeMassProperties(h.robot, q);
    EXPECT_NEAR(got.mass, expected.mass, 1e-12);
    EXPECT_LT((got.p_BC - expected.p_BC).norm(), 1e-12);
    EXPECT_LT((got.inertia_B - expected.inertia_B).norm(), 1e-10);
  }
}

TEST(SrbdParamsTest, PointMassInertiaIsParallelAxisTerm) {
  const Mat3 I = PointMassInertia(2.0, Vec3(0.0, 0.0, 0.5));
  EXPECT_DOUBLE_EQ(I(0, 0), 0.5);
  EXPECT_DOUBLE_EQ(I(1, 1), 0.5);
  EXPECT_DOUBLE_EQ(I(2, 2), 0.0);
  const Mat3 J = PointMassInertia(1.0, Vec3(1.0, 2.0, 0.0));
  EXPECT_DOUBLE_EQ(J(0, 1), -2.0);
  EXPECT_DOUBLE_EQ(J(2, 2), 5.0);
}

TEST(SrbdParamsTest, SrbdOnlyExcludesLowerLegsAndArms) {
  LoadedModel h(true);
  double expected = h.robot.trunk.mass;
  for (const LegChain& leg : h.robot.legs)
    for (int j : {kHipYaw, kHipRoll, kThigh}) expected += leg.links[j].inertia.mass;
  for (const ArmChain& arm : h.robot.arms) expected += arm.links[kShoulderYaw].inertia.mass;
  const SrbdParameters srbd = ComputeSrbdParameters(h.robot);
  EXPECT_NEAR(srbd.srbd_only.mass, expected, 1e-12);
  // SPEC section 3: arms and lower legs are about 15 % of the mass
  const double outside = (srbd.mass - srbd.srbd_only.mass) / srbd.mass;
  EXPECT_GT(outside, 0.08);
  EXPECT_LT(outside, 0.20);
}

}  // namespace
}  // namespace hector::model

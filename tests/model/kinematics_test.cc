// Foot and hand kinematics of the RobotModel against MuJoCo (site positions, orientations,
// mj_jacSite) at random joint configurations and base poses, and against central finite
// differences of the model's own forward kinematics (STYLE.md section 9).
#include "hector/model/kinematics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "hector/common/rotation.h"
#include "model/model_test_util.h"
#include "common/alloc_counter.h"

namespace hector::model {
namespace {

using test::LoadedModel;

Mat3 SiteRotation(const mjData& d, int site) {
  Mat3 R;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R(r, c) = d.site_xmat[9 * site + 3 * r + c];
  return R;
}

// compares one chain's W-frame results with MuJoCo's site and mj_jacSite
template <int N>
void ExpectMatchesMujoco(const mjModel& m, const mjData& d, const RobotModel& robot,
                         const std::string& site_name, int first_joint_index,
                         const ChainKinematics<N>& kin, const Vec3& p_WB, const Mat3& R_WB) {
  const int site = mj_name2id(&m, mjOBJ_SITE, site_name.c_str());
  ASSERT_GE(site, 0);
  const Vec3 p_WE(d.site_xpos[3 * site], d.site_xpos[3 * site + 1], d.site_xpos[3 * site + 2]);
  EXPECT_LT((kin.p_WE - p_WE).norm(), 1e-9) << site_name;
  EXPECT_LT((kin.R_WE - SiteRotation(d, site)).norm(), 1e-9) << site_name;
  EXPECT_LT((kin.p_BE - R_WB.transpose() * (p_WE - p_WB)).norm(), 1e-9) << site_name;
  std::vector<mjtNum> jacp(3 * m.nv), jacr(3 * m.nv);
  mj_jacSite(&m, &d, jacp.data(), jacr.data(), site);
  for (int j = 0; j < N; ++j) {
    const int dof = test::DofAddress(m, robot, first_joint_index + j);
    for (int r = 0; r < 3; ++r) {
      EXPECT_NEAR(kin.J_W(r, j), jacp[r * m.nv + dof], 1e-9) << site_name << " v " << r << j;
      EXPECT_NEAR(kin.J_W(3 + r, j), jacr[r * m.nv + dof], 1e-9) << site_name << " w " << r << j;
    }
  }
}

TEST(KinematicsTest, FeetAndHandsMatchMujocoAtRandomConfigurations) {
  std::mt19937 rng(20240611);
  for (bool humanoid : {true, false}) {
    LoadedModel h(humanoid);
    const mjModel& m = *h.mj;
    sim::DataPtr d(mj_makeData(&m));
    std::uniform_real_distribution<double> pos(-2.0, 2.0);
    for (int trial = 0; trial < 50; ++trial) {
      const JointVector q = test::RandomJoints(h.robot, &rng);
      const Vec3 p_WB(pos(rng), pos(rng), 0.5 + 0.25 * pos(rng));
      const Vec4 quat = test::RandomQuat(&rng);
      test::SetQpos(m, h.robot, p_WB, quat, q, d.get());
      mj_kinematics(&m, d.get());
      mj_comPos(&m, d.get());
      const Mat3 R_WB = RotationFromQuat(quat(0), quat(1), quat(2), quat(3));
      for (int leg = 0; leg < kNumLegs; ++leg) {
        LegKinematics kin;
        ComputeLegKinematics(h.robot, leg, LegJointsOf(q, leg), p_WB, R_WB, &kin);
        ExpectMatchesMujoco(m, *d, h.robot, std::string(kSideNames[leg]) + "_foot",
                            leg * kLegJoints, kin, p_WB, R_WB);
      }
      if (!humanoid) continue;
      for (int arm = 0; arm < kNumArms; ++arm) {
        ArmKinematics kin;
        ComputeArmKinematics(h.robot, arm, ArmJointsOf(q, arm), p_WB, R_WB, &kin);
        ExpectMatchesMujoco(m, *d, h.robot, std::string(kSideNames[arm]) + "_hand",
                            kLegJointsTotal + arm * kArmJoints, kin, p_WB, R_WB);
      }
    }
  }
}

// vee of the skew part of a (near-)skew matrix
Vec3 Vee(const Mat3& S) { return Vec3(S(2, 1) - S(1, 2), S(0, 2) - S(2, 0), S(1, 0) - S(0, 1)) / 2; }

template <int N, typename Fk>
void ExpectJacobianMatchesFiniteDifferences(const Eigen::Matrix<double, N, 1>& q, Fk fk) {
  constexpr double kStep = 1e-5;
  ChainKinematics<N> at;
  fk(q, &at);
  for (int j = 0; j < N; ++j) {
    Eigen::Matrix<double, N, 1> qp = q, qm = q;
    qp(j) += kStep;
    qm(j) -= kStep;
    ChainKinematics<N> plus, minus;
    fk(qp, &plus);
    fk(qm, &minus);
    const Vec3 v = (plus.p_BE - minus.p_BE) / (2 * kStep);
    // angular velocity in B: R_dot R^T = skew(w)
    const Vec3 w = Vee((plus.R_BE - minus.R_BE) / (2 * kStep) * at.R_BE.transpose());
    EXPECT_LT((v - at.J_B.template block<3, 1>(0, j)).norm(), 1e-8) << "joint " << j;
    EXPECT_LT((w - at.J_B.template block<3, 1>(3, j)).norm(), 1e-8) << "joint " << j;
  }
}

TEST(KinematicsTest, JacobianMatchesCentralDifferences) {
  LoadedModel h(true);
  std::mt19937 rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    const JointVector q = test::RandomJoints(h.robot, &rng);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      ExpectJacobianMatchesFiniteDifferences<kLegJoints>(
          LegJointsOf(q, leg),
          [&](const Vec5& x, LegKinematics* k) { ComputeLegKinematics(h.robot, leg, x, k); });
    }
    for (int arm = 0; arm < kNumArms; ++arm) {
      ExpectJacobianMatchesFiniteDifferences<kArmJoints>(
          ArmJointsOf(q, arm),
          [&](const Vec3& x, ArmKinematics* k) { ComputeArmKinematics(h.robot, arm, x, k); });
    }
  }
}

TEST(KinematicsTest, WorldJacobianRotatesBodyJacobian) {
  LoadedModel h(true);
  std::mt19937 rng(3);
  const JointVector q = test::RandomJoints(h.robot, &rng);
  const Vec4 quat = test::RandomQuat(&rng);
  const Mat3 R_WB = RotationFromQuat(quat(0), quat(1), quat(2), quat(3));
  const Vec3 p_WB(0.3, -0.2, 0.6);
  LegKinematics kin;
  ComputeLegKinematics(h.robot, kLeft, LegJointsOf(q, kLeft), p_WB, R_WB, &kin);
  EXPECT_LT((kin.J_W.topRows<3>() - R_WB * kin.J_B.topRows<3>()).norm(), 1e-14);
  EXPECT_LT((kin.J_W.bottomRows<3>() - R_WB * kin.J_B.bottomRows<3>()).norm(), 1e-14);
  EXPECT_LT((kin.p_WE - (p_WB + R_WB * kin.p_BE)).norm(), 1e-14);
}

TEST(KinematicsTest, MirroredLegsAtMirroredAngles) {
  LoadedModel h(true);
  // right leg at mirrored angles (yaw, roll negated) is the left leg mirrored in y
  const Vec5 q_left(0.2, 0.1, 0.7, -1.3, 0.4);
  const Vec5 q_right(-0.2, -0.1, 0.7, -1.3, 0.4);
  LegKinematics left, right;
  ComputeLegKinematics(h.robot, kLeft, q_left, &left);
  ComputeLegKinematics(h.robot, kRight, q_right, &right);
  EXPECT_NEAR(left.p_BE.x(), right.p_BE.x(), 1e-12);
  EXPECT_NEAR(left.p_BE.y(), -right.p_BE.y(), 1e-12);
  EXPECT_NEAR(left.p_BE.z(), right.p_BE.z(), 1e-12);
}

TEST(KinematicsTest, NoHeapAllocationInKinematics) {
  LoadedModel h(true);
  const JointVector q = h.robot.q_nominal;
  const Mat3 R_WB = RotZ(0.3) * RotX(0.05);
  const Vec3 p_WB(0.1, 0.2, 0.6);
  LegKinematics leg;
  ArmKinematics arm;
  double sink = 0.0;
  hector::test::AllocCounter counter;
  for (int tick = 0; tick < 1000; ++tick) {
    for (int i = 0; i < kNumLegs; ++i) {
      ComputeLegKinematics(h.robot, i, LegJointsOf(q, i), p_WB, R_WB, &leg);
      sink += leg.J_W(0, 0);
    }
    for (int i = 0; i < kNumArms; ++i) {
      ComputeArmKinematics(h.robot, i, ArmJointsOf(q, i), p_WB, R_WB, &arm);
      sink += arm.J_W(0, 0);
    }
  }
  EXPECT_EQ(counter.count(), 0);
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace hector::model

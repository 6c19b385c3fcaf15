// Leg inverse kinematics, joint rates and leg momentum (src/hector/model/leg_motion.h),
// checked against forward kinematics, finite differences and MuJoCo's own body velocities.
#include "hector/model/leg_motion.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <random>
#include <vector>

#include "common/alloc_counter.h"
#include "hector/common/rotation.h"
#include "hector/model/kinematics.h"
#include "model/model_test_util.h"

namespace hector::model {
namespace {

// index of joint j of leg `leg` in the robot's joint vector
int LegJointIndexOf(int leg, int j) { return leg * kLegJoints + j; }

// random leg joints inside the ranges, away from the knee's straight end
Vec5 RandomLegJoints(const RobotModel& robot, int leg, std::mt19937* rng) {
  Vec5 q;
  for (int j = 0; j < kLegJoints; ++j) {
    const JointLimits& l = robot.legs[leg].links[j].limits;
    const double margin = 0.15 * (l.q_max - l.q_min);
    std::uniform_real_distribution<double> u(l.q_min + margin, l.q_max - margin);
    q(j) = u(*rng);
  }
  return q;
}

TEST(LegMotionTest, InverseKinematicsReachesForwardKinematicsTargets) {
  const test::LoadedModel loaded(true);
  const RobotModel& robot = loaded.robot;
  std::mt19937 rng(7);
  int converged = 0, trials = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    for (int i = 0; i < 100; ++i) {
      const Vec5 q_true = RandomLegJoints(robot, leg, &rng);
      LegKinematics kin;
      ComputeLegKinematics(robot, leg, q_true, &kin);
      // start from the nominal stance: the solver must walk the whole way
      const LegIkResult r =
          SolveLegIk(robot, leg, kin.p_BE, kin.R_BE, LegJointsOf(robot.q_nominal, leg));
      ++trials;
      if (!r.converged) continue;
      ++converged;
      LegKinematics got;
      ComputeLegKinematics(robot, leg, r.q, &got);
      EXPECT_LT((got.p_BE - kin.p_BE).norm(), 1e-6);
      // the foot's pitch and yaw rows of the orientation error vanish
      const Eigen::AngleAxisd e(got.R_BE.transpose() * kin.R_BE);
      const Vec3 e_F = e.angle() * e.axis();
      EXPECT_LT(e_F.tail<2>().norm(), 1e-6);
      for (int j = 0; j < kLegJoints; ++j) {
        EXPECT_GE(r.q(j), robot.legs[leg].links[j].limits.q_min);
        EXPECT_LE(r.q(j), robot.legs[leg].links[j].limits.q_max);
      }
    }
  }
  // a start far from the target may stop at a joint limit; nearly all converge
  EXPECT_GE(converged, trials * 9 / 10);
}

TEST(LegMotionTest, UnreachableTargetStopsInsideTheLimits) {
  const test::LoadedModel loaded(true);
  const RobotModel& robot = loaded.robot;
  const Vec5 q0 = LegJointsOf(robot.q_nominal, kLeft);
  // 2 m below the hip: far out of reach
  const LegIkResult r = SolveLegIk(robot, kLeft, Vec3(0.0, 0.1, -2.0), Mat3::Identity(), q0);
  EXPECT_FALSE(r.converged);
  EXPECT_TRUE(r.q.allFinite());
  for (int j = 0; j < kLegJoints; ++j) {
    EXPECT_GE(r.q(j), robot.legs[kLeft].links[j].limits.q_min);
    EXPECT_LE(r.q(j), robot.legs[kLeft].links[j].limits.q_max);
  }
}

TEST(LegMotionTest, JointRatesProduceTheFootVelocity) {
  const test::LoadedModel loaded(true);
  const RobotModel& robot = loaded.robot;
  std::mt19937 rng(11);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    for (int i = 0; i < 20; ++i) {
      const Vec5 q = RandomLegJoints(robot, leg, &rng);
      const Vec3 v_BF(n(rng), n(rng), n(rng));
      const Vec3 w_BF(n(rng), n(rng), n(rng));
      const Vec5 qd = LegJointRates(robot, leg, q, v_BF, w_BF);
      LegKinematics kin;
      ComputeLegKinematics(robot, leg, q, &kin);
      const Vec6 twist = kin.J_B * qd;
      EXPECT_LT((twist.head<3>() - v_BF).norm(), 1e-8 * (1.0 + v_BF.norm()));
      // foot-frame pitch and yaw rates as asked (the roll rate follows)
      const Vec3 w_F = kin.R_BE.transpose() * twist.tail<3>();
      const Vec3 w_F_des = kin.R_BE.transpose() * w_BF;
      EXPECT_LT((w_F.tail<2>() - w_F_des.tail<2>()).norm(), 1e-8 * (1.0 + w_BF.norm()));
    }
  }
}

// momentum of the leg's MuJoCo bodies (the hip yaw body and its subtree) about p_O moving
// with v_O, from MuJoCo's own body velocities and inertias
Vec3 MujocoLegAngularMomentum(const mjModel& m, mjData* d, int leg, const Vec3& p_O,
                              const Vec3& v_O, double* mass) {
  const int root = mj_name2id(&m, mjOBJ_BODY, leg == kLeft ? "left_hip_yaw" : "right_hip_yaw");
  Vec3 L = Vec3::Zero();
  *mass = 0.0;
  for (int b = 0; b < m.nbody; ++b) {
    // body b is in the leg when root is among its ancestors
    int a = b;
    while (a != 0 && a != root) a = m.body_parentid[a];
    if (a != root) continue;
    mjtNum vel[6];  // [omega; v] of the body's CoM frame, world axes
    mj_objectVelocity(&m, d, mjOBJ_XBODY, b, vel, 0);
    // velocity of the CoM (xipos): v_origin + omega x (xipos - xpos)
    const Vec3 w(vel[0], vel[1], vel[2]);
    const Vec3 v_origin(vel[3], vel[4], vel[5]);
    const Vec3 x(d->xpos[3 * b], d->xpos[3 * b + 1], d->xpos[3 * b + 2]);
    const Vec3 xi(d->xipos[3 * b], d->xipos[3 * b + 1], d->xipos[3 * b + 2]);
    const Vec3 v = v_origin + w.cross(xi - x);
    Mat3 R;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) R(r, c) = d->ximat[9 * b + 3 * r + c];
    const Vec3 I(m.body_inertia[3 * b], m.body_inertia[3 * b + 1], m.body_inertia[3 * b + 2]);
    const double mb = m.body_mass[b];
    *mass += mb;
    L += (xi - p_O).cross(mb * (v - v_O)) + R * I.asDiagonal() * R.transpose() * w;
  }
  return L;
}

TEST(LegMotionTest, LegMomentumMatchesMujoco) {
  const test::LoadedModel loaded(true);
  const mjModel& m = *loaded.mj;
  const RobotModel& robot = loaded.robot;
  sim::DataPtr data(mj_makeData(&m));
  mjData* d = data.get();
  std::mt19937 rng(5);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int trial = 0; trial < 10; ++trial) {
    const JointVector q = test::RandomJoints(robot, &rng);
    const Vec3 p_WB(n(rng), n(rng), 0.5 + 0.1 * n(rng));
    const Vec4 quat = test::RandomQuat(&rng);
    test::SetQpos(m, robot, p_WB, quat, q, d);
    // free joint: linear velocity in W, angular velocity in B (STYLE.md section 3)
    const Mat3 R_WB = RotationFromQuat(quat(0), quat(1), quat(2), quat(3));
    const Vec3 v_WB(n(rng), n(rng), n(rng));
    const Vec3 w_W(n(rng), n(rng), n(rng));
    const Vec3 w_B = R_WB.transpose() * w_W;
    for (int i = 0; i < 3; ++i) {
      d->qvel[i] = v_WB(i);
      d->qvel[3 + i] = w_B(i);
    }
    JointVector qd = JointVector::Zero();
    for (int i = 0; i < robot.num_joints(); ++i) {
      qd(i) = 2.0 * n(rng);
      d->qvel[test::DofAddress(m, robot, i)] = qd(i);
    }
    mj_forward(&m, d);
    TrunkMotion trunk;
    trunk.p_WB = p_WB;
    trunk.R_WB = R_WB;
    trunk.v_WB = v_WB;
    trunk.w_W = w_W;
    const Vec3 p_O(n(rng), n(rng), n(rng));
    const Vec3 v_O(n(rng), n(rng), n(rng));
    for (int leg = 0; leg < kNumLegs; ++leg) {
      double mass = 0.0;
      const Vec3 L_mj = MujocoLegAngularMomentum(m, d, leg, p_O, v_O, &mass);
      const LegMomentum ours =
          ComputeLegMomentum(robot, leg, LegJointsOf(q, leg), LegJointsOf(qd, leg), trunk, p_O, v_O);
      EXPECT_NEAR(ours.mass, mass, 1e-9);
      EXPECT_LT((ours.angular_W - L_mj).norm(), 1e-9 * (1.0 + L_mj.norm()))
          << "leg " << leg << ": ours " << ours.angular_W.transpose() << ", MuJoCo "
          << L_mj.transpose();
    }
  }
}

TEST(LegMotionTest, LegMassMatrixIsMujocosJointBlockWithoutArmature) {
  // the joint-joint block of a floating-base mass matrix does not depend on the base: it is
  // the fixed-base leg's, plus MuJoCo's armature on the diagonal
  const test::LoadedModel loaded(true);
  const mjModel& m = *loaded.mj;
  const RobotModel& robot = loaded.robot;
  sim::DataPtr data(mj_makeData(&m));
  mjData* d = data.get();
  std::mt19937 rng(9);
  std::vector<mjtNum> M(static_cast<size_t>(m.nv) * m.nv);
  for (int trial = 0; trial < 5; ++trial) {
    const JointVector q = test::RandomJoints(robot, &rng);
    test::SetQpos(m, robot, Vec3(0.0, 0.0, 0.6), test::RandomQuat(&rng), q, d);
    mj_forward(&m, d);
    mj_fullM(&m, M.data(), d->qM);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const Eigen::Matrix<double, 5, 5> ours = LegMassMatrix(robot, leg, LegJointsOf(q, leg));
      for (int i = 0; i < kLegJoints; ++i) {
        const int di = test::DofAddress(m, robot, LegJointIndexOf(leg, i));
        for (int j = 0; j < kLegJoints; ++j) {
          const int dj = test::DofAddress(m, robot, LegJointIndexOf(leg, j));
          double mj = M[static_cast<size_t>(di) * m.nv + dj];
          if (i == j) mj -= m.dof_armature[di];
          EXPECT_NEAR(ours(i, j), mj, 1e-9) << "leg " << leg << " (" << i << ", " << j << ")";
        }
      }
    }
  }
}

TEST(LegMotionTest, NoHeapAllocation) {
  const test::LoadedModel loaded(true);
  const RobotModel& robot = loaded.robot;
  const Vec5 q0 = LegJointsOf(robot.q_nominal, kLeft);
  LegKinematics kin;
  ComputeLegKinematics(robot, kLeft, q0, &kin);
  TrunkMotion trunk;
  hector::test::AllocCounter counter;
  const LegIkResult r = SolveLegIk(robot, kLeft, kin.p_BE + Vec3(0.05, 0.0, 0.03), kin.R_BE, q0);
  const Vec5 qd = LegJointRates(robot, kLeft, r.q, Vec3(0.3, 0.0, 0.1), Vec3(0.0, 0.0, 1.0));
  const LegMomentum mom = ComputeLegMomentum(robot, kLeft, r.q, qd, trunk, Vec3::Zero(),
                                             Vec3::Zero());
  const Eigen::Matrix<double, 5, 5> M = LegMassMatrix(robot, kLeft, r.q);
  EXPECT_EQ(counter.count(), 0);
  EXPECT_GT(M.determinant(), 0.0);
  EXPECT_TRUE(mom.angular_W.allFinite());
}

}  // namespace
}  // namespace hector::model

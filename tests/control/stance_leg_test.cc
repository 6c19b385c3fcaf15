#include "hector/control/stance_leg.h"

#include <gtest/gtest.h>

#include "common/alloc_counter.h"
#include "control/control_test_util.h"
#include "hector/control/chain_gravity.h"
#include "hector/model/kinematics.h"

namespace hector::control {
namespace {

TEST(StanceLegTest, PicksTheLegsWrenchOutOfTheMpcInput) {
  Eigen::Matrix<double, 12, 1> u;
  for (int i = 0; i < 12; ++i) u(i) = i;
  const Vec6 left = LegWrenchOf(u, kLeft);
  const Vec6 right = LegWrenchOf(u, kRight);
  EXPECT_EQ(left, (Vec6() << 0, 1, 2, 6, 7, 8).finished());
  EXPECT_EQ(right, (Vec6() << 3, 4, 5, 9, 10, 11).finished());
}

// SPEC section 7: tau = -J^T w, so the virtual work of tau on dq is minus the work of the
// ground's wrench w on the foot displacement J dq: tau . dq = -(F . dp + M . dtheta)
TEST(StanceLegTest, VirtualWorkAgainstFiniteDifferences) {
  const model::RobotModel& m = test::Humanoid();
  test::Random rng(11);
  for (int trial = 0; trial < 40; ++trial) {
    const int leg = trial % 2;
    const Vec5 q = rng.LegAngles(m, leg);
    const Vec3 p_WB = rng.Vector<3>(-1.0, 1.0);
    const Mat3 R_WB = rng.Rotation();
    Vec6 w;
    w << rng.Vector<3>(-50, 50), rng.Vector<3>(-5, 5);
    w(2) += 80.0;
    model::LegKinematics kin;
    model::ComputeLegKinematics(m, leg, q, p_WB, R_WB, &kin);
    const Vec5 tau = StanceTorqueFromWrench(kin.J_W, w);
    // central differences of the foot pose along a random joint direction
    const Vec5 dq = rng.Vector<5>(-1.0, 1.0).normalized() * 1e-6;
    model::LegKinematics plus, minus;
    model::ComputeLegKinematics(m, leg, Vec5(q + dq), p_WB, R_WB, &plus);
    model::ComputeLegKinematics(m, leg, Vec5(q - dq), p_WB, R_WB, &minus);
    const Vec3 dp = 0.5 * (plus.p_WE - minus.p_WE);
    const Vec3 dtheta = 0.5 * test::RotationVector(plus.R_WE * minus.R_WE.transpose());
    const double work_joint = tau.dot(dq);
    const double work_ground = w.head<3>().dot(dp) + w.tail<3>().dot(dtheta);
    EXPECT_NEAR(work_joint, -work_ground, 1e-10 + 1e-6 * std::abs(work_ground)) << trial;
    EXPECT_GT(std::abs(work_ground), 1e-9);
  }
}

TEST(StanceLegTest, FullTorqueAddsGravityHoldingAndDamping) {
  const model::RobotModel& m = test::Humanoid();
  test::Random rng(12);
  const Vec5 q = rng.LegAngles(m, kRight);
  const Mat3 R_WB = rng.Rotation();
  model::LegKinematics kin;
  model::ComputeLegKinematics(m, kRight, q, Vec3::Zero(), R_WB, &kin);
  Vec6 w;
  w << 1.0, -2.0, 70.0, 0.3, 0.5, -0.2;
  const Vec5 qd = rng.Vector<5>(-2, 2);
  StanceConfig c;
  c.joint_damping = 0.4;
  c.gravity_compensation = true;
  const Vec5 expected = -kin.J_W.transpose() * w + ChainGravityTorque(m.legs[kRight], kin, R_WB) -
                        0.4 * qd;
  EXPECT_LT((StanceLegTorque(c, m, kRight, kin, R_WB, w, qd) - expected).norm(), 1e-12);
  c.gravity_compensation = false;
  c.joint_damping = 0.0;
  EXPECT_LT((StanceLegTorque(c, m, kRight, kin, R_WB, w, qd) + kin.J_W.transpose() * w).norm(),
            1e-12);
}

TEST(StanceLegTest, DoesNotAllocate) {
  const model::RobotModel& m = test::Humanoid();
  const StanceConfig c;
  model::LegKinematics kin;
  Vec6 w;
  w << 0, 0, 80, 0, 0.1, 0;
  Vec5 sum = Vec5::Zero();
  const Vec5 q = model::LegJointsOf(m.q_nominal, kLeft);
  hector::test::AllocCounter counter;
  for (int i = 0; i < 1000; ++i) {
    model::ComputeLegKinematics(m, kLeft, q, Vec3::Zero(), Mat3::Identity(), &kin);
    sum += StanceLegTorque(c, m, kLeft, kin, Mat3::Identity(), w, Vec5::Zero());
  }
  EXPECT_EQ(counter.count(), 0);
  EXPECT_GT(sum.norm(), 0.0);
}

}  // namespace
}  // namespace hector::control

#include "hector/control/arm_control.h"

#include <gtest/gtest.h>

#include "common/alloc_counter.h"
#include "control/control_test_util.h"
#include "hector/control/chain_gravity.h"

namespace hector::control {
namespace {

ArmInput NominalInput(const model::RobotModel& m, const ArmController& arms) {
  ArmInput in;
  for (int arm = 0; arm < kNumArms; ++arm) {
    in.q[arm] = model::ArmJointsOf(m.q_nominal, arm);
    in.q_des[arm] = in.q[arm];
    in.p_BE_des[arm] = arms.HandPosition(arm, in.q[arm]);
  }
  return in;
}

TEST(ArmControlTest, AtTheTargetOnlyGravityIsHeld) {
  const model::RobotModel& m = test::Humanoid();
  ArmConfig c;
  ArmController arms(m, c);
  ArmInput in = NominalInput(m, arms);
  in.R_WB = test::Random(4).Rotation();
  ArmOutput out;
  arms.Compute(in, &out);
  for (int arm = 0; arm < kNumArms; ++arm) {
    model::ArmKinematics kin;
    model::ComputeArmKinematics(m, arm, in.q[arm], &kin);
    EXPECT_FALSE(out.used_joint_fallback[arm]);
    EXPECT_LT(out.F_B[arm].norm(), 1e-9);
    EXPECT_LT((out.tau[arm] - ChainGravityTorque(m.arms[arm], kin, in.R_WB)).norm(), 1e-9);
  }
}

TEST(ArmControlTest, CartesianPdPullsTheHandTowardsTheTarget) {
  const model::RobotModel& m = test::Humanoid();
  ArmConfig c;
  c.gravity_compensation = false;
  ArmController arms(m, c);
  ArmInput in = NominalInput(m, arms);
  const Vec3 offset(0.02, -0.01, 0.03);
  in.p_BE_des[kLeft] += offset;
  in.qd[kRight] = Vec3(0.5, -0.3, 0.2);
  ArmOutput out;
  arms.Compute(in, &out);
  // tau = J_v^T F with F = Kp (p_des - p) + Kd (v_des - v), no minus
  model::ArmKinematics kin;
  model::ComputeArmKinematics(m, kLeft, in.q[kLeft], &kin);
  const Vec3 F = c.kp.cwiseProduct(offset);
  EXPECT_LT((out.F_B[kLeft] - F).norm(), 1e-9);
  EXPECT_LT((out.tau[kLeft] - kin.J_B.topRows<3>().transpose() * F).norm(), 1e-9);
  // a small step along the torque moves the hand towards the target (positive power)
  const Vec3 dq = 1e-4 * out.tau[kLeft];
  EXPECT_LT((arms.HandPosition(kLeft, in.q[kLeft] + dq) - in.p_BE_des[kLeft]).norm(),
            (kin.p_BE - in.p_BE_des[kLeft]).norm());
  // velocity damping opposes the hand velocity
  model::ComputeArmKinematics(m, kRight, in.q[kRight], &kin);
  const Vec3 v = kin.J_B.topRows<3>() * in.qd[kRight];
  EXPECT_LT(out.F_B[kRight].dot(v), 0.0);
}

TEST(ArmControlTest, JointFallbackOnRequestAndNearSingularity) {
  const model::RobotModel& m = test::Humanoid();
  ArmConfig c;
  c.gravity_compensation = false;
  ArmController arms(m, c);
  ArmInput in = NominalInput(m, arms);
  in.mode[kLeft] = ArmMode::kJoint;
  in.q_des[kLeft] += Vec3(0.1, -0.2, 0.1);
  in.qd[kLeft] = Vec3(0.0, 1.0, 0.0);
  // right arm stretched (elbow 0): the hand Jacobian loses rank
  in.q[kRight] = Vec3(0.0, 0.3, 0.0);
  in.q_des[kRight] = in.q[kRight];
  ArmOutput out;
  arms.Compute(in, &out);
  EXPECT_TRUE(out.used_joint_fallback[kLeft]);
  EXPECT_LT((out.tau[kLeft] - (c.joint_kp.cwiseProduct(Vec3(0.1, -0.2, 0.1)) -
                               c.joint_kd.cwiseProduct(in.qd[kLeft])))
                .norm(),
            1e-9);
  EXPECT_TRUE(out.used_joint_fallback[kRight]);
  EXPECT_LT(out.tau[kRight].norm(), 1e-9);
}

TEST(ArmControlTest, HeldLoadAddsItsWeight) {
  const model::RobotModel& m = test::Humanoid();
  ArmController arms(m, ArmConfig{});
  ArmInput in = NominalInput(m, arms);
  ArmOutput empty, loaded;
  arms.Compute(in, &empty);
  in.load_mass[kLeft] = 2.0;
  arms.Compute(in, &loaded);
  model::ArmKinematics kin;
  model::ComputeArmKinematics(m, kLeft, in.q[kLeft], &kin);
  const Vec3 expected = kin.J_B.topRows<3>().transpose() * Vec3(0, 0, 2.0 * kGravity);
  EXPECT_LT((loaded.tau[kLeft] - empty.tau[kLeft] - expected).norm(), 1e-9);
  EXPECT_LT((loaded.tau[kRight] - empty.tau[kRight]).norm(), 1e-12);
}

TEST(ArmControlTest, ComputeDoesNotAllocate) {
  const model::RobotModel& m = test::Humanoid();
  ArmController arms(m, ArmConfig{});
  ArmInput in = NominalInput(m, arms);
  ArmOutput out;
  double sum = 0.0;
  hector::test::AllocCounter counter;
  for (int i = 0; i < 1000; ++i) {
    in.p_BE_des[kLeft].x() += 1e-5;
    arms.Compute(in, &out);
    sum += out.tau[kLeft].sum();
  }
  EXPECT_EQ(counter.count(), 0);
  EXPECT_NE(sum, 0.0);
}

TEST(ArmControlTest, TargetsBeyondReachArePulledOntoTheReachSphere) {
  const model::RobotModel& m = test::Humanoid();
  ArmController arms(m, ArmConfig{});
  for (int arm = 0; arm < kNumArms; ++arm) {
    // the stretched arm (all joints zero) is just outside the sphere, the nominal hand inside
    const Vec3 stretched = arms.HandPosition(arm, Vec3::Zero());
    const double r_stretched = (stretched - arms.ShoulderPosition(arm)).norm();
    EXPECT_GT(r_stretched, arms.max_reach(arm));
    EXPECT_LT(r_stretched * 0.97, arms.max_reach(arm));
    Vec3 p = arms.HandPosition(arm, model::ArmJointsOf(m.q_nominal, arm));
    const Vec3 nominal = p;
    EXPECT_FALSE(arms.ClampToReach(arm, &p));
    EXPECT_EQ(p, nominal);
    // far ahead: onto the sphere, in the same direction from the shoulder
    p = arms.ShoulderPosition(arm) + Vec3(1.0, 0.0, 0.0);
    EXPECT_TRUE(arms.ClampToReach(arm, &p));
    EXPECT_NEAR((p - arms.ShoulderPosition(arm)).norm(), arms.max_reach(arm), 1e-12);
    EXPECT_NEAR(p.y(), arms.ShoulderPosition(arm).y(), 1e-12);
    EXPECT_GT(p.x(), 0.3);
  }
}

}  // namespace
}  // namespace hector::control

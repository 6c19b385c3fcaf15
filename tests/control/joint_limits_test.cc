#include "hector/control/joint_limits.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/alloc_counter.h"
#include "control/control_test_util.h"
#include "hector/robot/robot_interface.h"

namespace hector::control {
namespace {

using robot::ArmJointIndex;
using robot::LegJointIndex;

LimitsConfig ClampOnly() {
  LimitsConfig c;
  c.range_guard = false;
  c.velocity_guard = false;
  return c;
}

TEST(JointLimitsTest, ClampsToThePeakTorques) {
  const model::RobotModel& m = test::Humanoid();
  const JointLimiter limiter(m, ClampOnly());
  const JointVector q = m.q_nominal;
  const JointVector qd = JointVector::Zero();
  JointVector tau = JointVector::Constant(100.0);
  tau[LegJointIndex(kLeft, model::kHipRoll)] = -10.0;
  LimitsReport report;
  limiter.Apply(q, qd, &tau, &report);
  for (int j = 0; j < kMaxJoints; ++j) {
    const bool knee = j == LegJointIndex(kLeft, model::kKnee) ||
                      j == LegJointIndex(kRight, model::kKnee);
    if (j == LegJointIndex(kLeft, model::kHipRoll)) {
      EXPECT_DOUBLE_EQ(tau[j], -10.0);
      EXPECT_FALSE(report.saturated[j]);
    } else {
      EXPECT_NEAR(tau[j], knee ? 51.9 : 33.5, 1e-9) << j;
      EXPECT_TRUE(report.saturated[j]);
    }
    EXPECT_EQ(report.tau_pre_clamp[j], j == LegJointIndex(kLeft, model::kHipRoll) ? -10.0 : 100.0);
  }
  EXPECT_EQ(report.num_saturated, kMaxJoints - 1);
  EXPECT_TRUE(report.any_saturated());
  EXPECT_NEAR(report.max_torque_ratio, 100.0 / 33.5, 1e-9);
  // negative side and the clamp-only entry point
  JointVector neg = JointVector::Constant(-200.0);
  EXPECT_TRUE(limiter.Clamp(&neg));
  EXPECT_NEAR(neg[ArmJointIndex(kRight, model::kElbow)], -33.5, 1e-9);
  EXPECT_NEAR(neg[LegJointIndex(kRight, model::kKnee)], -51.9, 1e-9);
}

TEST(JointLimitsTest, TorquesInsideTheLimitsPassUnchanged) {
  const model::RobotModel& m = test::Humanoid();
  const JointLimiter limiter(m, LimitsConfig{});
  test::Random rng(3);
  JointVector tau;
  for (int j = 0; j < kMaxJoints; ++j) tau[j] = rng.Uniform(-30.0, 30.0);
  const JointVector before = tau;
  LimitsReport report;
  limiter.Apply(m.q_nominal, JointVector::Zero(), &tau, &report);
  EXPECT_EQ(tau, before);
  EXPECT_FALSE(report.any_saturated());
  EXPECT_FALSE(report.range_guard_active);
  EXPECT_LT(report.max_torque_ratio, 1.0);
}

TEST(JointLimitsTest, BipedZeroesTheArmEntries) {
  const model::RobotModel& m = test::Biped();
  const JointLimiter limiter(m, ClampOnly());
  EXPECT_EQ(limiter.num_joints(), kLegJointsTotal);
  JointVector tau = JointVector::Constant(5.0);
  limiter.Apply(m.q_nominal, JointVector::Zero(), &tau, nullptr);
  EXPECT_EQ(tau[kLegJointsTotal - 1], 5.0);
  EXPECT_EQ(tau[kLegJointsTotal], 0.0);
}

TEST(JointLimitsTest, RangeGuardPushesAwayFromTheEnds) {
  const model::RobotModel& m = test::Humanoid();
  LimitsConfig c;
  c.velocity_guard = false;
  const JointLimiter limiter(m, c);
  const int j = LegJointIndex(kLeft, model::kHipRoll);
  const model::JointLimits& l = model::JointLimitsOf(m, j);
  JointVector q = m.q_nominal;
  JointVector qd = JointVector::Zero();
  // 0.02 rad inside the lower margin, moving towards the limit
  q[j] = l.q_min + c.range_margin - 0.02;
  qd[j] = -1.0;
  JointVector tau = JointVector::Zero();
  LimitsReport report;
  limiter.Apply(q, qd, &tau, &report);
  EXPECT_NEAR(tau[j], c.range_stiffness * 0.02 + c.range_damping * 1.0, 1e-9);
  EXPECT_TRUE(report.range_guard_active);
  // upper end: negative torque; moving away: no damping
  q[j] = l.q_max - c.range_margin + 0.03;
  qd[j] = -1.0;
  tau.setZero();
  limiter.Apply(q, qd, &tau, &report);
  EXPECT_NEAR(tau[j], -c.range_stiffness * 0.03, 1e-9);
  // the guard's torque is clamped like any other
  q[j] = l.q_max + 1.0;
  tau.setZero();
  tau[j] = -30.0;
  limiter.Apply(q, qd, &tau, &report);
  EXPECT_NEAR(tau[j], -33.5, 1e-9);
  EXPECT_TRUE(report.saturated[j]);
}

TEST(JointLimitsTest, VelocityGuardKeepsOnlyBrakingTorque) {
  const model::RobotModel& m = test::Humanoid();
  LimitsConfig c;
  c.range_guard = false;
  const JointLimiter limiter(m, c);
  const int j = LegJointIndex(kRight, model::kKnee);
  JointVector qd = JointVector::Zero();
  qd[j] = 13.5;  // above 0.95 x 13.6
  JointVector tau = JointVector::Zero();
  tau[j] = 10.0;
  LimitsReport report;
  limiter.Apply(m.q_nominal, qd, &tau, &report);
  EXPECT_EQ(tau[j], 0.0);
  EXPECT_TRUE(report.velocity_guard_active);
  tau[j] = -10.0;  // braking passes
  limiter.Apply(m.q_nominal, qd, &tau, &report);
  EXPECT_EQ(tau[j], -10.0);
}

TEST(JointLimitsTest, NanNeverReachesTheMotors) {
  const model::RobotModel& m = test::Humanoid();
  const JointLimiter limiter(m, LimitsConfig{});
  JointVector tau = JointVector::Zero();
  tau[2] = std::numeric_limits<double>::quiet_NaN();
  limiter.Apply(m.q_nominal, JointVector::Zero(), &tau, nullptr);
  EXPECT_EQ(tau[2], 0.0);
}

TEST(JointLimitsTest, DoesNotAllocate) {
  const model::RobotModel& m = test::Humanoid();
  const JointLimiter limiter(m, LimitsConfig{});
  LimitsReport report;
  JointVector tau = JointVector::Constant(40.0);
  int saturated = 0;
  hector::test::AllocCounter counter;
  for (int i = 0; i < 1000; ++i) {
    tau.setConstant(40.0 + i * 0.01);
    limiter.Apply(m.q_nominal, JointVector::Zero(), &tau, &report);
    saturated += report.num_saturated;
  }
  EXPECT_EQ(counter.count(), 0);
  EXPECT_GT(saturated, 0);
}

}  // namespace
}  // namespace hector::control

// The robot-side safety layer (hw/robot_safety.h): the watchdog in robot ticks, rejected
// commands (non-finite, gains, peak torque, position targets), the per-tick position and
// speed guards and the way back from a latched watchdog damping.
#include "hector/hw/robot_safety.h"

#include <gtest/gtest.h>

#include <limits>

namespace hector::hw {
namespace {

constexpr int kJoints = 10;
constexpr double kTick = 0.001;

std::array<JointSafetyLimits, kMaxJoints> Limits() {
  std::array<JointSafetyLimits, kMaxJoints> l{};
  for (auto& j : l) j = JointSafetyLimits{-1.0, 1.0, 20.0, 30.0};
  return l;
}

robot::JointCommand Torque(double tau) {
  robot::JointCommand c;
  c.tau_ff.head(kJoints).setConstant(tau);
  return c;
}

struct Fixture {
  RobotSafety safety{RobotSafetyConfig{}, kJoints, Limits(), kTick};
  JointVector q = JointVector::Zero(), qd = JointVector::Zero();
  robot::JointCommand out;
  void Tick() { safety.Apply(q, qd, &out); }
};

TEST(RobotSafetyTest, DampsBeforeTheFirstCommandThenAppliesIt) {
  Fixture f;
  f.Tick();
  EXPECT_EQ(f.safety.applied_mode(), CommandMode::kDamping);
  EXPECT_EQ(f.out.tau_ff.norm(), 0.0);
  EXPECT_EQ(f.out.kd(0), RobotSafetyConfig{}.damping_kd);
  EXPECT_EQ(f.safety.OnCommand(Torque(5.0), CommandMode::kNormal), CommandCheck::kOk);
  f.Tick();
  EXPECT_EQ(f.safety.applied_mode(), CommandMode::kNormal);
  EXPECT_EQ(f.out.tau_ff(3), 5.0);
  EXPECT_EQ(f.out.kd(3), 0.0);
  EXPECT_FALSE(f.safety.status().damping_active);
}

TEST(RobotSafetyTest, WatchdogTripsAfterItsTimeInTicksAndLatches) {
  Fixture f;
  f.safety.OnCommand(Torque(5.0), CommandMode::kNormal);
  f.Tick();
  // commands stop: the held command is applied for 9 ticks, the 10th (10 ms) damps
  const int watchdog_ticks = 10;
  for (int i = 1; i < watchdog_ticks; ++i) {
    f.Tick();
    EXPECT_EQ(f.out.tau_ff(0), 5.0) << "tick " << i << " without a command: held";
  }
  f.Tick();
  EXPECT_TRUE(f.safety.status().watchdog_tripped);
  EXPECT_TRUE(f.safety.status().damping_active);
  EXPECT_EQ(f.safety.status().watchdog_trips, 1u);
  EXPECT_EQ(f.out.tau_ff.norm(), 0.0);
  // commands again: still damping (latched) until a reset request
  f.safety.OnCommand(Torque(5.0), CommandMode::kNormal);
  f.Tick();
  EXPECT_EQ(f.safety.applied_mode(), CommandMode::kDamping);
  f.safety.OnCommand(Torque(5.0), CommandMode::kResetRequest);
  f.Tick();
  EXPECT_EQ(f.safety.applied_mode(), CommandMode::kPassive);
  EXPECT_EQ(f.out.tau_ff.norm() + f.out.kd.norm() + f.out.kp.norm(), 0.0);
  EXPECT_FALSE(f.safety.status().watchdog_tripped);
  f.safety.OnCommand(Torque(4.0), CommandMode::kNormal);
  f.Tick();
  EXPECT_EQ(f.safety.applied_mode(), CommandMode::kNormal);
  EXPECT_EQ(f.out.tau_ff(0), 4.0);
  EXPECT_EQ(f.safety.status().watchdog_trips, 1u);
}

TEST(RobotSafetyTest, RejectsBadCommandsWholeAndHoldsTheLastGoodOne) {
  Fixture f;
  f.safety.OnCommand(Torque(5.0), CommandMode::kNormal);
  f.Tick();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  robot::JointCommand bad = Torque(1.0);
  bad.tau_ff(2) = nan;
  EXPECT_EQ(f.safety.OnCommand(bad, CommandMode::kNormal), CommandCheck::kNonFinite);
  bad = Torque(1.0);
  bad.kd(7) = inf;
  EXPECT_EQ(f.safety.OnCommand(bad, CommandMode::kNormal), CommandCheck::kNonFinite);
  bad = Torque(1.0);
  bad.kp(1) = -1.0;
  EXPECT_EQ(f.safety.OnCommand(bad, CommandMode::kNormal), CommandCheck::kBadGain);
  bad = Torque(1.0);
  bad.kp(1) = 1e6;
  EXPECT_EQ(f.safety.OnCommand(bad, CommandMode::kNormal), CommandCheck::kBadGain);
  bad = Torque(30.5);
  EXPECT_EQ(f.safety.OnCommand(bad, CommandMode::kNormal), CommandCheck::kTorqueLimit);
  bad = Torque(1.0);
  bad.kp(4) = 100.0;
  bad.q_des(4) = 1.2;
  EXPECT_EQ(f.safety.OnCommand(bad, CommandMode::kNormal), CommandCheck::kPositionLimit);
  // a position target outside the range without a position gain is harmless
  bad.kp(4) = 0.0;
  EXPECT_EQ(CheckCommand(bad, kJoints, Limits(), RobotSafetyConfig{}), CommandCheck::kOk);
  f.Tick();
  EXPECT_EQ(f.safety.status().rejected_commands, 6u);
  EXPECT_TRUE(f.safety.status().command_rejected);
  EXPECT_TRUE(f.out.tau_ff.allFinite());
  EXPECT_EQ(f.out.tau_ff(2), 5.0) << "the last valid command is held";
  // slots beyond num_joints are not checked (the wire carries 16)
  robot::JointCommand tail = Torque(1.0);
  tail.tau_ff(kMaxJoints - 1) = nan;
  EXPECT_EQ(f.safety.OnCommand(tail, CommandMode::kNormal), CommandCheck::kOk);
  // rejected commands do not feed the watchdog
  for (int i = 0; i < 12; ++i) {
    f.safety.OnCommand(Torque(100.0), CommandMode::kNormal);
    f.Tick();
  }
  EXPECT_TRUE(f.safety.status().watchdog_tripped);
}

TEST(RobotSafetyTest, NoTorquePushesAJointFurtherOutOfItsRangeOrSpeed) {
  Fixture f;
  robot::JointCommand c = Torque(10.0);
  c.tau_ff(1) = -10.0;
  f.safety.OnCommand(c, CommandMode::kNormal);
  f.q(0) = 1.06;   // beyond q_max + margin, pushed further out (+)
  f.q(1) = 1.06;   // beyond q_max + margin, pulled back in (-): kept
  f.qd(2) = 22.5;  // beyond the peak speed + 10 %, accelerated further (+)
  f.q(4) = 1.04;   // beyond q_max, within the margin: the end stop's business
  f.qd(6) = 21.5;  // beyond the peak speed, within the margin: the envelope's
  f.Tick();
  EXPECT_TRUE(f.safety.status().limit_clamped);
  EXPECT_EQ(f.safety.status().clamped_commands, 1u);
  EXPECT_EQ(f.out.tau_ff(0), 0.0);
  EXPECT_GT(f.out.kd(0), 0.0);
  EXPECT_EQ(f.out.tau_ff(1), -10.0);
  EXPECT_EQ(f.out.tau_ff(2), 0.0);
  EXPECT_EQ(f.out.tau_ff(3), 10.0);
  EXPECT_EQ(f.out.tau_ff(4), 10.0);
  EXPECT_EQ(f.out.tau_ff(6), 10.0);
  // a PD term counts too: kp pulling beyond q_min
  robot::JointCommand pd;
  pd.kp.head(kJoints).setConstant(50.0);
  pd.q_des.head(kJoints).setConstant(-0.9);
  f.safety.OnCommand(pd, CommandMode::kNormal);
  f.q.setZero();
  f.qd.setZero();
  f.q(5) = -1.1;  // beyond q_min; the PD pulls it back (+): kept
  f.Tick();
  EXPECT_FALSE(f.safety.status().limit_clamped);
  EXPECT_EQ(f.out.kp(5), 50.0);
}

TEST(RobotSafetyTest, DampingAndPassiveModesCarryNoCommandTorque) {
  Fixture f;
  robot::JointCommand nan_values = Torque(std::numeric_limits<double>::quiet_NaN());
  EXPECT_EQ(f.safety.OnCommand(nan_values, CommandMode::kDamping), CommandCheck::kOk);
  f.Tick();
  EXPECT_EQ(f.safety.applied_mode(), CommandMode::kDamping);
  EXPECT_TRUE(f.out.tau_ff.allFinite());
  EXPECT_EQ(f.out.tau_ff.norm(), 0.0);
  f.safety.OnCommand(nan_values, CommandMode::kPassive);
  f.Tick();
  EXPECT_EQ(f.safety.applied_mode(), CommandMode::kPassive);
  EXPECT_EQ(f.out.kd.norm(), 0.0);
}

}  // namespace
}  // namespace hector::hw

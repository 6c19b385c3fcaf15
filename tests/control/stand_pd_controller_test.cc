#include "hector/control/stand_pd_controller.h"

#include <gtest/gtest.h>

#include "common/alloc_counter.h"
#include "hector/common/error.h"

namespace hector::control {
namespace {

// a stand pose and a start pose that differ in every joint
JointVector StandPose() { return JointVector::LinSpaced(-0.8, 0.7); }
JointVector StartPose() { return JointVector::LinSpaced(0.3, -0.2); }

robot::Sensors At(double t, const JointVector& q) {
  robot::Sensors s;
  s.time = t;
  s.num_joints = kMaxJoints;
  s.joints.q = q;
  return s;
}

TEST(StandPdControllerTest, StartsAtTheMeasuredPoseWithLegAndArmGains) {
  StandPdConfig config;
  config.kp_leg = 300.0;
  config.kd_leg = 6.0;
  config.kp_arm = 30.0;
  config.kd_arm = 0.5;
  StandPdController controller(StandPose(), kMaxJoints, config);
  robot::JointCommand command;
  command.tau_ff.setConstant(7.0);  // stale values are overwritten
  command.qd_des.setConstant(7.0);
  controller.Compute(At(2.0, StartPose()), &command);
  // no jump at the start: the target is where the joints are
  EXPECT_TRUE(command.q_des.isApprox(StartPose(), 1e-15));
  EXPECT_TRUE(command.tau_ff.isZero());
  EXPECT_TRUE(command.qd_des.isZero());
  for (int j = 0; j < kMaxJoints; ++j) {
    const bool leg = j < kLegJointsTotal;
    EXPECT_DOUBLE_EQ(command.kp(j), leg ? 300.0 : 30.0) << j;
    EXPECT_DOUBLE_EQ(command.kd(j), leg ? 6.0 : 0.5) << j;
  }
}

TEST(StandPdControllerTest, RampsSmoothlyToTheStandPoseAndHoldsIt) {
  StandPdConfig config;
  config.ramp_time = 2.0;
  StandPdController controller(StandPose(), kMaxJoints, config);
  robot::JointCommand command;
  const double t0 = 1.0;  // the ramp starts at the first tick, not at t = 0
  controller.Compute(At(t0, StartPose()), &command);
  const JointVector delta = StandPose() - StartPose();
  // the joints move meanwhile; the ramp runs from the pose measured at the start
  const JointVector moving = StartPose() + JointVector::Constant(0.05);
  double previous = 0.0;
  for (int i = 1; i <= 20; ++i) {
    const double t = t0 + 0.1 * i;
    controller.Compute(At(t, moving), &command);
    // q_des = q_start + s (q_stand - q_start), s the same for every joint
    const JointVector progress = (command.q_des - StartPose()).cwiseQuotient(delta);
    const double s = progress(0);
    EXPECT_NEAR(progress.maxCoeff() - progress.minCoeff(), 0.0, 1e-12) << t;
    EXPECT_GE(s, previous) << t;  // monotone
    previous = s;
    if (i == 10) {
      EXPECT_NEAR(s, 0.5, 1e-12);  // the cosine ramp is half way at half time
    }
  }
  EXPECT_NEAR(previous, 1.0, 1e-12);
  // the cosine ramp starts with zero slope: after 1 % of the ramp it has made less than a
  // tenth of a linear ramp's progress
  controller = StandPdController(StandPose(), kMaxJoints, config);
  controller.Compute(At(0.0, StartPose()), &command);
  controller.Compute(At(0.02, StartPose()), &command);
  const double early = ((command.q_des - StartPose()).cwiseQuotient(delta))(0);
  EXPECT_GT(early, 0.0);
  EXPECT_LT(early, 0.1 * 0.02 / config.ramp_time);
  // after the ramp: the stand pose, held
  for (double t : {3.0, 10.0, 100.0}) {
    controller.Compute(At(t, moving), &command);
    EXPECT_TRUE(command.q_des.isApprox(StandPose(), 1e-14)) << t;
  }
}

TEST(StandPdControllerTest, ZeroRampTimeHoldsTheStandPoseAtOnce) {
  StandPdConfig config;
  config.ramp_time = 0.0;
  StandPdController controller(StandPose(), kMaxJoints, config);
  robot::JointCommand command;
  controller.Compute(At(0.0, StartPose()), &command);
  EXPECT_TRUE(command.q_des.isApprox(StandPose(), 1e-15));
}

TEST(StandPdControllerTest, BipedLeavesTheArmSlotsUnactuated) {
  StandPdController controller(StandPose(), kLegJointsTotal, StandPdConfig{});
  robot::JointCommand command;
  command.kp.setConstant(1.0);
  command.q_des.setConstant(1.0);
  controller.Compute(At(0.0, StartPose()), &command);
  for (int j = kLegJointsTotal; j < kMaxJoints; ++j) {
    EXPECT_EQ(command.kp(j), 0.0) << j;
    EXPECT_EQ(command.kd(j), 0.0) << j;
    EXPECT_EQ(command.q_des(j), 0.0) << j;
  }
  EXPECT_GT(command.kp.head<kLegJointsTotal>().minCoeff(), 0.0);
}

TEST(StandPdControllerTest, OtherJointCountsAreABug) {
  EXPECT_THROW(StandPdController(StandPose(), 12, StandPdConfig{}), InvariantError);
}

TEST(StandPdControllerTest, ComputeDoesNotAllocate) {
  StandPdController controller(StandPose(), kMaxJoints, StandPdConfig{});
  robot::JointCommand command;
  robot::Sensors sensors = At(0.0, StartPose());
  hector::test::AllocCounter counter;
  for (int i = 0; i < 1000; ++i) {
    sensors.time = 0.001 * i;
    controller.Compute(sensors, &command);
  }
  EXPECT_EQ(counter.count(), 0);
}

}  // namespace
}  // namespace hector::control

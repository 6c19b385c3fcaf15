#include "hector/control/swing_leg.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/alloc_counter.h"
#include "control/control_test_util.h"
#include "hector/common/rotation.h"
#include "hector/control/chain_gravity.h"
#include "hector/model/leg_motion.h"

namespace hector::control {
namespace {

constexpr double kT = 0.2;  // s, swing and stance duration of the default walk

TEST(SwingTrajectoryTest, EndpointsApexAndZeroEndVelocities) {
  const Vec3 p0(0.1, 0.2, 0.0);
  const Vec3 pf(0.3, 0.15, 0.05);
  Vec3 p, v;
  EvaluateSwingTrajectory(p0, pf, 0.1, 0.0, kT, &p, &v);
  EXPECT_LT((p - p0).norm(), 1e-12);
  EXPECT_LT(v.norm(), 1e-12);
  EvaluateSwingTrajectory(p0, pf, 0.1, 1.0, kT, &p, &v);
  EXPECT_LT((p - pf).norm(), 1e-12);
  EXPECT_LT(v.norm(), 1e-12);
  EvaluateSwingTrajectory(p0, pf, 0.1, 0.5, kT, &p, &v);
  EXPECT_NEAR(p.z(), 0.15, 1e-12);  // max(z0, zf) + apex
  EXPECT_NEAR(v.z(), 0.0, 1e-12);
  EXPECT_LT((p.head<2>() - 0.5 * (p0 + pf).head<2>()).norm(), 1e-12);
  // outside [0, 1] it stays at the ends
  EvaluateSwingTrajectory(p0, pf, 0.1, 1.3, kT, &p, &v);
  EXPECT_LT((p - pf).norm(), 1e-12);
}

TEST(SwingTrajectoryTest, ContinuousWithVelocityMatchingFiniteDifferences) {
  const Vec3 p0(0.0, 0.1, 0.02);
  const Vec3 pf(0.25, 0.12, -0.01);
  const int n = 2000;
  Vec3 p_prev, v_prev;
  EvaluateSwingTrajectory(p0, pf, 0.12, 0.0, kT, &p_prev, &v_prev);
  double max_jump = 0.0;
  double max_dv = 0.0;
  double z_max = -1.0;
  for (int i = 1; i <= n; ++i) {
    const double s = static_cast<double>(i) / n;
    Vec3 p, v, p_plus, v_plus, p_minus, v_minus;
    EvaluateSwingTrajectory(p0, pf, 0.12, s, kT, &p, &v);
    max_jump = std::max(max_jump, (p - p_prev).norm());
    max_dv = std::max(max_dv, (v - v_prev).norm());
    z_max = std::max(z_max, p.z());
    // velocity = dp/ds / T
    const double h = 1e-6;
    if (s > h && s < 1.0 - h) {
      EvaluateSwingTrajectory(p0, pf, 0.12, s + h, kT, &p_plus, &v_plus);
      EvaluateSwingTrajectory(p0, pf, 0.12, s - h, kT, &p_minus, &v_minus);
      EXPECT_LT(((p_plus - p_minus) / (2 * h * kT) - v).norm(), 1e-5) << s;
    }
    p_prev = p;
    v_prev = v;
  }
  // 0.1 ms steps: positions and velocities move by tiny amounts (no jumps, incl. the apex)
  EXPECT_LT(max_jump, 5e-4);
  EXPECT_LT(max_dv, 0.02);
  EXPECT_NEAR(z_max, 0.14, 1e-6);
}

TEST(SwingTrajectoryTest, AccelerationIsTheDerivativeOfTheVelocity) {
  const Vec3 p0(0.0, 0.1, 0.02);
  const Vec3 pf(0.25, 0.12, -0.01);
  const double h = 1e-6;
  for (int i = 1; i < 200; ++i) {
    const double s = i / 200.0;
    if (std::abs(s - 0.5) < 2 * h) continue;  // the apex joins two halves
    Vec3 p, v_plus, v_minus;
    EvaluateSwingTrajectory(p0, pf, 0.12, s + h, kT, &p, &v_plus);
    EvaluateSwingTrajectory(p0, pf, 0.12, s - h, kT, &p, &v_minus);
    const Vec3 a = EvaluateSwingAcceleration(p0, pf, 0.12, s, kT);
    EXPECT_LT(((v_plus - v_minus) / (2 * h * kT) - a).norm(), 1e-3 * (1.0 + a.norm())) << s;
  }
  // at rest at both ends, and nothing outside the swing
  EXPECT_LT(EvaluateSwingAcceleration(p0, pf, 0.12, 0.0, kT).norm(), 1e-12);
  EXPECT_LT(EvaluateSwingAcceleration(p0, pf, 0.12, 1.0, kT).norm(), 1e-12);
  EXPECT_EQ(EvaluateSwingAcceleration(p0, pf, 0.12, 1.5, kT), Vec3::Zero());
  // the blend's second derivative: 60 s (1 - s) (1 - 2 s)
  EXPECT_NEAR(SwingBlendAccel(0.25), 60 * 0.25 * 0.75 * 0.5, 1e-12);
  EXPECT_NEAR(SwingBlendAccel(0.5), 0.0, 1e-12);
}

TEST(SwingTrajectoryTest, BlendIsSmoothstepOfOrderFive) {
  EXPECT_EQ(SwingBlend(0.0), 0.0);
  EXPECT_EQ(SwingBlend(1.0), 1.0);
  EXPECT_NEAR(SwingBlend(0.5), 0.5, 1e-15);
  EXPECT_EQ(SwingBlendRate(0.0), 0.0);
  EXPECT_EQ(SwingBlendRate(1.0), 0.0);
  EXPECT_NEAR(SwingBlendRate(0.5), 1.875, 1e-12);
}

FootholdInput StandingStill() {
  FootholdInput in;
  in.p_WB = Vec3(1.0, 2.0, 0.59);
  in.yaw = 0.0;
  in.time_to_touchdown = 0.1;
  in.stance_duration = kT;
  in.ground_height = 0.03;
  return in;
}

TEST(RaibertFootholdTest, ZeroSpeedLandsUnderTheHip) {
  SwingConfig c;
  const Vec2 hip(0.0, 0.1);
  FootholdInput in = StandingStill();
  Vec3 p = RaibertFoothold(c, kLeft, hip, in);
  EXPECT_NEAR(p.x(), 1.0, 1e-12);
  EXPECT_NEAR(p.y(), 2.1, 1e-12);
  EXPECT_NEAR(p.z(), 0.03, 1e-12);  // the stance foot's height, not 0
  // turned trunk: the hip offset turns with it
  in.yaw = M_PI / 2;
  p = RaibertFoothold(c, kRight, Vec2(0.0, -0.1), in);
  EXPECT_NEAR(p.x(), 1.1, 1e-12);
  EXPECT_NEAR(p.y(), 2.0, 1e-12);
}

TEST(RaibertFootholdTest, ForwardSpeedLandsAhead) {
  SwingConfig c;
  const Vec2 hip(0.0, 0.1);
  FootholdInput in = StandingStill();
  in.v_W = Vec3(0.5, 0.0, 0.0);
  in.v_cmd_Y = Vec2(0.5, 0.0);
  const Vec3 p = RaibertFoothold(c, kLeft, hip, in);
  // trunk moves 0.5 x 0.1 until touchdown, plus v T_stance / 2 = 0.05
  EXPECT_NEAR(p.x(), 1.0 + 0.05 + 0.05, 1e-12);
  EXPECT_NEAR(p.y(), 2.1, 1e-12);
  // the same in a yawed frame: ahead along the heading
  in.yaw = 0.7;
  in.v_W = Vec3(0.5 * std::cos(0.7), 0.5 * std::sin(0.7), 0.0);
  const Vec3 q = RaibertFoothold(c, kLeft, hip, in);
  const Vec2 rel = RotZ(0.7).topLeftCorner<2, 2>().transpose() * (q - in.p_WB).head<2>();
  EXPECT_NEAR(rel.x(), 0.1, 1e-12);
  EXPECT_NEAR(rel.y(), 0.1, 1e-12);
}

TEST(RaibertFootholdTest, FeedbackSignStepsIntoTheVelocityError) {
  SwingConfig c;
  c.k_c = 0.08;
  const Vec2 hip(0.0, 0.1);
  FootholdInput in = StandingStill();
  in.v_cmd_Y = Vec2(0.3, 0.0);
  in.v_W = Vec3(0.3, 0.0, 0.0);
  const double x_nominal = RaibertFoothold(c, kLeft, hip, in).x();
  // faster than commanded: step further ahead (to brake); slower: step less far
  in.v_W = Vec3(0.5, 0.0, 0.0);
  const double x_fast = RaibertFoothold(c, kLeft, hip, in).x();
  EXPECT_NEAR(x_fast - x_nominal, 0.2 * kT / 2 + 0.08 * 0.2, 1e-12);
  in.v_W = Vec3(0.1, 0.0, 0.0);
  EXPECT_LT(RaibertFoothold(c, kLeft, hip, in).x(), x_nominal);
  // a lateral push to the right: the right foot steps out further
  in.v_W = Vec3(0.3, -0.4, 0.0);
  EXPECT_LT(RaibertFoothold(c, kRight, Vec2(0.0, -0.1), in).y(), 2.0 - 0.1 - 0.04);
}

TEST(RaibertFootholdTest, ClampsToAReachableStepAndNeverCrosses) {
  SwingConfig c;
  c.max_step_x = 0.2;
  c.max_step_y = 0.1;
  c.min_foot_width = 0.05;
  const Vec2 hip(0.0, 0.1);
  FootholdInput in = StandingStill();
  in.v_W = Vec3(5.0, 0.0, 0.0);
  EXPECT_NEAR(RaibertFoothold(c, kLeft, hip, in).x(), 1.2, 1e-12);
  in.v_W = Vec3(-5.0, 0.0, 0.0);
  EXPECT_NEAR(RaibertFoothold(c, kLeft, hip, in).x(), 0.8, 1e-12);
  // a large leftward velocity error would put the right foot left of the centre line
  in.v_W = Vec3(0.0, 3.0, 0.0);
  EXPECT_NEAR(RaibertFoothold(c, kLeft, hip, in).y(), 2.2, 1e-12);
  EXPECT_NEAR(RaibertFoothold(c, kRight, Vec2(0.0, -0.1), in).y(), 2.0 - 0.05, 1e-12);
}

// capture-point foothold: stance (right) foot at y = -0.09, CoM 0.46 m above it
FootholdInput CaptureInput() {
  FootholdInput in;
  in.p_WB = Vec3(0.0, 0.0, 0.59);
  in.p_WC = Vec3(0.0, 0.0, 0.46);
  in.p_WS = Vec3(0.0, -0.09, 0.0);
  in.time_to_touchdown = 0.1;
  in.stance_duration = kT;
  in.step_duration = kT;
  return in;
}

TEST(CaptureFootholdTest, StepsOutwardWithTheLateralVelocityAndNeverCrosses) {
  SwingConfig c;
  const Vec2 hip(0.0, 0.09);
  FootholdInput in = CaptureInput();
  double y_prev = -1e9;
  for (double vy : {-0.6, -0.2, 0.0, 0.2, 0.6}) {
    in.v_W = Vec3(0.0, vy, 0.0);
    const Vec3 p = CaptureFoothold(c, kLeft, hip, in);
    // on the left of the stance foot by [min_step_width, max_step_width]
    EXPECT_GE(p.y() - in.p_WS.y(), c.min_step_width - 1e-12);
    EXPECT_LE(p.y() - in.p_WS.y(), c.max_step_width + 1e-12);
    EXPECT_GE(p.y(), y_prev - 1e-12);  // monotonic in the lateral velocity
    EXPECT_NEAR(p.z(), in.ground_height, 1e-12);
    y_prev = p.y();
  }
  // mirrored for the right leg about the stance foot on the left
  in.p_WS = Vec3(0.0, 0.09, 0.0);
  in.v_W = Vec3(0.0, 0.6, 0.0);
  EXPECT_LE(CaptureFoothold(c, kRight, Vec2(0.0, -0.09), in).y(), 0.09 - c.min_step_width);
}

TEST(CaptureFootholdTest, RecoveryLimitsWidenTheStepAndBoundItsLength) {
  SwingConfig c;
  FootholdInput in = CaptureInput();
  in.v_W = Vec3(0.0, 1.5, 0.0);  // far outward: the walking limit binds
  const Vec2 hip(0.0, 0.09);
  const double walking = CaptureFoothold(c, kLeft, hip, in).y() - in.p_WS.y();
  EXPECT_NEAR(walking, c.max_step_width, 1e-12);
  // the recovery's own lateral limit
  in.max_step_width = 0.7;
  const Vec3 wide = CaptureFoothold(c, kLeft, hip, in);
  EXPECT_GT(wide.y() - in.p_WS.y(), c.max_step_width + 0.1);
  EXPECT_LE(wide.y() - in.p_WS.y(), 0.7 + 1e-12);
  // a length limit: lateral <= sqrt(L^2 - dx^2) with the forward distance dx from the stance foot
  in.max_step_length = 0.5;
  in.v_W = Vec3(-1.0, 1.5, 0.0);
  const Vec3 diag = CaptureFoothold(c, kLeft, hip, in);
  const Vec2 d = diag.head<2>() - in.p_WS.head<2>();
  EXPECT_LT(d.x(), -0.1);
  EXPECT_NEAR(d.norm(), 0.5, 1e-9);
  // never below min_step_width, even when the forward distance alone exceeds the length (CoM
  // over the stance foot, so that the centre-line distance min_foot_width does not bind)
  in.max_step_length = 0.05;
  in.p_WC.y() = in.p_WS.y();
  EXPECT_NEAR(CaptureFoothold(c, kLeft, hip, in).y() - in.p_WS.y(), c.min_step_width, 1e-12);
  // no limit given (the defaults): the walking width
  FootholdInput walk = CaptureInput();
  walk.v_W = Vec3(-1.0, 1.5, 0.0);
  EXPECT_NEAR(CaptureFoothold(c, kLeft, hip, walk).y() - walk.p_WS.y(), c.max_step_width, 1e-12);
}

TEST(CaptureFootholdTest, ForwardSpeedLandsAheadOfTheCom) {
  SwingConfig c;
  FootholdInput in = CaptureInput();
  in.v_W = Vec3(0.5, 0.0, 0.0);
  in.v_cmd_Y = Vec2(0.5, 0.0);
  const Vec3 p = CaptureFoothold(c, kLeft, Vec2(0.0, 0.09), in);
  // CoM at touchdown 0.05 ahead, plus v T_stance / 2 = 0.05
  EXPECT_NEAR(p.x(), 0.1, 1e-12);
}

TEST(RaibertFootholdTest, TouchdownYawAimsAtMidStance) {
  // 2 rad/s, 0.1 s to touchdown, 0.2 s stance: 2 x (0.1 + 0.1)
  EXPECT_NEAR(TouchdownYaw(0.3, 2.0, 0.1, 0.2), 0.7, 1e-12);
}

// a swing leg at the nominal stance pose, trunk level at the origin
SwingInput NominalSwingInput(const model::RobotModel& m, int leg) {
  SwingInput in;
  in.base.p_WB = Vec3(0.0, 0.0, 0.59);
  in.q = model::LegJointsOf(m.q_nominal, leg);
  in.swing_phase = 0.0;
  in.swing_duration = kT;
  in.stance_duration = kT;
  in.time_to_touchdown = kT;
  return in;
}

TEST(SwingLegTest, StartsAtTheFootAndMapsTheForceThroughTheJacobian) {
  const model::RobotModel& m = test::Humanoid();
  SwingConfig c;
  c.gravity_compensation = false;
  c.inertia_feedforward = false;  // the PD alone (the feed-forward has its own test)
  SwingLeg swing(m, kLeft, c);
  SwingInput in = NominalSwingInput(m, kLeft);
  model::LegKinematics kin;
  model::ComputeLegKinematics(m, kLeft, in.q, in.base.p_WB, in.base.R_WB, &kin);
  in.ground_height = kin.p_WE.z();
  SwingOutput out;
  swing.Compute(in, &out);
  // phase 0: target = the foot, so no force; flat foot at the trunk's yaw: no moment
  EXPECT_LT((out.p_des_W - kin.p_WE).norm(), 1e-12);
  EXPECT_LT(out.F_W.norm(), 1e-9);
  EXPECT_LT(out.tau.norm(), 1e-6);
  // later in the swing: tau = J_v^T F + J_w^T R_WF M_F (no minus)
  in.swing_phase = 0.3;
  in.time_to_touchdown = 0.7 * kT;
  swing.Compute(in, &out);
  EXPECT_GT(out.p_des_W.z(), kin.p_WE.z() + 0.05);
  EXPECT_GT(out.F_W.z(), 0.0);  // lift
  const Vec5 expected = kin.J_W.topRows<3>().transpose() * out.F_W +
                        kin.J_W.bottomRows<3>().transpose() * (kin.R_WE * out.M_F);
  EXPECT_LT((out.tau - expected).norm(), 1e-9);
  EXPECT_EQ(out.M_F.x(), 0.0);
  // a small joint step along tau moves the foot towards the target
  SwingInput moved = in;
  moved.q = in.q + 1e-4 * out.tau;
  model::LegKinematics kin2;
  model::ComputeLegKinematics(m, kLeft, moved.q, in.base.p_WB, in.base.R_WB, &kin2);
  EXPECT_LT((kin2.p_WE - out.p_des_W).norm(), (kin.p_WE - out.p_des_W).norm());
}

TEST(SwingLegTest, FootYawAndPitchErrorsAreCorrected) {
  const model::RobotModel& m = test::Humanoid();
  SwingConfig c;
  c.gravity_compensation = false;
  c.kp.setZero();
  c.kd.setZero();
  SwingLeg swing(m, kRight, c);
  SwingInput in = NominalSwingInput(m, kRight);
  in.swing_phase = 0.5;
  in.yaw_rate_cmd = 2.0;  // touchdown yaw ahead of the foot's liftoff yaw
  SwingOutput out;
  swing.Reset();
  SwingInput start = in;
  start.swing_phase = 0.0;
  swing.Compute(start, &out);
  swing.Compute(in, &out);
  EXPECT_GT(out.yaw_des, 0.0);
  EXPECT_GT(out.M_F.z(), 0.0);  // turn the foot left, towards yaw_des
  // toe pointing down (ankle pitched positive): a pitch moment brings it back
  in.q(model::kAnkle) += 0.2;
  swing.Compute(in, &out);
  EXPECT_LT(out.M_F.y(), 0.0);
}

TEST(SwingLegTest, RePlannedTargetIsContinuous) {
  const model::RobotModel& m = test::Humanoid();
  SwingLeg swing(m, kLeft, SwingConfig{});
  SwingInput in = NominalSwingInput(m, kLeft);
  SwingOutput out;
  Vec3 last = Vec3::Zero();
  double max_jump = 0.0;
  const int ticks = static_cast<int>(std::lround(kT / 1e-3));
  for (int i = 0; i <= ticks; ++i) {
    const double t = i * 1e-3;
    in.swing_phase = t / kT;
    in.time_to_touchdown = kT - t;
    // the measured velocity keeps changing, so does the foothold
    in.v_com_W = Vec3(0.4 * std::sin(20 * t), 0.2 * std::cos(15 * t), 0.0);
    in.v_cmd_Y = Vec2(0.3, 0.0);
    in.base.p_WB.x() = 0.3 * t;
    swing.Compute(in, &out);
    if (i > 0) max_jump = std::max(max_jump, (out.p_des_W - last).norm());
    last = out.p_des_W;
  }
  EXPECT_LT(max_jump, 4e-3);  // m per 1 ms tick
  EXPECT_LT((last - out.foothold_W).norm(), 1e-9);  // ends on the latest foothold
}

TEST(SwingLegTest, NewSwingStartsWhenThePhaseWraps) {
  const model::RobotModel& m = test::Humanoid();
  SwingLeg swing(m, kLeft, SwingConfig{});
  SwingInput in = NominalSwingInput(m, kLeft);
  SwingOutput out;
  in.swing_phase = 0.6;  // picked up mid-swing: starts at the foot, not at a jump
  swing.Compute(in, &out);
  EXPECT_LT((out.p_des_W - out.p_WF).norm(), 1e-12);
  in.swing_phase = 0.8;
  swing.Compute(in, &out);
  in.base.p_WB.x() += 0.1;
  in.swing_phase = 0.05;  // the next swing
  swing.Compute(in, &out);
  EXPECT_LT((swing.liftoff_W() - out.p_WF).norm(), 1e-12);
}

TEST(SwingLegTest, ComputeDoesNotAllocate) {
  const model::RobotModel& m = test::Humanoid();
  SwingLeg swing(m, kRight, SwingConfig{});
  SwingInput in = NominalSwingInput(m, kRight);
  SwingOutput out;
  double sum = 0.0;
  hector::test::AllocCounter counter;
  for (int i = 0; i < 1000; ++i) {
    in.swing_phase = (i % 200) / 200.0;
    in.time_to_touchdown = kT * (1.0 - in.swing_phase);
    in.yaw_rate_cmd = 0.5;
    swing.Compute(in, &out);
    sum += out.tau.sum();
  }
  EXPECT_EQ(counter.count(), 0);
  EXPECT_NE(sum, 0.0);
}

// the inertia feed-forward adds M_leg(q) qdd of the planned acceleration: the difference of
// two swings with and without it, at a point of the swing with acceleration
TEST(SwingLegTest, InertiaFeedForwardIsTheLegsMassMatrixWithRotorsTimesThePlannedAcceleration) {
  const model::RobotModel& m = test::Humanoid();
  SwingConfig with;
  with.gravity_compensation = false;
  SwingConfig without = with;
  without.inertia_feedforward = false;
  SwingLeg a(m, kLeft, with), b(m, kLeft, without);
  SwingInput in = NominalSwingInput(m, kLeft);
  in.yaw_rate_cmd = 1.5;  // the foot also turns
  SwingOutput oa, ob;
  a.Compute(in, &oa);
  b.Compute(in, &ob);
  in.swing_phase = 0.2;
  in.time_to_touchdown = 0.8 * kT;
  a.Compute(in, &oa);
  b.Compute(in, &ob);
  // the same plan: the phase within the swing and its duration as the controller sees them
  const double s = 0.2, duration = in.swing_duration;
  const Vec3 a_W = EvaluateSwingAcceleration(a.liftoff_W(), oa.foothold_W, with.apex_height, s,
                                             duration);
  const double dyaw = WrapAngle(oa.touchdown_yaw - a.liftoff_yaw());
  const double yaw_accel = dyaw * SwingBlendAccel(s) / (duration * duration);
  const Mat3 R_BW = in.base.R_WB.transpose();
  const Vec5 qdd = model::LegJointAccelerations(m, kLeft, in.q, R_BW * a_W,
                                                R_BW * Vec3(0.0, 0.0, yaw_accel));
  // the links' mass matrix plus each joint's reflected rotor inertia (the MJCF armature)
  Eigen::Matrix<double, kLegJoints, kLegJoints> M = model::LegMassMatrix(m, kLeft, in.q);
  for (int j = 0; j < kLegJoints; ++j) M(j, j) += m.legs[kLeft].links[j].limits.armature;
  EXPECT_GT(m.legs[kLeft].links[0].limits.armature, 0.0);
  const Vec5 expected = M * qdd;
  EXPECT_GT(expected.norm(), 0.1);
  EXPECT_LT((oa.tau - ob.tau - expected).norm(), 1e-9 * (1.0 + expected.norm()));
}

}  // namespace
}  // namespace hector::control

namespace hector::control {
namespace {

// rough ground (issue #14): the foothold on the estimated plane, the sole tilted with it, the
// gait's apex, and a late foot reaching down
TEST(SwingLegTest, LandsOnTheGroundPlaneTiltedWithIt) {
  const model::RobotModel& m = test::Humanoid();
  SwingConfig c;
  c.gravity_compensation = false;
  SwingLeg swing(m, kLeft, c);
  SwingInput in = NominalSwingInput(m, kLeft);
  in.v_cmd_Y = Vec2(0.5, 0.0);
  in.v_com_W = Vec3(0.5, 0.0, 0.0);
  GroundPlane plane;
  plane.point_W = Vec3(0.0, 0.0, 0.0);
  plane.gradient = Vec2(0.3, 0.0);  // rising ahead
  in.ground = &plane;
  in.ground_normal_W = plane.Normal();
  SwingOutput out;
  swing.Reset();
  swing.Compute(in, &out);
  // the foothold's height is the plane's at the foothold
  EXPECT_NEAR(out.foothold_W.z(), 0.3 * out.foothold_W.x(), 1e-12);
  EXPECT_GT(out.foothold_W.x(), 0.0);
  // at touchdown the target frame is the plane's: with the foot held level, a pitch moment
  // turns the toe up (negative about the foot's y) towards the slope
  in.swing_phase = 0.999;
  in.time_to_touchdown = 0.0;
  swing.Compute(in, &out);
  EXPECT_LT(out.M_F.y(), 0.0);
  // the same foot on flat ground: no pitch moment to speak of
  SwingLeg flat_swing(m, kLeft, c);
  SwingInput flat = in;
  flat.ground = nullptr;
  flat.ground_normal_W = Vec3::UnitZ();
  flat.swing_phase = 0.0;
  flat_swing.Compute(flat, &out);
  flat.swing_phase = 0.999;
  flat_swing.Compute(flat, &out);
  EXPECT_LT(std::abs(out.M_F.y()), 0.2 * c.kp_orientation * std::atan(0.3));
}

TEST(SwingLegTest, GaitApexAndALateFootReachingDown) {
  const model::RobotModel& m = test::Humanoid();
  SwingConfig c;
  SwingLeg swing(m, kLeft, c);
  SwingInput in = NominalSwingInput(m, kLeft);
  model::LegKinematics kin;
  model::ComputeLegKinematics(m, kLeft, in.q, in.base.p_WB, in.base.R_WB, &kin);
  in.ground_height = kin.p_WE.z();
  SwingOutput out;
  swing.Reset();
  swing.Compute(in, &out);
  // mid-swing the target is the gait's apex above the (level) ends
  in.apex_height = 0.12;
  in.swing_phase = 0.5;
  in.time_to_touchdown = 0.5 * kT;
  swing.Compute(in, &out);
  EXPECT_NEAR(out.p_des_W.z(), kin.p_WE.z() + 0.12, 1e-9);
  // past the scheduled touchdown without contact: the target keeps going down at
  // late_descent_speed, below the expected ground
  in.swing_phase = 1.0;
  in.time_to_touchdown = 0.0;
  in.late_s = 0.05;
  swing.Compute(in, &out);
  EXPECT_NEAR(out.p_des_W.z(), out.foothold_W.z() - c.late_descent_speed * 0.05, 1e-9);
  EXPECT_NEAR(out.v_des_W.z(), -c.late_descent_speed, 1e-12);
}

}  // namespace
}  // namespace hector::control

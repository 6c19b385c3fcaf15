#include "hector/control/payload_estimator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "common/alloc_counter.h"
#include "control/control_test_util.h"
#include "hector/common/rotation.h"
#include "hector/control/chain_gravity.h"

namespace hector::control {
namespace {

constexpr double kDt = 0.001;

// A load of mass m held by both hands of the model at the arms' joint angles q: the hands'
// forces on it (B) split so that their moment about the trunk origin is the load's,
// F_left = alpha m f, F_right = (1 - alpha) m f, and the arm torques that hold them and the
// arm links against the specific force f_B (the arms' static balance,
// tau = g_links(f) + J_v^T F). The load's CoM then lies on the line of action through
// alpha p_left + (1 - alpha) p_right.
struct SyntheticLoad {
  const model::RobotModel* model;
  std::array<Vec3, kNumArms> q;
  Mat3 R_WB = Mat3::Identity();

  // f_B: specific force of the load and the arm links, B
  PayloadEstimatorInput Input(double mass, double alpha, const Vec3& f_B) const {
    PayloadEstimatorInput in;
    in.R_WB = R_WB;
    in.accel_B = f_B;
    const double share[kNumArms] = {alpha, 1.0 - alpha};
    // a rotation whose "up" is f_B scales the model's link gravity to f_B
    const Mat3 R_up =
        Quat::FromTwoVectors(f_B.normalized(), Vec3::UnitZ()).toRotationMatrix();
    for (int arm = 0; arm < kNumArms; ++arm) {
      model::ArmKinematics kin;
      model::ComputeArmKinematics(*model, arm, q[arm], &kin);
      const Vec3 F = share[arm] * mass * f_B;
      in.q[arm] = q[arm];
      in.tau[arm] = f_B.norm() / kGravity * ChainGravityTorque(model->arms[arm], kin, R_up) +
                    kin.J_B.topRows<3>().transpose() * F;
    }
    return in;
  }
  Vec3 Hand(int arm) const {
    model::ArmKinematics kin;
    model::ComputeArmKinematics(*model, arm, q[arm], &kin);
    return kin.p_BE;
  }
};

SyntheticLoad HoldingPose(const model::RobotModel& m) {
  SyntheticLoad load{&m, {}, Mat3::Identity()};
  // arms forward, elbows bent: the hands in front of the trunk
  load.q[kLeft] = Vec3(0.05, -0.6, -1.0);
  load.q[kRight] = Vec3(-0.05, -0.6, -1.0);
  return load;
}

Vec3 Gravity(const Mat3& R_WB) { return R_WB.transpose() * Vec3(0.0, 0.0, kGravity); }

TEST(PayloadEstimatorTest, ConvergesToAKnownMassAndOffset) {
  const model::RobotModel& m = test::Humanoid();
  PayloadEstimatorConfig config;
  PayloadEstimator est(m, config, kDt);
  SyntheticLoad load = HoldingPose(m);
  test::Random rng(3);
  const double mass = 3.2, alpha = 0.3;
  // the trunk pitches and rolls slowly, so the load is seen from several directions
  for (int k = 0; k < 2000; ++k) {
    const double t = k * kDt;
    load.R_WB = RotationFromEulerZyx(Vec3(0.1 * std::sin(3.0 * t), 0.15 * std::cos(2.0 * t), 0.4));
    est.Update(load.Input(mass, alpha, Gravity(load.R_WB)));
  }
  const PayloadEstimate& e = est.estimate();
  EXPECT_TRUE(e.held);
  EXPECT_NEAR(e.mass, mass, 1e-3);  // the damped least squares biases it slightly
  // the CoM on the line of action of the hands' force, and near the hands' centre along it
  const Vec3 p_true = alpha * load.Hand(kLeft) + (1.0 - alpha) * load.Hand(kRight);
  EXPECT_LT((e.p_BO - p_true).norm(), 0.01);
  EXPECT_LT((e.p_B_hands - 0.5 * (load.Hand(kLeft) + load.Hand(kRight))).norm(), 1e-12);
  // the lateral shift towards the left hand is seen (the hands' centre is 0.4 of the span off)
  const double span = (load.Hand(kLeft) - load.Hand(kRight)).y();
  EXPECT_NEAR(e.p_BO.y() - e.p_B_hands.y(), (alpha - 0.5) * span, 0.005);
}

TEST(PayloadEstimatorTest, PickIsDetectedWithinTheTimeConstantAndADropGoesBackToZero) {
  const model::RobotModel& m = test::Humanoid();
  PayloadEstimatorConfig config;
  PayloadEstimator est(m, config, kDt);
  const SyntheticLoad load = HoldingPose(m);
  const Vec3 f = Gravity(load.R_WB);
  for (int k = 0; k < 500; ++k) est.Update(load.Input(0.0, 0.5, f));
  EXPECT_FALSE(est.estimate().held);
  EXPECT_NEAR(est.estimate().mass, 0.0, 1e-9);
  // pick 2 kg at t = 0.5 s
  int ticks_to_held = -1;
  for (int k = 0; k < 1000; ++k) {
    est.Update(load.Input(2.0, 0.5, f));
    if (ticks_to_held < 0 && est.estimate().held) ticks_to_held = k;
  }
  ASSERT_GE(ticks_to_held, 0);
  EXPECT_LT(ticks_to_held * kDt, config.time_constant);
  EXPECT_NEAR(est.estimate().mass, 2.0, 1e-3);
  // drop: back to zero, released
  int ticks_to_drop = -1;
  for (int k = 0; k < 1000; ++k) {
    est.Update(load.Input(0.0, 0.5, f));
    if (ticks_to_drop < 0 && !est.estimate().held) ticks_to_drop = k;
  }
  ASSERT_GE(ticks_to_drop, 0);
  EXPECT_LT(ticks_to_drop * kDt, 5.0 * config.time_constant);
  EXPECT_NEAR(est.estimate().mass, 0.0, 1e-3);
  // nothing held: the CoM reads the hands' centre
  EXPECT_LT((est.estimate().p_BO - est.estimate().p_B_hands).norm(), 1e-12);
}

TEST(PayloadEstimatorTest, HysteresisKeepsAMassBetweenTheThresholdsAsItWas) {
  const model::RobotModel& m = test::Humanoid();
  PayloadEstimatorConfig config;
  PayloadEstimator est(m, config, kDt);
  const SyntheticLoad load = HoldingPose(m);
  const Vec3 f = Gravity(load.R_WB);
  const double between = 0.5 * (config.pick_mass + config.drop_mass);
  for (int k = 0; k < 1000; ++k) est.Update(load.Input(between, 0.5, f));
  EXPECT_FALSE(est.estimate().held);  // never rose above pick_mass
  for (int k = 0; k < 1000; ++k) est.Update(load.Input(1.0, 0.5, f));
  EXPECT_TRUE(est.estimate().held);
  for (int k = 0; k < 1000; ++k) est.Update(load.Input(between, 0.5, f));
  EXPECT_TRUE(est.estimate().held);  // not below drop_mass
  EXPECT_NEAR(est.estimate().mass, between, 1e-3);
}

TEST(PayloadEstimatorTest, TracksAChangingMassWithNoisyTorques) {
  const model::RobotModel& m = test::Humanoid();
  PayloadEstimatorConfig config;
  PayloadEstimator est(m, config, kDt);
  const SyntheticLoad load = HoldingPose(m);
  const Vec3 f = Gravity(load.R_WB);
  std::mt19937 engine(11);
  std::normal_distribution<double> noise(0.0, 0.05);  // N m per joint and tick
  // a container filled from 0.5 to 4 kg over 5 s, then emptied back to 0.5 kg over 5 s
  double max_error = 0.0;
  double sum_sq = 0.0;
  int count = 0;
  for (int k = 0; k < 11000; ++k) {
    const double t = k * kDt;
    const double mass = t < 0.5 ? 0.5 : t < 5.5 ? 0.5 + 0.7 * (t - 0.5) : 4.0 - 0.7 * std::min(t - 5.5, 5.0);
    PayloadEstimatorInput in = load.Input(mass, 0.5, f);
    for (int arm = 0; arm < kNumArms; ++arm) {
      for (int j = 0; j < kArmJoints; ++j) in.tau[arm](j) += noise(engine);
    }
    est.Update(in);
    if (t < 1.0) continue;
    const double e = est.estimate().mass - mass;
    max_error = std::max(max_error, std::abs(e));
    sum_sq += e * e;
    ++count;
  }
  // the lag of the forgetting on a 0.7 kg/s ramp is about 0.7 x time_constant = 0.07 kg
  EXPECT_LT(max_error, 0.2);
  EXPECT_LT(std::sqrt(sum_sq / count), 0.1);
  EXPECT_TRUE(est.estimate().held);
}

TEST(PayloadEstimatorTest, TheImuAccelerationRemovesTheTrunkBounceFromTheMass) {
  const model::RobotModel& m = test::Humanoid();
  const SyntheticLoad load = HoldingPose(m);
  PayloadEstimatorConfig with_imu;
  PayloadEstimatorConfig gravity_only;
  gravity_only.use_imu_acceleration = false;
  PayloadEstimator a(m, with_imu, kDt);
  PayloadEstimator b(m, gravity_only, kDt);
  const double mass = 4.0;
  double max_error_imu = 0.0, max_error_gravity = 0.0;
  // the trunk bounces vertically at 2.5 Hz, +-3 m/s^2 (stepping): the hands must carry
  // m (a + g), the IMU reads a + g
  for (int k = 0; k < 3000; ++k) {
    const double t = k * kDt;
    const Vec3 f = Gravity(load.R_WB) + Vec3(0.0, 0.0, 3.0 * std::sin(2.0 * M_PI * 2.5 * t));
    const PayloadEstimatorInput in = load.Input(mass, 0.5, f);
    a.Update(in);
    b.Update(in);
    if (t < 1.0) continue;
    max_error_imu = std::max(max_error_imu, std::abs(a.estimate().mass - mass));
    max_error_gravity = std::max(max_error_gravity, std::abs(b.estimate().mass - mass));
  }
  EXPECT_LT(max_error_imu, 1e-3);
  EXPECT_GT(max_error_gravity, 0.1);  // the bounce passes through the gravity-only filter
}

TEST(PayloadEstimatorTest, UpdateDoesNotAllocate) {
  const model::RobotModel& m = test::Humanoid();
  PayloadEstimator est(m, PayloadEstimatorConfig{}, kDt);
  const SyntheticLoad load = HoldingPose(m);
  const PayloadEstimatorInput in = load.Input(2.0, 0.4, Gravity(load.R_WB));
  est.Update(in);
  hector::test::AllocCounter counter;
  for (int k = 0; k < 100; ++k) est.Update(in);
  EXPECT_EQ(counter.count(), 0);
}

TEST(PayloadEstimatorTest, ResetForgetsTheLoad) {
  const model::RobotModel& m = test::Humanoid();
  PayloadEstimator est(m, PayloadEstimatorConfig{}, kDt);
  const SyntheticLoad load = HoldingPose(m);
  for (int k = 0; k < 500; ++k) est.Update(load.Input(2.0, 0.5, Gravity(load.R_WB)));
  ASSERT_TRUE(est.estimate().held);
  est.Reset();
  EXPECT_FALSE(est.estimate().held);
  EXPECT_EQ(est.estimate().mass, 0.0);
}

}  // namespace
}  // namespace hector::control

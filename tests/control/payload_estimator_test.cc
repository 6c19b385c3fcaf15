#include "hector/control/payload_estimator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "common/alloc_counter.h"
#include "control/control_test_util.h"
#include "hector/common/rotation.h"

namespace hector::control {
namespace {

constexpr double kDt = 0.001;

// A load of mass m held by both hands of the model at the arms' joint angles q (arms still
// relative to the trunk): the hands' forces on it (B) split so that their moment about the
// trunk origin is the load's, F_left = alpha m phi, F_right = (1 - alpha) m phi, and the arm
// torques that hold them and the arm links (the arms' balance, tau = sum_k J_c,k^T m_k phi_k
// + J_v^T F). phi at a point p (B) is the specific force of a trunk rotating about its origin,
// f_B + alpha_B x p + w_B x (w_B x p); the load's phi is taken at the hands' centre. The
// load's CoM then lies on the line of action through alpha p_left + (1 - alpha) p_right.
struct SyntheticLoad {
  const model::RobotModel* model;
  std::array<Vec3, kNumArms> q;
  Mat3 R_WB = Mat3::Identity();
  Vec3 w_B = Vec3::Zero();      // rad/s, trunk rate
  Vec3 alpha_B = Vec3::Zero();  // rad/s^2, trunk angular acceleration

  // specific force of a point p fixed in B, trunk origin specific force f_B
  Vec3 Phi(const Vec3& f_B, const Vec3& p) const {
    return f_B + alpha_B.cross(p) + w_B.cross(w_B.cross(p));
  }
  // f_B: specific force of the trunk origin, B
  PayloadEstimatorInput Input(double mass, double alpha, const Vec3& f_B) const {
    PayloadEstimatorInput in;
    in.R_WB = R_WB;
    in.accel_B = f_B;
    in.gyro_B = w_B;
    const double share[kNumArms] = {alpha, 1.0 - alpha};
    const Vec3 phi_load = Phi(f_B, 0.5 * (Hand(kLeft) + Hand(kRight)));
    for (int arm = 0; arm < kNumArms; ++arm) {
      const model::ArmChain& chain = model->arms[arm];
      model::ArmKinematics kin;
      model::ComputeArmKinematics(*model, arm, q[arm], &kin);
      in.q[arm] = q[arm];
      in.tau[arm] = kin.J_B.topRows<3>().transpose() * (share[arm] * mass * phi_load);
      // the links: revolute joint j <= k carries (a_j x (p_Ck - p_Lj)) . m_k phi(p_Ck)
      for (int k = 0; k < kArmJoints; ++k) {
        const Vec3 p_BC = kin.p_BL[k] + kin.R_BL[k] * chain.links[k].inertia.p_LC;
        const Vec3 f_link = chain.links[k].inertia.mass * Phi(f_B, p_BC);
        for (int j = 0; j <= k; ++j) {
          const Vec3 axis_B = kin.R_BL[j] * chain.links[j].axis_L;
          in.tau[arm](j) += axis_B.cross(p_BC - kin.p_BL[j]).dot(f_link);
        }
      }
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

// trunk rotation R_WB = Rz(yaw) Ry(pitch): turning at yaw_rate while rocking in pitch
// (stepping in place); rate and acceleration in B
struct TurningTrunk {
  double yaw_rate = 0.8;      // rad/s
  double pitch_amp = 0.05;    // rad
  double pitch_freq = 2.0;    // Hz
  double Pitch(double t) const { return pitch_amp * std::sin(2.0 * M_PI * pitch_freq * t); }
  Mat3 R_WB(double t) const { return RotationFromEulerZyx(Vec3(0.0, Pitch(t), yaw_rate * t)); }
  // w_B = Ry(pitch)^T (0, 0, yaw rate) + (0, pitch rate, 0)
  Vec3 w_B(double t) const {
    const double rate = 2.0 * M_PI * pitch_freq * pitch_amp * std::cos(2.0 * M_PI * pitch_freq * t);
    const Mat3 R_y = RotationFromEulerZyx(Vec3(0.0, Pitch(t), 0.0));
    return R_y.transpose() * Vec3(0.0, 0.0, yaw_rate) + Vec3(0.0, rate, 0.0);
  }
  Vec3 alpha_B(double t) const {
    const double h = 1e-5;
    return (w_B(t + h) - w_B(t - h)) / (2.0 * h);
  }
};

// the largest mass error over 1..3 s of a trunk turning and rocking about its origin
double MaxMassErrorWhileTurning(const PayloadEstimatorConfig& config, double mass) {
  const model::RobotModel& m = test::Humanoid();
  PayloadEstimator est(m, config, kDt);
  SyntheticLoad load = HoldingPose(m);
  const TurningTrunk trunk;
  double max_error = 0.0;
  for (int k = 0; k < 3000; ++k) {
    const double t = k * kDt;
    load.R_WB = trunk.R_WB(t);
    load.w_B = trunk.w_B(t);
    load.alpha_B = trunk.alpha_B(t);
    est.Update(load.Input(mass, 0.5, Gravity(load.R_WB)));
    if (t >= 1.0) max_error = std::max(max_error, std::abs(est.estimate().mass - mass));
  }
  return max_error;
}

TEST(PayloadEstimatorTest, TheTrunkRotationTermsKeepTheMassWhileTurningAndRocking) {
  // turning 0.8 rad/s while the trunk rocks +-0.05 rad in pitch at 2 Hz (alpha up to
  // 7.9 rad/s^2: +-1.6 m/s^2 vertical at the hands 0.2 m in front)
  const double mass = 2.0;
  PayloadEstimatorConfig with_rotation;
  PayloadEstimatorConfig without_rotation;
  without_rotation.use_trunk_rotation = false;
  const double error = MaxMassErrorWhileTurning(with_rotation, mass);
  const double error_without = MaxMassErrorWhileTurning(without_rotation, mass);
  // the filtered regressor is exact for the linear terms; w x (w x p) of the filtered rate
  // differs slightly from the filtered w x (w x p)
  EXPECT_LT(error, 0.01 * mass);
  EXPECT_GT(error_without, 0.05 * mass);  // the rocking reads as mass without the terms
}

TEST(PayloadEstimatorTest, AHandPressingOnASupportIsNoLoad) {
  const model::RobotModel& m = test::Humanoid();
  PayloadEstimator est(m, PayloadEstimatorConfig{}, kDt);
  const SyntheticLoad load = HoldingPose(m);
  const Vec3 f = Gravity(load.R_WB);
  // the left hand pushes a table down with 30 N (its force on the support along -phi), the
  // right hand is free: the estimate reads no load, nothing is held
  PayloadEstimatorInput in = load.Input(0.0, 0.5, f);
  model::ArmKinematics kin;
  model::ComputeArmKinematics(m, kLeft, load.q[kLeft], &kin);
  in.tau[kLeft] += kin.J_B.topRows<3>().transpose() * (-30.0 * f.normalized());
  for (int k = 0; k < 1000; ++k) {
    est.Update(in);
    ASSERT_FALSE(est.estimate().held);
  }
  EXPECT_EQ(est.estimate().mass, 0.0);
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

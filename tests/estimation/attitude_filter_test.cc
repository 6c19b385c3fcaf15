// The attitude filter alone (src/hector/estimation/attitude_filter.h): tilt from gravity,
// gyro bias from gravity and from standing still, and yaw from delayed VIO orientations.
#include "hector/estimation/attitude_filter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "hector/common/rotation.h"

namespace hector::estimation {
namespace {

constexpr double kDt = 1e-3;
constexpr double kDeg = std::numbers::pi / 180.0;

// angle of the rotation between two orientations [rad]
double AngleBetween(const Mat3& a, const Mat3& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

TEST(AttitudeFilterTest, TiltConvergesToGravityAndGyroBiasIsLearned) {
  AttitudeFilter filter;
  AttitudeConfig config;
  filter.Setup(config, kDt);
  // truth: still, tilted; the filter starts level and the gyro has a bias
  const Mat3 R_true = RotationFromEulerZyx(Vec3(8 * kDeg, -6 * kDeg, 0.4));
  filter.Reset(0.0, RotZ(0.4));
  const Vec3 bias(0.01, -0.02, 0.015);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n(0.0, 1.0);
  const Vec3 f_B = R_true.transpose() * Vec3(0, 0, kGravity);
  const double start_error = AngleBetween(filter.R_WB(), R_true);
  for (int k = 1; k <= 20000; ++k) {
    const Vec3 gyro = bias + 0.005 * Vec3(n(rng), n(rng), n(rng));
    const Vec3 accel = f_B + 0.05 * Vec3(n(rng), n(rng), n(rng));
    // standing still from 10 s on: the zero-rate update learns the yaw axis too
    filter.Update(k * kDt, gyro, accel, k > 10000);
  }
  const Vec3 rpy_err = EulerZyxFromRotation(filter.R_WB()) - EulerZyxFromRotation(R_true);
  EXPECT_GT(start_error, 9 * kDeg);
  EXPECT_LT(std::abs(rpy_err.x()), 0.2 * kDeg);
  EXPECT_LT(std::abs(rpy_err.y()), 0.2 * kDeg);
  EXPECT_LT((filter.gyro_bias_B() - bias).norm(), 1e-3);
}

TEST(AttitudeFilterTest, GravityIsIgnoredDuringImpacts) {
  AttitudeFilter filter;
  filter.Setup(AttitudeConfig{}, kDt);
  filter.Reset(0.0, Mat3::Identity());
  // a 3 g specific force pointing sideways: no tilt correction at all
  for (int k = 1; k <= 100; ++k) filter.Update(k * kDt, Vec3::Zero(), Vec3(30.0, 0, 0), false);
  EXPECT_EQ(filter.gravity_weight(), 0.0);
  EXPECT_LT(AngleBetween(filter.R_WB(), Mat3::Identity()), 1e-12);
  // the same force at 1 g: full weight
  filter.Update(0.101, Vec3::Zero(), Vec3(kGravity, 0, 0), false);
  EXPECT_DOUBLE_EQ(filter.gravity_weight(), 1.0);
}

// a yaw rotation at a constant rate with a gyro yaw bias; VIO orientation delivered `latency`
// late. Returns the final |yaw error| [rad].
double YawRun(double latency, bool stamp_as_arrival, double* bias_z) {
  AttitudeFilter filter;
  filter.Setup(AttitudeConfig{}, kDt);
  filter.Reset(0.0, Mat3::Identity());
  const double rate = 0.5;  // rad/s
  const double bias = 0.01;
  const int delay = static_cast<int>(std::lround(latency / kDt));
  double yaw_err = 0.0;
  for (int k = 1; k <= 30000; ++k) {
    const double t = k * kDt;
    filter.Update(t, Vec3(0, 0, rate + bias), Vec3(0, 0, kGravity), false);
    if (k > delay && (k - delay) % 5 == 0) {
      const double stamp = (k - delay) * kDt;
      EXPECT_TRUE(filter.FuseYaw(stamp_as_arrival ? t : stamp, RotZ(rate * stamp)));
    }
    yaw_err = WrapAngle(YawOf(filter.R_WB()) - rate * t);
  }
  *bias_z = filter.gyro_bias_B().z();
  return std::abs(yaw_err);
}

TEST(AttitudeFilterTest, DelayedVioYawIsComparedAtItsStamp) {
  double bias_right = 0.0, bias_wrong = 0.0;
  const double right = YawRun(0.04, false, &bias_right);
  const double wrong = YawRun(0.04, true, &bias_wrong);
  // at its stamp: no lag; as if current: the filter lags by rate x latency (20 mrad)
  EXPECT_LT(right, 1e-3);
  EXPECT_GT(wrong, 0.01);
  EXPECT_NEAR(bias_right, 0.01, 1e-3);
}

TEST(AttitudeFilterTest, RejectsStampsOlderThanTheHistory) {
  AttitudeFilter filter;
  AttitudeConfig config;
  config.history_s = 0.05;
  filter.Setup(config, kDt);
  filter.Reset(0.0, Mat3::Identity());
  for (int k = 1; k <= 200; ++k) filter.Update(k * kDt, Vec3::Zero(), Vec3(0, 0, kGravity), false);
  EXPECT_FALSE(filter.FuseYaw(0.1, RotZ(0.3)));
  EXPECT_LT(std::abs(YawOf(filter.R_WB())), 1e-12);
  EXPECT_TRUE(filter.FuseYaw(0.19, RotZ(0.3)));
  EXPECT_GT(YawOf(filter.R_WB()), 0.0);
}

}  // namespace
}  // namespace hector::estimation

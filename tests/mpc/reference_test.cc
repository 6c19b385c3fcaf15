#include "hector/mpc/reference.h"

#include <gtest/gtest.h>

#include "hector/common/rotation.h"

namespace hector::mpc {
namespace {

// SPEC section 6: in stance the reference holds the set point, whatever the measured state.
TEST(ReferenceTest, StanceHoldsSetpoint) {
  StateVector x0 = StateVector::Zero();
  x0 << 0.05, -0.03, 0.40, 0.1, -0.1, 0.2, 0.3, 0.2, 0.0, 0.1, 0.1, 0.1, 1.0;
  StanceSetpoint sp;
  sp.p_W = Vec3(0.01, 0.02, 0.46);
  sp.rpy = Vec3(0, 0, 0.1);
  Eigen::MatrixXd xr(kStateSize, 11);
  BuildReference(x0, MpcCommand{}, sp, 0.04, 10, true, xr);
  for (int k = 0; k <= 10; ++k) {
    EXPECT_NEAR((xr.col(k).segment<3>(kPx) - sp.p_W).norm(), 0.0, 1e-15);
    EXPECT_NEAR(xr(kYaw, k), 0.1, 1e-15);
    EXPECT_EQ(xr.col(k).segment<6>(kVx).norm(), 0.0);
    EXPECT_EQ(xr(kOne, k), 1.0);
  }
}

// While walking: integrated from the current x, y (and yaw when turning) with the command
// in the yaw frame; height, roll and pitch hold the set point.
TEST(ReferenceTest, WalkingIntegratesCommandFromCurrentState) {
  StateVector x0 = StateVector::Zero();
  x0 << 1.0, 2.0, 0.40, 0.1, -0.1, 0.5, 0.3, 0.2, 0.0, 0.0, 0.0, 0.0, 1.0;
  StanceSetpoint sp;
  sp.p_W = Vec3(0, 0, 0.46);
  MpcCommand cmd;
  cmd.walking = true;
  cmd.vx = 0.6;
  cmd.vy = 0.1;
  cmd.yaw_rate = 1.0;
  const double dt = 0.03;
  Eigen::MatrixXd xr(kStateSize, 51);
  BuildReference(x0, cmd, sp, dt, 50, true, xr);
  EXPECT_NEAR(xr(kPx, 0), 1.0, 1e-15);
  EXPECT_NEAR(xr(kPy, 0), 2.0, 1e-15);
  EXPECT_NEAR(xr(kYaw, 0), 0.5, 1e-15);
  for (int k = 0; k <= 50; ++k) {
    EXPECT_NEAR(xr(kPz, k), 0.46, 1e-15);
    EXPECT_NEAR(xr(kRoll, k), 0.0, 1e-15);
    EXPECT_NEAR(xr(kYaw, k), 0.5 + k * dt, 1e-12);
    const Vec3 v_Y = RotZ(xr(kYaw, k)).transpose() * xr.col(k).segment<3>(kVx);
    EXPECT_NEAR((v_Y - Vec3(0.6, 0.1, 0)).norm(), 0.0, 1e-12);
    if (k > 0) {
      EXPECT_NEAR((xr.col(k).segment<2>(kPx) - xr.col(k - 1).segment<2>(kPx) -
                   dt * xr.col(k - 1).segment<2>(kVx)).norm(), 0.0, 1e-12);
    }
  }
  // straight walking holds the yaw set point (unwrapped next to the measured yaw)
  cmd.yaw_rate = 0.0;
  x0[kYaw] = 3.1;
  sp.rpy.z() = -3.1;
  BuildReference(x0, cmd, sp, dt, 50, true, xr);
  EXPECT_NEAR(xr(kYaw, 10), 2.0 * M_PI - 3.1, 1e-12);
}

TEST(ReferenceTest, PlannedFootRotationKeepsSlope) {
  const Mat3 R_now = RotationFromEulerZyx(Vec3(0.05, 0.3, 0.2));
  const Mat3 R = PlannedFootRotation(1.0, R_now);
  const Vec3 rpy = EulerZyxFromRotation(R);
  EXPECT_NEAR(rpy.x(), 0.05, 1e-12);
  EXPECT_NEAR(rpy.y(), 0.3, 1e-12);
  EXPECT_NEAR(rpy.z(), 1.0, 1e-12);
}

}  // namespace
}  // namespace hector::mpc

namespace hector::mpc {
namespace {

TEST(ReferenceTest, WalkingReferenceRisesWithTheGroundGradient) {
  StateVector x0 = StateVector::Zero();
  x0(kPx) = 1.0;
  x0(kOne) = 1.0;
  MpcCommand cmd;
  cmd.walking = true;
  cmd.vx = 0.5;
  StanceSetpoint sp;
  sp.p_W = Vec3(1.0, 0.0, 0.6);
  sp.ground_gradient = Vec2(0.3, -0.1);
  Eigen::MatrixXd x_ref(kStateSize, 11);
  BuildReference(x0, cmd, sp, 0.02, 10, true, x_ref);
  for (int k = 0; k <= 10; ++k) {
    const double dx = x_ref(kPx, k) - 1.0;
    EXPECT_NEAR(x_ref(kPz, k), 0.6 + 0.3 * dx, 1e-12) << k;
    EXPECT_NEAR(x_ref(kVz, k), 0.3 * 0.5, 1e-12) << k;
  }
  // standing keeps the set point
  cmd.walking = false;
  BuildReference(x0, cmd, sp, 0.02, 10, true, x_ref);
  EXPECT_NEAR(x_ref(kPz, 10), 0.6, 1e-12);
  EXPECT_EQ(x_ref(kVz, 10), 0.0);
}

}  // namespace
}  // namespace hector::mpc

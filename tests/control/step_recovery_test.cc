// Stepping recovery (control/step_recovery.h): the capture point, the line feet's support
// polygon, the signed distance to it, and the trigger / settle logic.
#include "hector/control/step_recovery.h"

#include <cmath>

#include <gtest/gtest.h>

#include "hector/common/rotation.h"

namespace hector::control {
namespace {

constexpr double kToe = 0.09, kHeel = 0.05;

// feet side by side at +-0.09 m, heading yaw
SupportPolygon TwoFeet(double yaw = 0.0, std::array<bool, 2> stance = {true, true}) {
  const Mat3 R = RotZ(yaw);
  const std::array<Vec3, 2> p{R * Vec3(0.0, 0.09, 0.0), R * Vec3(0.0, -0.09, 0.0)};
  return LineFeetSupport(p, {R, R}, stance, kToe, kHeel);
}

TEST(StepRecoveryTest, CapturePointIsPositionPlusVelocityOverOmega) {
  const Vec2 cp = CapturePoint(Vec2(0.1, -0.2), Vec2(0.5, 0.0), 0.55, 9.81);
  EXPECT_NEAR(cp.x(), 0.1 + 0.5 * std::sqrt(0.55 / 9.81), 1e-12);
  EXPECT_NEAR(cp.y(), -0.2, 1e-12);
}

TEST(StepRecoveryTest, TwoLineFeetSpanARectangle) {
  const SupportPolygon s = TwoFeet();
  ASSERT_EQ(s.size, 4);
  // counter-clockwise
  double area2 = 0.0;
  for (int i = 0; i < 4; ++i) {
    const Vec2& a = s.vertices[i];
    const Vec2& b = s.vertices[(i + 1) % 4];
    area2 += a.x() * b.y() - a.y() * b.x();
  }
  EXPECT_NEAR(0.5 * area2, (kToe + kHeel) * 0.18, 1e-12);
  // inside: minus the distance to the nearest edge; outside: the distance
  EXPECT_NEAR(DistanceOutside(s, Vec2(0.0, 0.0)), -kHeel, 1e-12);
  EXPECT_NEAR(DistanceOutside(s, Vec2(0.2, 0.0)), 0.2 - kToe, 1e-12);
  EXPECT_NEAR(DistanceOutside(s, Vec2(-0.1, 0.0)), 0.1 - kHeel, 1e-12);
  EXPECT_NEAR(DistanceOutside(s, Vec2(0.0, 0.15)), 0.06, 1e-12);
  // beyond a corner: the distance to the corner
  EXPECT_NEAR(DistanceOutside(s, Vec2(kToe + 0.03, 0.09 + 0.04)), 0.05, 1e-12);
}

TEST(StepRecoveryTest, RotatedFeetRotateTheSupport) {
  const double yaw = 0.7;
  const SupportPolygon s = TwoFeet(yaw);
  const Mat3 R = RotZ(yaw);
  const Vec3 ahead = R * Vec3(kToe + 0.02, 0.0, 0.0);
  EXPECT_NEAR(DistanceOutside(s, ahead.head<2>()), 0.02, 1e-12);
  const Vec3 behind = R * Vec3(-kHeel + 0.01, 0.0, 0.0);
  EXPECT_NEAR(DistanceOutside(s, behind.head<2>()), -0.01, 1e-12);
}

TEST(StepRecoveryTest, OneFootIsASegmentWithNoInside) {
  const SupportPolygon s = TwoFeet(0.0, {true, false});
  ASSERT_EQ(s.size, 2);
  EXPECT_NEAR(DistanceOutside(s, Vec2(0.0, 0.09)), 0.0, 1e-12);
  EXPECT_NEAR(DistanceOutside(s, Vec2(0.0, 0.0)), 0.09, 1e-12);
  EXPECT_TRUE(std::isinf(DistanceOutside(TwoFeet(0.0, {false, false}), Vec2::Zero())));
}

TEST(StepRecoveryTest, TriggersOutsideTheMarginAndLiftsTheLegOnThatSide) {
  StepRecoveryConfig config;
  config.margin = 0.01;
  StepRecovery rec(config);
  const SupportPolygon s = TwoFeet();
  const Vec2 mid = Vec2::Zero(), slow = Vec2::Zero();
  // just inside the margin: nothing
  StepRecoveryOutput out = rec.Update(0.0, true, true, s, Vec2(kToe + 0.005, 0.0), mid, slow, 0.0);
  EXPECT_FALSE(out.stepping);
  // a capture point to the right: step, right leg first
  out = rec.Update(0.001, true, true, s, Vec2(0.0, -0.09 - 0.02), mid, Vec2(0, -0.3), 0.0);
  EXPECT_TRUE(out.stepping);
  EXPECT_TRUE(out.started);
  EXPECT_EQ(out.first_swing_leg, 1);
  EXPECT_EQ(rec.count(), 1);
  // to the left (in the yaw frame of a robot facing +y, its left is -x)
  StepRecovery left(config);
  out = left.Update(0.0, true, true, s, Vec2(-0.3, 0.0), mid, slow, M_PI / 2);
  EXPECT_TRUE(out.started);
  EXPECT_EQ(out.first_swing_leg, 0);
}

TEST(StepRecoveryTest, EndsAfterSettlingLongEnoughAndNotBeforeMinDuration) {
  StepRecoveryConfig config;
  config.settle_time = 0.4;
  config.min_duration = 0.6;
  StepRecovery rec(config);
  const SupportPolygon s = TwoFeet();
  const Vec2 mid = Vec2::Zero();
  ASSERT_TRUE(rec.Update(0.0, true, true, s, Vec2(0.3, 0.0), mid, Vec2(0.6, 0), 0.0).started);
  // settled at once (slow, capture point at the feet), but min_duration holds it
  double t = 0.0;
  for (; t < 0.55; t += 0.001) {
    EXPECT_TRUE(rec.Update(t, false, true, s, mid, mid, Vec2::Zero(), 0.0).stepping) << t;
  }
  // a fast moment restarts the settle clock
  EXPECT_TRUE(rec.Update(t, false, true, s, mid, mid, Vec2(0.5, 0.0), 0.0).stepping);
  const double restart = t + 0.001;
  for (t = restart; t < restart + 0.399; t += 0.001) {
    EXPECT_TRUE(rec.Update(t, false, true, s, mid, mid, Vec2::Zero(), 0.0).stepping) << t;
  }
  EXPECT_FALSE(rec.Update(restart + 0.401, false, true, s, mid, mid, Vec2::Zero(), 0.0).stepping);
  // leaving the MPC (damping) or disabling ends it at once
  ASSERT_TRUE(rec.Update(5.0, true, true, s, Vec2(0.3, 0.0), mid, Vec2(0.6, 0), 0.0).started);
  EXPECT_FALSE(rec.Update(5.001, false, false, s, Vec2(0.3, 0.0), mid, Vec2(0.6, 0), 0.0).stepping);
  config.enabled = false;
  StepRecovery off(config);
  EXPECT_FALSE(off.Update(0.0, true, true, s, Vec2(0.3, 0.0), mid, Vec2(0.6, 0), 0.0).stepping);
}

}  // namespace
}  // namespace hector::control

// The balance set point's geometry (src/hector/control/balance_setpoint.h) and the yaw frame
// (yaw_frame.h): the CoM above the feet, the lean into a sustained push and its support limits,
// the same in every heading.
#include "hector/control/balance_setpoint.h"

#include <gtest/gtest.h>

#include <cmath>

#include "hector/control/yaw_frame.h"

namespace hector::control {
namespace {

constexpr double kMass = 16.0;
constexpr double kHeight = 0.47;

ExternalWrenchConfig LeanConfig() {
  ExternalWrenchConfig c;
  c.lean_gain = 1.0;
  c.lean_max = 0.1;
  c.lean_margin = 0.01;
  return c;
}

// feet 0.2 m apart, side by side, turned to `yaw` about the origin
std::array<Vec3, kNumLegs> Feet(double yaw) {
  const YawFrame Y(yaw);
  const Vec2 l = Y.ToWorld(Vec2(0.0, 0.1)), r = Y.ToWorld(Vec2(0.0, -0.1));
  return {Vec3(l.x(), l.y(), 0.0), Vec3(r.x(), r.y(), 0.0)};
}

TEST(YawFrameTest, ToYawAndBackAreInverse) {
  const YawFrame Y(0.7);
  const Vec2 v_W(0.3, -1.2);
  EXPECT_LT((Y.ToWorld(Y.ToYaw(v_W)) - v_W).norm(), 1e-15);
  // heading +x of Y is (cos, sin) in W
  EXPECT_LT((Y.ToWorld(Vec2(1.0, 0.0)) - Vec2(std::cos(0.7), std::sin(0.7))).norm(), 1e-15);
  EXPECT_LT((Y.ToYaw(Vec3(1.0, 2.0, 5.0)) - Y.ToYaw(Vec2(1.0, 2.0))).norm(), 1e-15);
}

TEST(BalanceSetpointTest, TheCoMStandsAboveTheFeetAheadAlongTheHeading) {
  for (double yaw : {0.0, 0.8, -2.5}) {
    std::array<Vec3, kNumLegs> feet = Feet(yaw);
    feet[kLeft].z() = 0.02;  // on uneven ground: the mean height
    const Vec3 sp = StanceComSetpoint(feet, yaw, kHeight, 0.03);
    EXPECT_NEAR(sp.z(), 0.01 + kHeight, 1e-12);
    const Vec2 ahead = YawFrame(yaw).ToYaw(sp);
    EXPECT_NEAR(ahead.x(), 0.03, 1e-12) << yaw;
    EXPECT_NEAR(ahead.y(), 0.0, 1e-12) << yaw;
  }
}

TEST(BalanceSetpointTest, ASustainedPushLeansTheCoMAgainstItByTheStaticShift) {
  const ExternalWrenchConfig c = LeanConfig();
  for (double yaw : {0.0, 1.1}) {
    const std::array<Vec3, kNumLegs> feet = Feet(yaw);
    const Vec3 sp(0.0, 0.0, kHeight);
    EXPECT_EQ(PushLean(sp, feet, yaw, Vec3::Zero(), kMass, kHeight, 0.05, 0.09, c),
              Vec2::Zero());
    // 10 N sideways (in the robot's frame): the CoM moves 3 cm into the push, inside the
    // support (0.09 m each side of the centre, less the margin)
    const Vec2 f_W = YawFrame(yaw).ToWorld(Vec2(0.0, 10.0));
    const Vec2 lean = PushLean(sp, feet, yaw, Vec3(f_W.x(), f_W.y(), 0.0), kMass, kHeight,
                               0.05, 0.09, c);
    const Vec2 lean_Y = YawFrame(yaw).ToYaw(lean);
    EXPECT_NEAR(lean_Y.y(), -kHeight * 10.0 / (kMass * kGravity), 1e-12) << yaw;
    EXPECT_NEAR(lean_Y.x(), 0.0, 1e-12);
  }
}

TEST(BalanceSetpointTest, TheLeanStaysInsideTheShrunkSupport) {
  ExternalWrenchConfig c = LeanConfig();
  c.lean_max = 1.0;
  const std::array<Vec3, kNumLegs> feet = Feet(0.0);
  const Vec3 sp(0.0, 0.0, kHeight);
  // a strong push from behind: the lean forward is capped at the toe less the margin
  const Vec2 fwd = PushLean(sp, feet, 0.0, Vec3(-200.0, 0.0, 0.0), kMass, kHeight, 0.05, 0.09, c);
  EXPECT_NEAR(fwd.x(), 0.09 - c.lean_margin, 1e-12);
  // and sideways at the foot line less the margin
  const Vec2 side = PushLean(sp, feet, 0.0, Vec3(0.0, 200.0, 0.0), kMass, kHeight, 0.05, 0.09, c);
  EXPECT_NEAR(side.y(), -(0.1 - c.lean_margin), 1e-12);
  // the length limit
  c.lean_max = 0.02;
  const Vec2 capped = PushLean(sp, feet, 0.0, Vec3(-20.0, 0.0, 0.0), kMass, kHeight, 0.05, 0.09, c);
  EXPECT_NEAR(capped.norm(), 0.02, 1e-12);
  // no lean without gain
  c.lean_gain = 0.0;
  EXPECT_EQ(PushLean(sp, feet, 0.0, Vec3(-20.0, 0.0, 0.0), kMass, kHeight, 0.05, 0.09, c),
            Vec2::Zero());
}

}  // namespace
}  // namespace hector::control

// IMU spike gate (estimation/imu_gate.h): spikes are replaced by the last accepted sample,
// smooth motion and lasting steps pass, the hold is bounded.
#include "hector/estimation/imu_gate.h"

#include <cmath>

#include <gtest/gtest.h>

namespace hector::estimation {
namespace {

constexpr double kDt = 0.001;

TEST(ImuGateTest, SmoothMotionPassesUnchanged) {
  ImuGate gate;
  for (int k = 0; k < 2000; ++k) {
    const double t = k * kDt;
    // a fast trunk oscillation: 3 rad/s amplitude at 5 Hz (94 rad/s^2 peak change rate)
    const Vec3 w(3.0 * std::sin(2 * M_PI * 5 * t), 0.5, -1.0);
    const Vec3 f(0.0, 20.0 * std::sin(2 * M_PI * 3 * t), 9.81);
    Vec3 g = w, a = f;
    gate.Filter(kDt, &g, &a);
    ASSERT_EQ(g, w) << t;
    ASSERT_EQ(a, f) << t;
  }
  EXPECT_EQ(gate.replaced(), 0);
}

TEST(ImuGateTest, ASpikeIsReplacedByTheLastAcceptedSample) {
  ImuGate gate;
  Vec3 g(0.1, 0.2, 0.3), a(0.0, 0.0, 9.81);
  gate.Filter(kDt, &g, &a);
  // the soak's spike: +20 rad/s and +100 m/s^2 on every axis for 4 ms
  for (int k = 0; k < 4; ++k) {
    Vec3 gs = Vec3(0.1, 0.2, 0.3) + Vec3::Constant(20.0);
    Vec3 as = Vec3(0.0, 0.0, 9.81) + Vec3::Constant(100.0);
    gate.Filter(kDt, &gs, &as);
    EXPECT_TRUE(gate.gyro_replaced());
    EXPECT_TRUE(gate.accel_replaced());
    EXPECT_TRUE(gs.isApprox(Vec3(0.1, 0.2, 0.3)));
    EXPECT_TRUE(as.isApprox(Vec3(0.0, 0.0, 9.81)));
  }
  // back to normal: accepted at once
  Vec3 g2(0.11, 0.2, 0.3), a2(0.0, 0.1, 9.8);
  gate.Filter(kDt, &g2, &a2);
  EXPECT_FALSE(gate.gyro_replaced());
  EXPECT_EQ(g2, Vec3(0.11, 0.2, 0.3));
  EXPECT_EQ(gate.replaced(), 8);
}

TEST(ImuGateTest, ALastingStepIsAcceptedAfterTheHold) {
  ImuGateConfig config;
  config.max_hold_s = 0.008;
  ImuGate gate(config);
  Vec3 g = Vec3::Zero(), a(0, 0, 9.81);
  gate.Filter(kDt, &g, &a);
  int replaced = 0;
  for (int k = 0; k < 20; ++k) {
    Vec3 gs(0.0, 0.0, 10.0), as(0, 0, 9.81);
    gate.Filter(kDt, &gs, &as);
    if (gate.gyro_replaced()) {
      ++replaced;
      EXPECT_EQ(gs.z(), 0.0);
    } else {
      EXPECT_EQ(gs.z(), 10.0);
    }
  }
  EXPECT_EQ(replaced, 8);  // max_hold_s / dt
  // disabled: nothing is touched
  config.enabled = false;
  ImuGate off(config);
  Vec3 g0 = Vec3::Zero(), a0 = Vec3::Zero();
  off.Filter(kDt, &g0, &a0);
  Vec3 g1 = Vec3::Constant(50.0), a1 = Vec3::Constant(500.0);
  off.Filter(kDt, &g1, &a1);
  EXPECT_EQ(g1, Vec3::Constant(50.0));
  EXPECT_EQ(off.replaced(), 0);
}

}  // namespace
}  // namespace hector::estimation

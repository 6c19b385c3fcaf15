#include "hector/control/wrench_observer.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/alloc_counter.h"

namespace hector::control {
namespace {

constexpr double kMass = 16.0;
constexpr double kDt = 0.001;

// A rigid body driven by known forces (a varying "stance" force) plus an unknown external
// wrench, integrated exactly per step; the observer sees its velocities and the known part.
struct Body {
  Vec3 v = Vec3::Zero();
  Vec3 w = Vec3::Zero();
  Mat3 inertia = Vec3(0.5, 0.48, 0.08).asDiagonal();
  void Step(const Vec3& force, const Vec3& moment) {
    v += kDt * force / kMass;
    w += kDt * inertia.inverse() * moment;
  }
};

Vec3 KnownForce(double t) {
  // large, time-varying known forces (as the MPC commands): weight support plus sway
  return Vec3(30.0 * std::sin(7.0 * t), -20.0 * std::cos(5.0 * t), 15.0 * std::sin(3.0 * t));
}
Vec3 KnownMoment(double t) { return Vec3(2.0 * std::sin(4.0 * t), std::cos(6.0 * t), 0.5); }

// A constant external force is estimated through a first-order lag of the bandwidth: 63 % at
// t = 1/K, within 0.5 % after 6/K, whatever the known forces do.
TEST(WrenchObserverTest, ConstantForceIsEstimatedWithFirstOrderLag) {
  ExternalWrenchConfig config;
  config.force_bandwidth = 10.0;
  config.moment_bandwidth = 8.0;
  const Vec3 f_ext(20.0, -12.0, 5.0);
  const Vec3 m_ext(-1.5, 2.0, 0.7);
  Body body;
  WrenchObserver obs;
  obs.Reset(kMass, body.v, body.inertia, body.w);
  double t = 0.0;
  for (int i = 0; i < 3000; ++i) {
    const Vec3 F = KnownForce(t), M = KnownMoment(t);
    body.Step(F + f_ext, M + m_ext);
    t += kDt;
    obs.Update(config, kDt, body.v, body.inertia, body.w, F, M);
    if (i + 1 == 100) {  // t = 1/K
      const double frac = obs.force_W().dot(f_ext) / f_ext.squaredNorm();
      EXPECT_NEAR(frac, 1.0 - std::exp(-1.0), 0.01);
    }
  }
  EXPECT_NEAR((obs.force_W() - f_ext).norm(), 0.0, 5e-3 * f_ext.norm());
  EXPECT_NEAR((obs.moment_W() - m_ext).norm(), 0.0, 5e-3 * m_ext.norm());
}

// When the known forces explain the motion, the estimate stays at zero.
TEST(WrenchObserverTest, NoExternalWrenchGivesZeroEstimate) {
  ExternalWrenchConfig config;
  config.moment_bandwidth = 10.0;
  Body body;
  body.v = Vec3(0.3, -0.1, 0.05);
  WrenchObserver obs;
  obs.Reset(kMass, body.v, body.inertia, body.w);
  double t = 0.0;
  double worst = 0.0;
  for (int i = 0; i < 2000; ++i) {
    const Vec3 F = KnownForce(t), M = KnownMoment(t);
    body.Step(F, M);
    t += kDt;
    obs.Update(config, kDt, body.v, body.inertia, body.w, F, M);
    worst = std::max(worst, obs.force_W().norm() + obs.moment_W().norm());
  }
  EXPECT_LT(worst, 1e-9);
}

// A step push that ends: the estimate rises and decays back, and is clamped to the limits.
TEST(WrenchObserverTest, EstimateIsClampedAndDecaysAfterThePush) {
  ExternalWrenchConfig config;
  config.max_force = 25.0;
  Body body;
  WrenchObserver obs;
  obs.Reset(kMass, body.v, body.inertia, body.w);
  double max_seen = 0.0;
  for (int i = 0; i < 3000; ++i) {
    const Vec3 f_ext = i < 1000 ? Vec3(0.0, 40.0, 0.0) : Vec3::Zero();
    body.Step(f_ext, Vec3::Zero());
    obs.Update(config, kDt, body.v, body.inertia, body.w, Vec3::Zero(), Vec3::Zero());
    max_seen = std::max(max_seen, obs.force_W().cwiseAbs().maxCoeff());
    if (i == 999) {
      EXPECT_NEAR(obs.force_W().y(), 25.0, 1e-9);
    }
  }
  EXPECT_LE(max_seen, 25.0 + 1e-12);
  EXPECT_LT(obs.force_W().norm(), 0.5);
  EXPECT_EQ(obs.moment_W().norm(), 0.0);  // moment observer off by default
}

TEST(WrenchObserverTest, InactiveUntilResetAndAfterDeactivate) {
  ExternalWrenchConfig config;
  WrenchObserver obs;
  obs.Update(config, kDt, Vec3(1, 2, 3), Mat3::Identity(), Vec3::Zero(), Vec3::Zero(),
             Vec3::Zero());
  EXPECT_FALSE(obs.active());
  EXPECT_EQ(obs.force_W().norm(), 0.0);
  obs.Reset(kMass, Vec3::Zero(), Mat3::Identity(), Vec3::Zero());
  obs.Update(config, kDt, Vec3(0.1, 0, 0), Mat3::Identity(), Vec3::Zero(), Vec3::Zero(),
             Vec3::Zero());
  EXPECT_GT(obs.force_W().norm(), 0.0);
  obs.Deactivate();
  EXPECT_FALSE(obs.active());
  EXPECT_EQ(obs.force_W().norm(), 0.0);
}

TEST(WrenchObserverTest, UpdateDoesNotAllocate) {
  ExternalWrenchConfig config;
  config.moment_bandwidth = 5.0;
  WrenchObserver obs;
  obs.Reset(kMass, Vec3::Zero(), Mat3::Identity(), Vec3::Zero());
  test::AllocCounter counter;
  for (int i = 0; i < 100; ++i) {
    obs.Update(config, kDt, Vec3(0.01 * i, 0, 0), Mat3::Identity(), Vec3::Zero(), Vec3::Zero(),
               Vec3::Zero());
  }
  EXPECT_EQ(counter.count(), 0);
}

}  // namespace
}  // namespace hector::control

#include "hector/common/rotation.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "common/alloc_counter.h"

namespace hector {
namespace {

TEST(RotationTest, EulerRoundTrip) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.4, 1.4);
  for (int i = 0; i < 200; ++i) {
    const Vec3 rpy(u(rng), u(rng), 2.0 * u(rng));
    const Vec3 back = EulerZyxFromRotation(RotationFromEulerZyx(rpy));
    EXPECT_NEAR((back - rpy).norm(), 0.0, 1e-12);
  }
}

// omega_W = E(Theta) Theta_dot, checked by finite differences of R(Theta(t)):
// dR/dt R^T = Skew(omega_W).
TEST(RotationTest, EulerRateMapMatchesFiniteDifferences) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.2, 1.2);
  const double h = 1e-6;
  for (int i = 0; i < 100; ++i) {
    const Vec3 rpy(u(rng), u(rng), 2.5 * u(rng));
    const Vec3 rate(u(rng), u(rng), u(rng));
    const Mat3 Rp = RotationFromEulerZyx(rpy + h * rate);
    const Mat3 Rm = RotationFromEulerZyx(rpy - h * rate);
    const Mat3 W = (Rp - Rm) / (2 * h) * RotationFromEulerZyx(rpy).transpose();
    const Vec3 omega_fd(W(2, 1), W(0, 2), W(1, 0));
    EXPECT_NEAR((EulerRateToWorldOmega(rpy) * rate - omega_fd).norm(), 0.0, 1e-7);
    EXPECT_NEAR((WorldOmegaToEulerRate(rpy) * EulerRateToWorldOmega(rpy) - Mat3::Identity())
                    .norm(),
                0.0, 1e-12);
  }
}

TEST(RotationTest, SkewIsCrossProduct) {
  const Vec3 a(1, -2, 3), b(0.5, 4, -1);
  EXPECT_NEAR((Skew(a) * b - a.cross(b)).norm(), 0.0, 1e-15);
}

TEST(RotationTest, WrapAngle) {
  EXPECT_NEAR(WrapAngle(3 * M_PI), M_PI, 1e-12);
  EXPECT_NEAR(WrapAngle(-0.5), -0.5, 1e-15);
  EXPECT_NEAR(WrapAngle(2 * M_PI + 0.1), 0.1, 1e-12);
}

TEST(AllocCounterTest, SeesVectorAndEigenAllocations) {
  test::AllocCounter counter;
  std::vector<double> v(100);
  Eigen::MatrixXd m(10, 10);
  v[0] = m.size();
  EXPECT_GE(counter.count(), 2);
}

}  // namespace
}  // namespace hector

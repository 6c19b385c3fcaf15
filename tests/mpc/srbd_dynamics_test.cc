#include "hector/mpc/srbd_dynamics.h"

#include <gtest/gtest.h>

#include <random>

#include "hector/common/rotation.h"

namespace hector::mpc {
namespace {

SrbdStepInput RandomStepInput(std::mt19937* rng, bool left, bool right) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  SrbdStepInput in;
  in.rpy_lin = Vec3(0.3 * u(*rng), 0.3 * u(*rng), 3.0 * u(*rng));
  in.stance = {left, right};
  for (int leg = 0; leg < kNumLegs; ++leg) {
    in.r_foot[leg] = Vec3(0.1 * u(*rng), 0.1 * u(*rng) + (leg == 0 ? 0.1 : -0.1), -0.46);
    in.R_WF[leg] = RotationFromEulerZyx(Vec3(0.2 * u(*rng), 0.3 * u(*rng), 3.0 * u(*rng)));
  }
  in.payload_held = true;
  in.payload_mass = 3.0;
  in.r_payload = Vec3(0.2, 0.05 * u(*rng), 0.1);
  return in;
}

// SPEC section 4: Theta_dot = E^-1 omega_W, checked against rotation matrices:
// R(Theta + h Theta_dot) R(Theta)^T = exp(h [omega]x) to first order.
TEST(SrbdDynamicsTest, EulerRateMapMatchesRotationFiniteDifferences) {
  std::mt19937 rng(3);
  SrbdParams params;
  for (int i = 0; i < 50; ++i) {
    const SrbdStepInput in = RandomStepInput(&rng, true, true);
    SrbdStep step;
    LinearizeSrbdStep(params, in, 0.04, &step);
    std::uniform_real_distribution<double> u(-2.0, 2.0);
    const Vec3 omega_W(u(rng), u(rng), u(rng));
    const Vec3 rate = step.euler_rate_map * omega_W;
    const double h = 1e-6;
    const Mat3 Rp = RotationFromEulerZyx(in.rpy_lin + h * rate);
    const Mat3 Rm = RotationFromEulerZyx(in.rpy_lin - h * rate);
    const Mat3 W = (Rp - Rm) / (2 * h) * RotationFromEulerZyx(in.rpy_lin).transpose();
    EXPECT_NEAR((Vec3(W(2, 1), W(0, 2), W(1, 0)) - omega_W).norm(), 0.0, 1e-7);
  }
}

// A_k = I + A_c dt, B_k = B_c dt against the continuous right-hand side, for the 5-input
// form, the 12-input form and the structured StepForward.
TEST(SrbdDynamicsTest, DiscreteMatchesContinuousModel) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  SrbdParams params;
  const double dt = 0.03;
  for (int pattern = 0; pattern < 4; ++pattern) {
    const SrbdStepInput in = RandomStepInput(&rng, pattern & 1, pattern & 2);
    SrbdStep step;
    LinearizeSrbdStep(params, in, dt, &step);
    StateVector x;
    for (int i = 0; i < kStateSize; ++i) x[i] = u(rng);
    x[kOne] = 1.0;
    Eigen::VectorXd z(step.num_inputs());
    for (int i = 0; i < z.size(); ++i) z[i] = 50.0 * u(rng);
    WrenchVector w = WrenchVector::Zero();
    for (int s = 0; s < step.num_stance; ++s) {
      Vec3 F, M;
      FootWrenchWorld(step.R_WF[s], z.segment<kFootInputs>(kFootInputs * s), &F, &M);
      // the foot-frame moment has no x component
      EXPECT_NEAR((step.R_WF[s].transpose() * M).x(), 0.0, 1e-12);
      w.segment<3>(3 * step.stance_leg[s]) = F;
      w.segment<3>(6 + 3 * step.stance_leg[s]) = M;
    }
    const StateVector expected = x + dt * ContinuousDerivative(step, x, w);
    StateMatrix A;
    StepInputMatrix B;
    Eigen::Matrix<double, kStateSize, kPaperInputs> B12;
    DiscreteA(step, &A);
    DiscreteB(step, &B);
    DiscreteB12(step, &B12);
    EXPECT_NEAR((A * x + B * z - expected).norm(), 0.0, 1e-12);
    EXPECT_NEAR((A * x + B12 * w - expected).norm(), 0.0, 1e-12);
    StateVector y;
    StepForward(step, x, z.data(), &y);
    EXPECT_NEAR((y - expected).norm(), 0.0, 1e-12);
  }
}

// SPEC section 4: the payload pulls the robot down, and held in front it pitches it forward.
TEST(SrbdDynamicsTest, PayloadPullsDownAndPitchesForward) {
  SrbdParams params;
  SrbdStepInput in;
  in.stance = {true, true};
  in.payload_held = true;
  in.payload_mass = 4.0;
  in.r_payload = Vec3(0.2, 0.0, 0.1);
  SrbdStep step;
  LinearizeSrbdStep(params, in, 0.04, &step);
  EXPECT_NEAR(step.accel_affine.z(), -(16.0 + 4.0) * kGravity / 16.0, 1e-12);
  // r_o x (-m_o g e_z) = (0, 0.2 m_o g, 0): positive pitch (nose down) acceleration
  EXPECT_NEAR(step.angular_affine.y(), 0.2 * 4.0 * kGravity / 0.520, 1e-9);
  EXPECT_NEAR(step.angular_affine.x(), 0.0, 1e-12);
  in.payload_held = false;
  LinearizeSrbdStep(params, in, 0.04, &step);
  EXPECT_NEAR(step.accel_affine.z(), -kGravity, 1e-12);
  EXPECT_NEAR(step.angular_affine.norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace hector::mpc

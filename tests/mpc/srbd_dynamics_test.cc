#include "hector/mpc/srbd_dynamics.h"

#include <gtest/gtest.h>

#include <array>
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
  for (int trial = 0; trial < 8; ++trial) {
    const int pattern = trial % 4;
    SrbdStepInput in = RandomStepInput(&rng, pattern & 1, pattern & 2);
    in.payload_model = trial < 4 ? PayloadModel::kExternalForce : PayloadModel::kCombinedBody;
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

// The two payload models agree on the static balance of a held mass (issue #15 item 3): a
// wrench that holds robot and payload at rest in one holds it in the other: the forces sum
// to (m + m_o) g and the moments about the combined CoM vanish, which is the robot-CoM
// balance with the payload's moment r_o x (-m_o g e_z).
TEST(SrbdDynamicsTest, ExternalForceAndCombinedBodyAgreeOnTheStaticBalance) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  SrbdParams params;
  params.inertia_B << 0.52, 0.01, -0.02, 0.01, 0.49, 0.005, -0.02, 0.005, 0.08;
  for (int i = 0; i < 20; ++i) {
    SrbdStepInput in = RandomStepInput(&rng, true, true);
    in.payload_mass = 8.0 * (0.2 + 0.8 * std::abs(u(rng)));
    in.r_payload = Vec3(0.3 * u(rng), 0.1 * u(rng), 0.2 * u(rng));
    const double m_o = in.payload_mass;
    // a static wrench: vertical forces split unevenly, the left foot's moment balancing the
    // rest about the robot CoM (external-force model)
    const double total = (params.mass + m_o) * kGravity;
    const double share = 0.5 + 0.3 * u(rng);
    const Vec3 F1(0.0, 0.0, share * total), F2(0.0, 0.0, (1.0 - share) * total);
    const Vec3 M2 = Vec3(2.0 * u(rng), 2.0 * u(rng), 0.5 * u(rng));
    const Vec3 weight_moment = in.r_payload.cross(Vec3(0.0, 0.0, -m_o * kGravity));
    const Vec3 M1 =
        -(in.r_foot[0].cross(F1) + in.r_foot[1].cross(F2) + M2 + weight_moment);
    WrenchVector w;
    w << F1, F2, M1, M2;
    StateVector x = StateVector::Zero();
    x[kOne] = 1.0;
    for (PayloadModel model : {PayloadModel::kExternalForce, PayloadModel::kCombinedBody}) {
      in.payload_model = model;
      SrbdStep step;
      LinearizeSrbdStep(params, in, 0.04, &step);
      const StateVector d = ContinuousDerivative(step, x, w);
      EXPECT_LT(d.segment<3>(kVx).norm(), 1e-9) << i;
      EXPECT_LT(d.segment<3>(kWx).norm(), 1e-9) << i;
    }
    // the moments about the combined CoM c = m_o r_o / (m + m_o) vanish
    const Mat3 R_WB = RotationFromEulerZyx(in.rpy_lin);
    const CombinedBody body = CombineWithPayload(params.mass, params.inertia_B, m_o,
                                                 R_WB.transpose() * in.r_payload);
    const Vec3 c_W = R_WB * body.c_B;
    EXPECT_NEAR((c_W - m_o / (params.mass + m_o) * in.r_payload).norm(), 0.0, 1e-12);
    const Vec3 about_c = (in.r_foot[0] - c_W).cross(F1) + (in.r_foot[1] - c_W).cross(F2) + M1 + M2;
    EXPECT_LT(about_c.norm(), 1e-9) << i;
    EXPECT_NEAR(F1.z() + F2.z(), body.mass * kGravity, 1e-9);
  }
}

// Away from the balance they differ as the physics says: the combined body accelerates the
// whole mass m + m_o, the external-force model only m.
TEST(SrbdDynamicsTest, CombinedBodyAcceleratesTheWholeMass) {
  SrbdParams params;
  SrbdStepInput in;
  in.stance = {true, true};
  in.payload_held = true;
  in.payload_mass = 8.0;
  in.r_payload = Vec3(0.25, 0.0, 0.05);
  in.r_foot = {Vec3(0.0, 0.1, -0.46), Vec3(0.0, -0.1, -0.46)};
  WrenchVector w = WrenchVector::Zero();
  w[2] = w[5] = 0.5 * 24.0 * kGravity + 12.0;  // 24 N more than the weight, upwards
  StateVector x = StateVector::Zero();
  x[kOne] = 1.0;
  SrbdStep ext, comb;
  LinearizeSrbdStep(params, in, 0.04, &ext);
  in.payload_model = PayloadModel::kCombinedBody;
  LinearizeSrbdStep(params, in, 0.04, &comb);
  EXPECT_NEAR(ContinuousDerivative(ext, x, w)[kVz], 24.0 / 16.0, 1e-9);
  EXPECT_NEAR(ContinuousDerivative(comb, x, w)[kVz], 24.0 / 24.0, 1e-9);
  EXPECT_DOUBLE_EQ(comb.mass, 24.0);
  // about the combined CoM, I_yy gains m (c_x^2 + c_z^2) + m_o (d_x^2 + d_z^2), d = r_o - c
  const double c = 8.0 / 24.0 * 0.25;
  const double iyy = 0.520 + 16.0 * (c * c + (8.0 / 24.0 * 0.05) * (8.0 / 24.0 * 0.05)) +
                     8.0 * ((0.25 - c) * (0.25 - c) + (0.05 - 8.0 / 24.0 * 0.05) *
                                                           (0.05 - 8.0 / 24.0 * 0.05));
  EXPECT_NEAR(comb.inertia_W_inv.inverse()(1, 1), iyy, 1e-9);
}

// The parallel-axis theorem both ways: the system's inertia about the robot CoM is the
// robot's plus the point payload's, and also the combined one shifted back by c.
TEST(SrbdDynamicsTest, CombinedInertiaObeysTheParallelAxisTheorem) {
  const Mat3 I_B = Vec3(0.54, 0.52, 0.07).asDiagonal();
  const Vec3 r_o(0.3, -0.05, 0.12);
  const double m = 16.0, m_o = 8.0;
  const CombinedBody body = CombineWithPayload(m, I_B, m_o, r_o);
  auto point = [](double mass, const Vec3& r) {
    return Mat3(mass * (r.squaredNorm() * Mat3::Identity() - r * r.transpose()));
  };
  const Mat3 about_robot_com = I_B + point(m_o, r_o);
  EXPECT_NEAR((body.inertia_B + point(body.mass, body.c_B) - about_robot_com).norm(), 0.0,
              1e-12);
  EXPECT_TRUE(body.inertia_B.isApprox(body.inertia_B.transpose(), 1e-14));
}

// payload_model off: a held payload changes nothing in the dynamics.
TEST(SrbdDynamicsTest, PayloadModelOffIgnoresTheHeldPayload) {
  std::mt19937 rng(13);
  SrbdParams params;
  SrbdStepInput in = RandomStepInput(&rng, true, false);
  in.payload_model = PayloadModel::kOff;
  SrbdStep off, none;
  LinearizeSrbdStep(params, in, 0.04, &off);
  in.payload_held = false;
  in.payload_model = PayloadModel::kExternalForce;
  LinearizeSrbdStep(params, in, 0.04, &none);
  EXPECT_EQ(off.accel_affine, none.accel_affine);
  EXPECT_EQ(off.angular_affine, none.angular_affine);
  EXPECT_EQ(off.B_omega[0], none.B_omega[0]);
  EXPECT_EQ(off.velocity_gain, none.velocity_gain);
}

}  // namespace
}  // namespace hector::mpc

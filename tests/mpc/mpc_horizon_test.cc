#include "hector/mpc/mpc_horizon.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <array>
#include <cmath>

#include "common/alloc_counter.h"
#include "hector/common/error.h"
#include "hector/common/rotation.h"
#include "mpc/mpc_test_util.h"

namespace hector::mpc {
namespace {

using test::Scenario;

// predicted CoM of step k used by the linearization: foot position minus its lever arm
Vec3 LinearizationCom(const MpcHorizon& hz, const FootPlan& feet, int k) {
  const SrbdStep& st = hz.steps[k];
  HECTOR_DEMAND(st.num_stance > 0);
  const int leg = st.stance_leg[0];
  return feet.p_WF[leg][k] - st.r_foot[0];
}

// Euler rates of a body with Z-Y-X angles rpy turning at omega_W, by central differences of
// the rotation R(t) = exp([omega_W]x t) R(rpy)
Vec3 EulerRateByDifferences(const Vec3& rpy, const Vec3& omega_W) {
  const double eps = 1e-6;
  const Mat3 R = RotationFromEulerZyx(rpy);
  const auto turned = [&](double t) {
    const Mat3 dR = Eigen::AngleAxisd(omega_W.norm() * t, omega_W.normalized()).toRotationMatrix();
    return EulerZyxFromRotation(dR * R);
  };
  return (turned(eps) - turned(-eps)) / (2 * eps);
}

// The inputs that hold a robot at rest: every stance foot carries nominal_fz, nothing else.
Eigen::VectorXd NominalInputs(const MpcHorizon& hz) {
  Eigen::VectorXd U = Eigen::VectorXd::Zero(hz.num_inputs);
  for (int k = 0; k < hz.horizon; ++k) {
    for (int s = 0; s < hz.steps[k].num_stance; ++s) {
      U[hz.input_offset[k] + kFootInputs * s + kFz] = hz.nominal_fz[k];
    }
  }
  return U;
}

MpcHorizon Build(const Scenario& sc) {
  MpcHorizon hz;
  hz.Allocate(sc.config.horizon);
  BuildHorizon(sc.params, sc.config, sc.input, &hz);
  return hz;
}

TEST(MpcHorizonTest, StanceStepsAndLayoutFollowTheSchedule) {
  const Scenario sc(12, 0.04, /*walking=*/true);
  const MpcHorizon hz = Build(sc);
  ASSERT_EQ(hz.horizon, 12);
  EXPECT_DOUBLE_EQ(hz.dt, 0.04);
  int n = 0, m = 0, single = 0;
  for (int k = 0; k < hz.horizon; ++k) {
    const SrbdStep& st = hz.steps[k];
    EXPECT_EQ(st.num_stance, sc.schedule.StanceCount(k)) << k;
    // stance slots list exactly the legs in contact, left before right
    int slot = 0;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      if (sc.schedule.sigma[leg][k] == 0) continue;
      EXPECT_EQ(st.stance_leg[slot], leg) << k;
      ++slot;
    }
    single += st.num_stance == 1 ? 1 : 0;
    // five QP variables and rows_per_foot rows per stance foot, step after step
    EXPECT_EQ(hz.input_offset[k], n) << k;
    EXPECT_EQ(hz.row_offset[k], m) << k;
    n += kFootInputs * st.num_stance;
    m += hz.rows_per_foot * st.num_stance;
  }
  EXPECT_GT(single, 0);  // the walking gait has single-support steps
  EXPECT_EQ(hz.input_offset[hz.horizon], n);
  EXPECT_EQ(hz.row_offset[hz.horizon], m);
  EXPECT_EQ(hz.num_inputs, n);
  EXPECT_EQ(hz.num_rows, m);
  EXPECT_EQ(hz.rows_per_foot, kFootRowsFlat);
}

TEST(MpcHorizonTest, StandingHasTwoStanceFeetAtEveryStep) {
  const Scenario sc(10, 0.04, /*walking=*/false);
  const MpcHorizon hz = Build(sc);
  for (int k = 0; k < hz.horizon; ++k) EXPECT_EQ(hz.steps[k].num_stance, 2) << k;
  EXPECT_EQ(hz.num_inputs, 10 * 2 * kFootInputs);
  EXPECT_EQ(hz.num_rows, 10 * 2 * kFootRowsFlat);
}

TEST(MpcHorizonTest, StanceReferenceHoldsTheSetPointAndLinearizesWhereTheRobotIs) {
  Scenario sc(10, 0.04, /*walking=*/false, /*push=*/2.0);
  const MpcHorizon hz = Build(sc);
  const Vec3 p0 = sc.input.x0.segment<3>(kPx);
  for (int k = 0; k <= hz.horizon; ++k) {
    // the reference is not dragged along by the pushed state (SPEC section 6)
    EXPECT_TRUE(hz.x_ref.col(k).segment<3>(kPx).isApprox(sc.input.setpoint.p_W, 1e-12)) << k;
    EXPECT_NEAR(hz.x_ref(kYaw, k), sc.input.setpoint.rpy.z(), 1e-12) << k;
    EXPECT_DOUBLE_EQ(hz.x_ref(kOne, k), 1.0);
  }
  // the lever arms are taken from the measured CoM (the set point shifted to start at x0)
  for (int k = 0; k < hz.horizon; ++k) {
    EXPECT_TRUE(LinearizationCom(hz, sc.feet, k).isApprox(p0, 1e-12)) << k;
    for (int s = 0; s < 2; ++s) {
      const int leg = hz.steps[k].stance_leg[s];
      EXPECT_TRUE((p0 + hz.steps[k].r_foot[s]).isApprox(sc.feet.p_WF[leg][k], 1e-12));
    }
  }
}

TEST(MpcHorizonTest, WalkingLeverArmsFollowTheReferenceCom) {
  const Scenario sc(10, 0.04, /*walking=*/true);
  const MpcHorizon hz = Build(sc);
  // the reference CoM moves at the commanded 0.3 m/s along W x from the measured CoM
  for (int k = 0; k < hz.horizon; ++k) {
    const Vec3 p_c = LinearizationCom(hz, sc.feet, k);
    EXPECT_NEAR(p_c.x(), sc.input.x0[kPx] + 0.3 * 0.04 * k, 1e-12) << k;
    EXPECT_NEAR(p_c.y(), sc.input.x0[kPy], 1e-12) << k;
    EXPECT_NEAR(p_c.z(), sc.input.setpoint.p_W.z(), 1e-12) << k;
  }
  // the reference state carries the commanded velocity
  EXPECT_NEAR(hz.x_ref(kVx, 3), 0.3, 1e-12);
  EXPECT_NEAR(hz.x_ref(kPx, 5) - hz.x_ref(kPx, 4), 0.3 * 0.04, 1e-12);
}

TEST(MpcHorizonTest, FootholdsOfFutureStancesAreThePlannedOnes) {
  const Scenario sc(10, 0.04, /*walking=*/true);
  const MpcHorizon hz = Build(sc);
  // a leg that touches down inside the horizon stands on the planned foothold (x = 0.12)
  bool seen_touchdown = false;
  for (int k = 1; k < hz.horizon; ++k) {
    for (int s = 0; s < hz.steps[k].num_stance; ++s) {
      const int leg = hz.steps[k].stance_leg[s];
      const Vec3 p_WF = LinearizationCom(hz, sc.feet, k) + hz.steps[k].r_foot[s];
      EXPECT_TRUE(p_WF.isApprox(sc.feet.p_WF[leg][k], 1e-12)) << k;
      if (sc.schedule.sigma[leg][k - 1] == 0) {
        seen_touchdown = true;
        EXPECT_NEAR(p_WF.x(), 0.12, 1e-12) << k;
      }
    }
  }
  EXPECT_TRUE(seen_touchdown);
}

TEST(MpcHorizonTest, LinearizationUsesCurrentRollPitchAndPredictedYaw) {
  Scenario sc(10, 0.04, /*walking=*/true);
  sc.input.x0[kRoll] = 0.05;
  sc.input.x0[kPitch] = -0.08;
  sc.input.x0[kYaw] = 0.3;
  sc.input.command.yaw_rate = 1.0;
  const MpcHorizon hz = Build(sc);
  const Vec3 omega_W(0.2, -0.4, 0.9);
  for (int k = 0; k < hz.horizon; ++k) {
    const double yaw_k = 0.3 + 1.0 * 0.04 * k;
    EXPECT_NEAR(hz.x_ref(kYaw, k), yaw_k, 1e-12) << k;
    const Vec3 rpy(0.05, -0.08, yaw_k);
    // Theta_dot = T omega_W at the linearization point (checked against the rotation itself)
    const Vec3 rate = hz.steps[k].euler_rate_map * omega_W;
    EXPECT_TRUE(rate.isApprox(EulerRateByDifferences(rpy, omega_W), 1e-7)) << k;
    // the inertia in W is the body inertia turned by the same rotation
    const Mat3 R_WB = RotationFromEulerZyx(rpy);
    const Mat3 inertia_W = R_WB * sc.params.inertia_B * R_WB.transpose();
    EXPECT_TRUE((hz.steps[k].inertia_W_inv * inertia_W).isIdentity(1e-12)) << k;
  }
}

TEST(MpcHorizonTest, NominalInputsHoldAStandingRobotAtItsSetPoint) {
  const Scenario sc(10, 0.04, /*walking=*/false);
  const MpcHorizon hz = Build(sc);
  // each foot carries half the weight (the default input reference is "gravity")
  for (int k = 0; k < hz.horizon; ++k) {
    EXPECT_NEAR(hz.nominal_fz[k], sc.params.mass * kGravity / 2.0, 1e-9) << k;
  }
  const Eigen::VectorXd U = NominalInputs(hz);
  Eigen::MatrixXd X(kStateSize, hz.horizon + 1);
  RolloutHorizon(hz, U, &X);
  for (int k = 0; k <= hz.horizon; ++k) {
    EXPECT_TRUE(X.col(k).isApprox(hz.x_ref.col(k), 1e-12)) << k << "\n" << X.col(k).transpose();
  }
  EXPECT_NEAR(HorizonCost(hz, U), 0.0, 1e-18);
}

TEST(MpcHorizonTest, RolloutIsCausalAndCostGrowsAwayFromTheNominalInputs) {
  const Scenario sc(10, 0.04, /*walking=*/false);
  const MpcHorizon hz = Build(sc);
  const Eigen::VectorXd U0 = NominalInputs(hz);
  Eigen::VectorXd U = U0;
  U[hz.input_offset[4] + kFx] += 10.0;  // a forward push of the ground at step 4
  Eigen::MatrixXd X0(kStateSize, hz.horizon + 1), X(kStateSize, hz.horizon + 1);
  RolloutHorizon(hz, U0, &X0);
  RolloutHorizon(hz, U, &X);
  for (int k = 0; k <= 4; ++k) EXPECT_TRUE(X.col(k).isApprox(X0.col(k), 1e-14)) << k;
  // one step later the CoM moves forward at F dt / m
  EXPECT_NEAR(X(kVx, 5) - X0(kVx, 5), 10.0 * 0.04 / sc.params.mass, 1e-12);
  EXPECT_GT(X(kPx, hz.horizon), X0(kPx, hz.horizon));
  EXPECT_GT(HorizonCost(hz, U), HorizonCost(hz, U0));
}

TEST(MpcHorizonTest, StepWrenchPutsStanceForcesAtTheirLegAndZeroAtSwingLegs) {
  const Scenario sc(10, 0.04, /*walking=*/true);
  const MpcHorizon hz = Build(sc);
  Eigen::VectorXd U = Eigen::VectorXd::LinSpaced(hz.num_inputs, 1.0, hz.num_inputs);
  for (int k = 0; k < hz.horizon; ++k) {
    WrenchVector w;
    StepWrench(hz, U, k, &w);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      if (sc.schedule.sigma[leg][k] == 0) {
        EXPECT_TRUE(w.segment<3>(3 * leg).isZero()) << k;
        EXPECT_TRUE(w.segment<3>(6 + 3 * leg).isZero()) << k;
      }
    }
    for (int s = 0; s < hz.steps[k].num_stance; ++s) {
      const int leg = hz.steps[k].stance_leg[s];
      const int at = hz.input_offset[k] + kFootInputs * s;
      EXPECT_TRUE(w.segment<3>(3 * leg).isApprox(U.segment<3>(at), 1e-14)) << k;
      // flat feet: M_W = [0; M_y; M_z]
      EXPECT_TRUE(w.segment<3>(6 + 3 * leg).isApprox(Vec3(0.0, U[at + kMy], U[at + kMz]), 1e-14));
    }
  }
}

TEST(MpcHorizonTest, PayloadWeighsOnTheStepsThatHoldItAndTurnsWithTheYaw) {
  Scenario sc(10, 0.04, /*walking=*/true);
  sc.input.command.yaw_rate = 1.5;
  const double m_o = 4.0;
  sc.input.r_payload_W = Vec3(0.3, 0.05, 0.1);
  // picked up at step 3, held to the end of the horizon
  for (int k = 0; k < 10; ++k) {
    sc.schedule.sigma_o[k] = k >= 3 ? 1 : 0;
    sc.schedule.m_o[k] = k >= 3 ? m_o : 0.0;
  }
  const MpcHorizon hz = Build(sc);
  const double m = sc.params.mass;
  for (int k = 0; k < hz.horizon; ++k) {
    const SrbdStep& st = hz.steps[k];
    const bool held = k >= 3;
    // SPEC section 4: m dv/dt = sum F - (m + sigma_o m_o) g e_z
    EXPECT_NEAR(st.accel_affine.z(), -(m + (held ? m_o : 0.0)) * kGravity / m, 1e-12) << k;
    // the payload's moment about the CoM, r_o x (-m_o g e_z), recovered through I_W
    const Vec3 moment = st.inertia_W_inv.inverse() * st.angular_affine;
    if (!held) {
      EXPECT_LT(moment.norm(), 1e-9) << k;
      continue;
    }
    // the payload is in the hands: its lever arm turns with the predicted yaw
    const Vec3 r_o = RotZ(1.5 * 0.04 * k) * sc.input.r_payload_W;
    EXPECT_NEAR(moment.x(), -m_o * kGravity * r_o.y(), 1e-9) << k;
    EXPECT_NEAR(moment.y(), m_o * kGravity * r_o.x(), 1e-9) << k;
    EXPECT_NEAR(moment.z(), 0.0, 1e-9) << k;
  }
  // u_nom is the load held now (not yet the payload), so the pick-up is left to the QP
  for (int k = 0; k < hz.horizon; ++k) {
    EXPECT_NEAR(hz.nominal_fz[k], m * kGravity / hz.steps[k].num_stance, 1e-9) << k;
  }
}

TEST(MpcHorizonTest, LegsMomentumPlanIsAKnownMomentOnTheModelledAxes) {
  Scenario sc(10, 0.04, /*walking=*/true);
  LegMomentumPlan legs;
  legs.steps = 10;
  for (int k = 0; k <= 10; ++k) legs.L_W[k] = Vec3(0.01 * k, -0.02 * k * k, 0.05 * std::sin(k));
  legs.first_dt = 0.005;
  legs.L_first_W = Vec3(0.001, 0.002, 0.004);
  sc.input.legs = &legs;
  const MpcHorizon without = Build([&] {
    Scenario plain = sc;
    plain.input.legs = nullptr;
    return plain;
  }());
  for (const Vec3& axes : {Vec3(0.0, 0.0, 1.0), Vec3(1.0, 1.0, 1.0)}) {
    legs.axes = axes;
    const MpcHorizon hz = Build(sc);
    for (int k = 0; k < hz.horizon; ++k) {
      // m_legs = -dL/dt over the step (the first step over its own interval), masked
      const Vec3 expected =
          k == 0 ? Vec3(-(legs.L_first_W - legs.L_W[0]) / legs.first_dt)
                 : Vec3(-(legs.L_W[k + 1] - legs.L_W[k]) / 0.04);
      const Vec3 moment = hz.steps[k].inertia_W_inv.inverse() *
                          (hz.steps[k].angular_affine - without.steps[k].angular_affine);
      EXPECT_LT((moment - expected.cwiseProduct(axes)).norm(), 1e-9) << k;
      // nothing else changes: inputs, translation
      EXPECT_EQ(hz.steps[k].B_omega[0], without.steps[k].B_omega[0]);
      EXPECT_EQ(hz.steps[k].accel_affine, without.steps[k].accel_affine);
    }
  }
}

TEST(MpcHorizonTest, HeldPayloadAndExternalForceSetTheNominalNormalForce) {
  Scenario sc(10, 0.04, /*walking=*/false);
  const double m_o = 8.0;
  sc.input.f_ext_W = Vec3(15.0, -5.0, 20.0);  // a push up and forward at the CoM
  // held now, released at step 6
  for (int k = 0; k < 10; ++k) {
    sc.schedule.sigma_o[k] = k < 6 ? 1 : 0;
    sc.schedule.m_o[k] = k < 6 ? m_o : 0.0;
  }
  const MpcHorizon hz = Build(sc);
  const double m = sc.params.mass;
  for (int k = 0; k < hz.horizon; ++k) {
    // two feet share what gravity and the push leave: ((m + m_o) g - f_z) / 2
    EXPECT_NEAR(hz.nominal_fz[k], ((m + m_o) * kGravity - 20.0) / 2.0, 1e-9) << k;
    const double held = k < 6 ? m_o : 0.0;
    EXPECT_TRUE(hz.steps[k].accel_affine.isApprox(
        Vec3(15.0 / m, -5.0 / m, (20.0 - (m + held) * kGravity) / m), 1e-12)) << k;
  }
}

TEST(MpcHorizonTest, ATiltedStanceFootSwitchesToSlopedRows) {
  Scenario sc(10, 0.04, /*walking=*/false);
  const Mat3 tilted = RotY(0.2);
  sc.feet.SetFixed({Vec3(0.0, 0.1, 0.0), Vec3(0.0, -0.1, 0.0)}, {tilted, Mat3::Identity()}, 10);
  const MpcHorizon hz = Build(sc);
  EXPECT_EQ(hz.rows_per_foot, kFootRowsSloped);
  EXPECT_EQ(hz.num_rows, 10 * 2 * kFootRowsSloped);
  EXPECT_EQ(hz.row_offset[1], 2 * kFootRowsSloped);
  // its moments are about the foot's own axes: M_W = R_WF [0; M_y; M_z]
  Eigen::VectorXd U = Eigen::VectorXd::Zero(hz.num_inputs);
  U[kMz] = 1.0;
  WrenchVector w;
  StepWrench(hz, U, 0, &w);
  EXPECT_TRUE(w.segment<3>(6).isApprox(tilted.col(2), 1e-14));
}

TEST(MpcHorizonTest, TiltedSwingFootKeepsFlatRows) {
  Scenario sc(10, 0.04, /*walking=*/true);
  // tilt the left foot only where it is in swing: the QP never sees it
  for (int k = 0; k < 10; ++k) {
    if (sc.schedule.sigma[kLeft][k] == 0) sc.feet.R_WF[kLeft][k] = RotX(0.3);
  }
  EXPECT_EQ(Build(sc).rows_per_foot, kFootRowsFlat);
}

TEST(MpcHorizonTest, GivenReferenceIsUsedAsIs) {
  Scenario sc(8, 0.03, /*walking=*/true);
  Eigen::MatrixXd x_ref = Eigen::MatrixXd::Zero(kStateSize, 9);
  for (int k = 0; k <= 8; ++k) {
    x_ref(kPx, k) = 0.02 * k;
    x_ref(kPz, k) = 0.5 - 0.01 * k;
    x_ref(kOne, k) = 1.0;
  }
  sc.input.x_ref = &x_ref;
  const MpcHorizon hz = Build(sc);
  EXPECT_TRUE(hz.x_ref.leftCols(9) == x_ref);
}

TEST(MpcHorizonTest, ConstantStateIsForcedToOne) {
  Scenario sc(10, 0.04, /*walking=*/false);
  sc.input.x0[kOne] = 0.0;
  EXPECT_DOUBLE_EQ(Build(sc).x0[kOne], 1.0);
}

TEST(MpcHorizonTest, RebuildingDoesNotAllocate) {
  Scenario sc(50, 0.03, /*walking=*/true);
  MpcHorizon hz;
  hz.Allocate(50);
  BuildHorizon(sc.params, sc.config, sc.input, &hz);
  Scenario other(30, 0.03, /*walking=*/false, /*push=*/1.0);
  hector::test::AllocCounter counter;
  for (int i = 0; i < 5; ++i) {
    BuildHorizon(sc.params, sc.config, sc.input, &hz);
    BuildHorizon(other.params, other.config, other.input, &hz);
  }
  EXPECT_EQ(counter.count(), 0);
  EXPECT_EQ(hz.horizon, 30);
}

}  // namespace
}  // namespace hector::mpc

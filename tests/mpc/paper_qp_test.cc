#include "hector/mpc/paper_qp.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "hector/mpc/contact_constraints.h"
#include "mpc/mpc_test_util.h"

namespace hector::mpc {
namespace {

using test::Scenario;

MpcHorizon Build(const Scenario& sc) {
  MpcHorizon hz;
  hz.Allocate(sc.config.horizon);
  BuildHorizon(sc.params, sc.config, sc.input, &hz);
  return hz;
}

// the paper's inputs [F1; F2; M1; M2] per step of 5-input inputs U
Eigen::VectorXd PaperInputs(const MpcHorizon& hz, const Eigen::VectorXd& U) {
  Eigen::VectorXd u(kPaperInputs * hz.horizon);
  for (int k = 0; k < hz.horizon; ++k) {
    WrenchVector w;
    StepWrench(hz, U, k, &w);
    u.segment<kPaperInputs>(kPaperInputs * k) = w;
  }
  return u;
}

// each stance foot carries its share of the weight, plus a small random wrench
Eigen::VectorXd FeasibleInputs(const MpcHorizon& hz, std::mt19937* rng) {
  std::uniform_real_distribution<double> small(-1.0, 1.0);
  Eigen::VectorXd U = Eigen::VectorXd::Zero(hz.num_inputs);
  for (int k = 0; k < hz.horizon; ++k) {
    for (int s = 0; s < hz.steps[k].num_stance; ++s) {
      const int at = hz.input_offset[k] + kFootInputs * s;
      U[at + kFx] = small(*rng);
      U[at + kFy] = small(*rng);
      U[at + kFz] = hz.nominal_fz[k] + 5.0 * small(*rng);
      U[at + kMy] = 0.1 * small(*rng);
      U[at + kMz] = 0.1 * small(*rng);
    }
  }
  return U;
}

double RowViolation(const qp::QpProblem& qp, const Eigen::VectorXd& u) {
  const Eigen::VectorXd Au = qp.A * u;
  double v = 0.0;
  for (int i = 0; i < Au.size(); ++i) v = std::max({v, qp.lbA[i] - Au[i], Au[i] - qp.ubA[i]});
  return v;
}

TEST(PaperQpTest, SizesAreTwelveInputsPerStepAndTwelveRowsPerStanceFoot) {
  for (bool walking : {false, true}) {
    const Scenario sc(10, 0.04, walking);
    const MpcHorizon hz = Build(sc);
    qp::QpProblem qp;
    BuildPaperQp(hz, sc.config.r_weights, &qp);
    int stance = 0;
    for (int k = 0; k < hz.horizon; ++k) stance += hz.steps[k].num_stance;
    EXPECT_EQ(qp.g.size(), kPaperInputs * 10) << walking;
    EXPECT_EQ(qp.A.rows(), kPaperFootRows * stance) << walking;
    EXPECT_EQ(qp.A.cols(), kPaperInputs * 10) << walking;
    EXPECT_TRUE(qp.H.isApprox(qp.H.transpose(), 1e-12));
  }
}

TEST(PaperQpTest, SwingFeetHaveNoForceAndNoMoment) {
  const Scenario sc(10, 0.04, /*walking=*/true);
  const MpcHorizon hz = Build(sc);
  qp::QpProblem qp;
  BuildPaperQp(hz, sc.config.r_weights, &qp);
  int swing_steps = 0;
  for (int k = 0; k < hz.horizon; ++k) {
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const bool stance = sc.schedule.sigma[leg][k] != 0;
      for (int c : {3 * leg, 3 * leg + 1, 3 * leg + 2, 6 + 3 * leg, 7 + 3 * leg, 8 + 3 * leg}) {
        const int i = kPaperInputs * k + c;
        if (stance) {
          EXPECT_LT(qp.lb[i], qp.ub[i]) << k << " " << c;
        } else {
          EXPECT_EQ(qp.lb[i], 0.0) << k << " " << c;
          EXPECT_EQ(qp.ub[i], 0.0) << k << " " << c;
        }
      }
      swing_steps += stance ? 0 : 1;
    }
  }
  EXPECT_GT(swing_steps, 0);
}

TEST(PaperQpTest, ObjectiveEqualsTheHorizonCostOfTheSameWrenches) {
  std::mt19937 rng(5);
  for (bool walking : {false, true}) {
    const Scenario sc(10, 0.04, walking, /*push=*/1.5);
    const MpcHorizon hz = Build(sc);
    qp::QpProblem qp;
    BuildPaperQp(hz, sc.config.r_weights, &qp);
    for (int trial = 0; trial < 5; ++trial) {
      const Eigen::VectorXd U = FeasibleInputs(hz, &rng);
      const double cost = HorizonCost(hz, U);
      EXPECT_NEAR(qp::Objective(qp, PaperInputs(hz, U)), cost, 1e-9 * (1.0 + cost)) << walking;
    }
  }
}

TEST(PaperQpTest, FeasibleWrenchesSatisfyTheRowsAndAFootRollMomentDoesNot) {
  std::mt19937 rng(9);
  const Scenario sc(10, 0.04, /*walking=*/false);
  const MpcHorizon hz = Build(sc);
  qp::QpProblem qp;
  BuildPaperQp(hz, sc.config.r_weights, &qp);
  Eigen::VectorXd u = PaperInputs(hz, FeasibleInputs(hz, &rng));
  EXPECT_LE(RowViolation(qp, u), 1e-9);
  // a line foot has no moment about its own x axis (M_f,x = 0 is an equality row)
  u[6] += 0.5;  // left foot M_x in W (flat foot: its own x axis) at step 0
  EXPECT_GT(RowViolation(qp, u), 0.4);
}

}  // namespace
}  // namespace hector::mpc

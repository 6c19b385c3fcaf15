// Tests of the stage-wise QP types and their dense form (qp/ocp_qp.h): sizes, that the dense
// form's objective and rows are the OCP's (checked stage by stage at random points), and the
// solution mapping in both directions.
#include "hector/qp/ocp_qp.h"

#include <gtest/gtest.h>

#include <random>

#include "hector/common/error.h"

namespace hector::qp {
namespace {

// a random OCP of dims with every block filled (Q and R symmetric)
OcpQp RandomOcp(const OcpDims& d, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  OcpQp ocp(d);
  for (OcpStage& s : ocp.stages) {
    for (Eigen::MatrixXd* m : {&s.A, &s.B, &s.Q, &s.S, &s.R, &s.C, &s.D}) {
      for (Eigen::Index i = 0; i < m->size(); ++i) m->data()[i] = normal(rng);
    }
    s.Q = (s.Q + s.Q.transpose()).eval();
    s.R = (s.R + s.R.transpose()).eval();
    for (Eigen::VectorXd* v : {&s.b, &s.q, &s.r, &s.lbx, &s.ubx, &s.lbu, &s.ubu, &s.lg, &s.ug}) {
      for (Eigen::Index i = 0; i < v->size(); ++i) (*v)(i) = normal(rng);
    }
  }
  ocp.objective_constant = 3.5;
  return ocp;
}

const OcpDims kDims{3, {0, 2, 3, 2}, {2, 1, 2, 0}, {1, 2, 0, 1}};

TEST(OcpQpTest, DimsAndDenseFormSizes) {
  EXPECT_EQ(kDims.num_variables(), 12);
  const QpDims d = DenseFormDims(kDims);
  EXPECT_EQ(d.n, 12);
  EXPECT_EQ(d.m, 4 + (2 + 3 + 2));  // general rows, then dynamics rows
  const OcpQp ocp(kDims);
  EXPECT_EQ(ocp.stages.size(), 4u);
  EXPECT_EQ(ocp.stages[0].A.rows(), 2);
  EXPECT_EQ(ocp.stages[0].A.cols(), 0);
  EXPECT_EQ(ocp.stages[3].b.size(), 0);
  EXPECT_TRUE((ocp.stages[1].lbx.array() <= -kInf).all());
}

// at any z the dense form's objective is the OCP's sum of stage costs plus the constant, its
// general rows are C x + D u and its dynamics rows A x + B u - x_next (bounds -b)
TEST(OcpQpTest, DenseFormIsTheOcp) {
  const OcpQp ocp = RandomOcp(kDims, 3);
  const QpProblem p = OcpToQp(ocp);
  ASSERT_EQ(p.dims(), DenseFormDims(kDims));
  EXPECT_EQ(p.objective_constant, 3.5);
  EXPECT_EQ(p.H, p.H.transpose());
  std::mt19937 rng(4);
  std::normal_distribution<double> normal;
  const Eigen::VectorXd z = Eigen::VectorXd::NullaryExpr(p.dims().n, [&] { return normal(rng); });
  double f = ocp.objective_constant;
  int oz = 0, row = 0;
  const Eigen::VectorXd Az = p.A * z;
  for (int k = 0; k <= kDims.N; ++k) {
    const OcpStage& s = ocp.stages[k];
    const int nu = kDims.nu[k], nx = kDims.nx[k];
    const Eigen::VectorXd u = z.segment(oz, nu), x = z.segment(oz + nu, nx);
    f += 0.5 * (x.dot(s.Q * x) + u.dot(s.R * u)) + u.dot(s.S * x) + s.q.dot(x) + s.r.dot(u);
    EXPECT_TRUE(p.lb.segment(oz, nu) == s.lbu && p.ub.segment(oz + nu, nx) == s.ubx);
    const Eigen::VectorXd g = s.C * x + s.D * u;
    if (kDims.ng[k] > 0) {
      EXPECT_LE((Az.segment(row, kDims.ng[k]) - g).cwiseAbs().maxCoeff(), 1e-12);
    }
    EXPECT_TRUE(p.lbA.segment(row, kDims.ng[k]) == s.lg && p.ubA.segment(row, kDims.ng[k]) == s.ug);
    row += kDims.ng[k];
    if (k < kDims.N) {
      const int nx1 = kDims.nx[k + 1];
      const Eigen::VectorXd x1 = z.segment(oz + nu + nx + kDims.nu[k + 1], nx1);
      const Eigen::VectorXd dyn = s.A * x + s.B * u - x1;
      EXPECT_LE((Az.segment(row, nx1) - dyn).cwiseAbs().maxCoeff(), 1e-12) << "stage " << k;
      EXPECT_TRUE(p.lbA.segment(row, nx1) == -s.b && p.ubA.segment(row, nx1) == -s.b);
      row += nx1;
    }
    oz += nu + nx;
  }
  EXPECT_NEAR(Objective(p, z), f, 1e-12 * std::max(1.0, std::abs(f)));
}

TEST(OcpQpTest, SolutionMapsBothWays) {
  std::mt19937 rng(5);
  std::normal_distribution<double> normal;
  OcpSolution sol(kDims);
  for (auto* vs : {&sol.x, &sol.u, &sol.pi, &sol.y_x, &sol.y_u, &sol.y_g}) {
    for (Eigen::VectorXd& v : *vs) {
      for (Eigen::Index i = 0; i < v.size(); ++i) v(i) = normal(rng);
    }
  }
  sol.info.iterations = 7;
  QpSolution dense(DenseFormDims(kDims));
  OcpSolutionToQp(sol, &dense);
  EXPECT_EQ(dense.info.iterations, 7);
  // layout: z = [u_0; x_0; u_1; ...], y_constraint = [y_g_0; pi_0; y_g_1; pi_1; ...]
  EXPECT_EQ(dense.x.segment(2, 1), sol.u[1]);
  EXPECT_EQ(dense.x.segment(3, 2), sol.x[1]);
  EXPECT_EQ(dense.y_constraint.segment(1, 2), sol.pi[0]);
  EXPECT_EQ(dense.y_constraint.segment(3, 2), sol.y_g[1]);
  OcpSolution back(kDims);
  QpSolutionToOcp(dense, &back);
  for (int k = 0; k <= kDims.N; ++k) {
    EXPECT_EQ(back.u[k], sol.u[k]);
    EXPECT_EQ(back.x[k], sol.x[k]);
    EXPECT_EQ(back.y_u[k], sol.y_u[k]);
    EXPECT_EQ(back.y_x[k], sol.y_x[k]);
    EXPECT_EQ(back.y_g[k], sol.y_g[k]);
    if (k < kDims.N) {
      EXPECT_EQ(back.pi[k], sol.pi[k]);
    }
  }
  EXPECT_EQ(back.info.iterations, 7);
}


// --- more properties of the same types ---

// an MPC-shaped OCP: no state at stage 0 (x0 folded into b_0), 12 states after, inputs
// 10 / 5 / 10 and none at the end, rows per stage
OcpDims MpcLikeDims() {
  OcpDims d;
  d.N = 3;
  d.nx = {0, 12, 12, 12};
  d.nu = {10, 5, 10, 0};
  d.ng = {20, 10, 20, 0};
  return d;
}

TEST(OcpQpTest, NumVariablesCountsStatesAndInputs) {
  EXPECT_EQ(MpcLikeDims().num_variables(), 0 + 10 + 12 + 5 + 12 + 10 + 12 + 0);
  OcpDims dense;  // a dense QP is the single stage N = 0
  dense.nx = {0};
  dense.nu = {7};
  dense.ng = {3};
  EXPECT_EQ(dense.num_variables(), 7);
}

TEST(OcpQpTest, StagesAreSizedByTheirDimsWithInfiniteBounds) {
  const OcpDims d = MpcLikeDims();
  const OcpQp qp(d);
  ASSERT_EQ(qp.stages.size(), 4u);
  EXPECT_EQ(qp.dims, d);
  for (int k = 0; k <= d.N; ++k) {
    const OcpStage& s = qp.stages[k];
    const int nx1 = k < d.N ? d.nx[k + 1] : 0;  // no dynamics after the last stage
    EXPECT_EQ(s.A.rows(), nx1);
    EXPECT_EQ(s.A.cols(), d.nx[k]);
    EXPECT_EQ(s.B.rows(), nx1);
    EXPECT_EQ(s.B.cols(), d.nu[k]);
    EXPECT_EQ(s.b.size(), nx1);
    EXPECT_EQ(s.Q.rows(), d.nx[k]);
    EXPECT_EQ(s.S.rows(), d.nu[k]);
    EXPECT_EQ(s.S.cols(), d.nx[k]);
    EXPECT_EQ(s.R.rows(), d.nu[k]);
    EXPECT_EQ(s.C.rows(), d.ng[k]);
    EXPECT_EQ(s.C.cols(), d.nx[k]);
    EXPECT_EQ(s.D.cols(), d.nu[k]);
    EXPECT_TRUE(s.A.isZero() && s.B.isZero() && s.Q.isZero() && s.R.isZero());
    if (d.nu[k] > 0) {
      EXPECT_EQ(s.lbu.maxCoeff(), -kInf);
      EXPECT_EQ(s.ubu.minCoeff(), kInf);
    }
    if (d.ng[k] > 0) {
      EXPECT_EQ(s.lg.maxCoeff(), -kInf);
      EXPECT_EQ(s.ug.minCoeff(), kInf);
    }
    EXPECT_EQ(s.lbx.size(), d.nx[k]);
  }
}

TEST(OcpQpTest, SolutionHasOneMultiplierPerDynamicsRowAndBound) {
  const OcpDims d = MpcLikeDims();
  const OcpSolution s(d);
  ASSERT_EQ(s.x.size(), 4u);
  for (int k = 0; k <= d.N; ++k) {
    EXPECT_EQ(s.x[k].size(), d.nx[k]);
    EXPECT_EQ(s.u[k].size(), d.nu[k]);
    EXPECT_EQ(s.pi[k].size(), k < d.N ? d.nx[k + 1] : 0);
    EXPECT_EQ(s.y_x[k].size(), d.nx[k]);
    EXPECT_EQ(s.y_u[k].size(), d.nu[k]);
    EXPECT_EQ(s.y_g[k].size(), d.ng[k]);
  }
}

TEST(OcpQpTest, DimsOfTheWrongLengthAreABug) {
  OcpDims d = MpcLikeDims();
  d.ng.pop_back();
  EXPECT_THROW(OcpQp{d}, InvariantError);
}

}  // namespace
}  // namespace hector::qp

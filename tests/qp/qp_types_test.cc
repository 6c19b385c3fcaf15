// Tests of the shared QP types (qp/qp_types.h): default problem data, status names, and the
// scaled KKT measures every solver and test relies on.
#include "hector/qp/qp_types.h"

#include <gtest/gtest.h>

namespace hector::qp {
namespace {

TEST(QpTypesTest, ProblemOfDimsHasInfiniteBoundsAndZeros) {
  const QpProblem p(QpDims{3, 2});
  EXPECT_EQ(p.dims(), (QpDims{3, 2}));
  EXPECT_TRUE(p.H.isZero() && p.g.isZero() && p.A.isZero());
  EXPECT_TRUE((p.lb.array() == -kInf).all() && (p.ub.array() == kInf).all());
  EXPECT_TRUE((p.lbA.array() == -kInf).all() && (p.ubA.array() == kInf).all());
  const QpSolution s(QpDims{3, 2});
  EXPECT_EQ(s.x.size(), 3);
  EXPECT_EQ(s.y_constraint.size(), 2);
  EXPECT_EQ(s.info.status, QpStatus::kNotSetUp);
}

TEST(QpTypesTest, StatusNamesAreSnakeCase) {
  EXPECT_EQ(StatusName(QpStatus::kSolved), "solved");
  EXPECT_EQ(StatusName(QpStatus::kMaxIterations), "max_iterations");
  EXPECT_EQ(StatusName(QpStatus::kPrimalInfeasible), "primal_infeasible");
  EXPECT_EQ(StatusName(QpStatus::kDualInfeasible), "dual_infeasible");
  EXPECT_EQ(StatusName(QpStatus::kNonConvex), "non_convex");
  EXPECT_EQ(StatusName(QpStatus::kNumericalError), "numerical_error");
  EXPECT_EQ(StatusName(QpStatus::kNotSetUp), "not_set_up");
}

// min 1/2 |x|^2 - x1 s.t. x1 + x2 <= 0.5: x = (0.75, -0.25), y = 0.25 on the row
QpProblem SmallQp() {
  QpProblem p(QpDims{2, 1});
  p.H.setIdentity();
  p.g << -1.0, 0.0;
  p.A << 1.0, 1.0;
  p.ubA << 0.5;
  p.objective_constant = 2.0;
  return p;
}

TEST(QpTypesTest, KktIsZeroAtTheOptimumAndMeasuresEachViolation) {
  const QpProblem p = SmallQp();
  QpSolution s(p.dims());
  s.x << 0.75, -0.25;
  s.y_constraint << 0.25;
  const KktResiduals at_opt = ComputeKkt(p, s);
  EXPECT_EQ(at_opt.primal, 0.0);
  EXPECT_LE(at_opt.dual, 1e-16);
  EXPECT_EQ(at_opt.complementarity, 0.0);
  EXPECT_DOUBLE_EQ(Objective(p, s.x), 0.3125 - 0.75 + 2.0);
  // infeasible point: the row is violated by 0.5 (scale max(1, bounds, |Ax|, |x|) = 1)
  QpSolution bad = s;
  bad.x << 1.0, 0.0;
  EXPECT_DOUBLE_EQ(ComputeKkt(p, bad).primal, 0.5);
  // a wrong-signed multiplier (claims a lower side that is infinite) is a dual error
  QpSolution wrong = s;
  wrong.y_constraint << -0.25;
  EXPECT_GT(ComputeKkt(p, wrong).dual, 0.1);
  // a multiplier on an inactive row is a complementarity error
  QpSolution slack = s;
  slack.x << 0.0, 0.0;
  slack.y_constraint << 0.25;
  EXPECT_GT(ComputeKkt(p, slack).complementarity, 0.1);
}

}  // namespace
}  // namespace hector::qp

// Tests of the shared QP types (qp/qp_types.h): default problem data, status names, and the
// scaled KKT measures every solver and test relies on.
#include "hector/qp/qp_types.h"

#include <gtest/gtest.h>

#include <string>

#include <set>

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


// --- more properties of the same types ---

// min 1/2 (x0^2 + 2 x1^2) - 2 x0 - 4 x1  s.t.  x0 <= 1,  x0 + x1 <= 1.5.
// Its optimum has the row active and the bound inactive: x0 - 2 + y = 0, 2 x1 - 4 + y = 0,
// x0 + x1 = 1.5 give y = 5/3 and x = (1/3, 7/6), with x0 < 1.
QpProblem BoundAndRowQp() {
  QpProblem p(QpDims{2, 1});
  p.H << 1.0, 0.0, 0.0, 2.0;
  p.g << -2.0, -4.0;
  p.A << 1.0, 1.0;
  p.ub[0] = 1.0;
  p.ubA[0] = 1.5;
  return p;
}

TEST(QpTypesTest, ProblemOfDimsIsZeroWithInfiniteBounds) {
  const QpProblem p(QpDims{3, 2});
  EXPECT_EQ(p.dims(), (QpDims{3, 2}));
  EXPECT_TRUE(p.H.isZero());
  EXPECT_TRUE(p.g.isZero());
  EXPECT_TRUE(p.A.isZero());
  EXPECT_EQ(p.A.cols(), 3);
  EXPECT_EQ(p.lb.minCoeff(), -kInf);
  EXPECT_EQ(p.ub.maxCoeff(), kInf);
  EXPECT_EQ(p.lbA.size(), 2);
  EXPECT_EQ(p.ubA.minCoeff(), kInf);
  const QpSolution s(p.dims());
  EXPECT_EQ(s.x.size(), 3);
  EXPECT_EQ(s.y_bound.size(), 3);
  EXPECT_EQ(s.y_constraint.size(), 2);
}

TEST(QpTypesTest, StatusNamesAreDistinctSnakeCase) {
  std::set<std::string> names;
  for (QpStatus s : {QpStatus::kSolved, QpStatus::kMaxIterations, QpStatus::kPrimalInfeasible,
                     QpStatus::kDualInfeasible, QpStatus::kNonConvex, QpStatus::kNumericalError,
                     QpStatus::kNotSetUp}) {
    const std::string name(StatusName(s));
    EXPECT_FALSE(name.empty());
    EXPECT_EQ(name.find_first_not_of("abcdefghijklmnopqrstuvwxyz_"), std::string::npos) << name;
    names.insert(name);
  }
  EXPECT_EQ(names.size(), 7u);
  EXPECT_EQ(StatusName(QpStatus::kSolved), "solved");
  EXPECT_EQ(StatusName(QpStatus::kMaxIterations), "max_iterations");
}

TEST(QpTypesTest, ObjectiveIncludesTheConstant) {
  QpProblem p = BoundAndRowQp();
  const Eigen::Vector2d x(1.0, 0.5);
  EXPECT_DOUBLE_EQ(Objective(p, x), 0.5 * (1.0 + 2.0 * 0.25) - 2.0 - 2.0);
  p.objective_constant = 10.0;
  EXPECT_DOUBLE_EQ(Objective(p, x), 0.5 * (1.0 + 2.0 * 0.25) - 2.0 - 2.0 + 10.0);
}

TEST(QpTypesTest, KktOfTheOptimumIsZero) {
  const QpProblem p = BoundAndRowQp();
  QpSolution s(p.dims());
  s.x << 1.0 / 3.0, 7.0 / 6.0;
  s.y_constraint << 5.0 / 3.0;
  const KktResiduals k = ComputeKkt(p, s);
  EXPECT_LT(k.primal, 1e-15);
  EXPECT_LT(k.dual, 1e-15);
  EXPECT_LT(k.complementarity, 1e-15);
}

TEST(QpTypesTest, KktMeasuresEachKindOfViolation) {
  const QpProblem p = BoundAndRowQp();
  QpSolution s(p.dims());
  s.x << 1.0 / 3.0, 7.0 / 6.0;
  s.y_constraint << 5.0 / 3.0;
  // infeasible: the row exceeded by 0.5
  QpSolution infeasible = s;
  infeasible.x[1] += 0.5;
  EXPECT_GT(ComputeKkt(p, infeasible).primal, 0.1);
  // not stationary
  QpSolution not_stationary = s;
  not_stationary.y_constraint[0] = 1.0;
  EXPECT_GT(ComputeKkt(p, not_stationary).dual, 0.1);
  // a multiplier on a bound that does not exist (x1 has no lower bound) is a sign error
  QpSolution wrong_sign = s;
  wrong_sign.y_bound[1] = -0.5;
  EXPECT_GT(ComputeKkt(p, wrong_sign).dual, 0.1);
  // a multiplier on an inactive bound (x0 = 1/3 < 1) breaks complementarity
  QpSolution not_complementary = s;
  not_complementary.y_bound[0] = 0.5;
  EXPECT_GT(ComputeKkt(p, not_complementary).complementarity, 0.01);
}

}  // namespace
}  // namespace hector::qp

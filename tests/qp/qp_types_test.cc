#include "hector/qp/qp_types.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace hector::qp {
namespace {

// min 1/2 (x0^2 + 2 x1^2) - 2 x0 - 4 x1  s.t.  x0 <= 1,  x0 + x1 <= 1.5.
// Its optimum has the row active and the bound inactive: x0 - 2 + y = 0, 2 x1 - 4 + y = 0,
// x0 + x1 = 1.5 give y = 5/3 and x = (1/3, 7/6), with x0 < 1.
QpProblem SmallQp() {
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
  QpProblem p = SmallQp();
  const Eigen::Vector2d x(1.0, 0.5);
  EXPECT_DOUBLE_EQ(Objective(p, x), 0.5 * (1.0 + 2.0 * 0.25) - 2.0 - 2.0);
  p.objective_constant = 10.0;
  EXPECT_DOUBLE_EQ(Objective(p, x), 0.5 * (1.0 + 2.0 * 0.25) - 2.0 - 2.0 + 10.0);
}

TEST(QpTypesTest, KktOfTheOptimumIsZero) {
  const QpProblem p = SmallQp();
  QpSolution s(p.dims());
  s.x << 1.0 / 3.0, 7.0 / 6.0;
  s.y_constraint << 5.0 / 3.0;
  const KktResiduals k = ComputeKkt(p, s);
  EXPECT_LT(k.primal, 1e-15);
  EXPECT_LT(k.dual, 1e-15);
  EXPECT_LT(k.complementarity, 1e-15);
}

TEST(QpTypesTest, KktMeasuresEachKindOfViolation) {
  const QpProblem p = SmallQp();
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

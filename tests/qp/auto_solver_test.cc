// Tests of the "auto" solver (qp/auto_solver.h): the choice by structure (which sub-solver runs
// first, and that its result is exactly that sub-solver's), the fallback on a solver failure in
// both directions and for the stage-wise form, answers that are not retried, the result kept
// when both fail, and warm starts continuing with the sub-solver that solved. The shared suite
// (solver_suite_test.cc) and the Maros-Meszaros tests (maros_test.cc) run "auto" as well.
#include "hector/qp/auto_solver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "hector/qp/dense_solver.h"
#include "hector/qp/ocp_qp.h"
#include "hector/qp/riccati_solver.h"
#include "qp/qp_examples.h"

namespace hector::qp {
namespace {

using test::QpExample;
using test::RandomFeasibleQp;
using test::RandomQpSpec;

// a strictly convex random QP with many active constraints
QpExample StrictlyConvexQp() {
  RandomQpSpec spec;
  spec.n = 60;
  spec.m = 120;
  spec.active_probability = 0.5;
  spec.seed = 17;
  return RandomFeasibleQp(spec);
}

// a linear program with a quadratic part: curvature on 2 of 7 variables, the rest linear costs
// against their bounds and two coupling rows
QpProblem MostlyLinearQp() {
  QpProblem p(QpDims{7, 2});
  p.H(0, 0) = 2.0;
  p.H(1, 1) = 1.0;
  p.g << -1.0, 0.5, 1.0, -1.0, 2.0, -0.5, 1.0;
  p.lb.setConstant(-1.0);
  p.ub.setConstant(2.0);
  p.A << 1, 1, 1, 1, 0, 0, 0,  //
      0, 0, 1, -1, 1, 1, 1;
  p.lbA << -1.0, -2.0;
  p.ubA << 1.5, 1.0;
  return p;
}

// one solve of p by sub-solver S with options o
template <class S>
QpSolution SolveWith(const QpProblem& p, const QpOptions& o, QpStatus* status) {
  S solver;
  solver.Setup(p.dims(), o);
  QpSolution s(p.dims());
  *status = solver.Solve(p, false, &s);
  return s;
}

void ExpectSame(const QpSolution& a, const QpSolution& b) {
  EXPECT_EQ(a.info.iterations, b.info.iterations);
  EXPECT_TRUE(a.x == b.x) << (a.x - b.x).lpNorm<Eigen::Infinity>();
  EXPECT_TRUE(a.y_constraint == b.y_constraint);
}

TEST(AutoSolverTest, RuleLooksAtTheCurvatureOfTheVariables) {
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(5, 5);
  H(0, 0) = 1.0;
  H(1, 1) = 1.0;
  EXPECT_TRUE(AutoSolver::PrefersInteriorPoint(H));  // 3 of 5 linear
  H(2, 2) = 1.0;
  EXPECT_FALSE(AutoSolver::PrefersInteriorPoint(H));  // 2 of 5
  EXPECT_FALSE(AutoSolver::PrefersInteriorPoint(Eigen::MatrixXd::Identity(4, 4)));
  EXPECT_FALSE(AutoSolver::PrefersInteriorPoint(Eigen::MatrixXd(0, 0)));
  EXPECT_TRUE(AutoSolver::PrefersInteriorPoint(MostlyLinearQp().H));
}

// the first sub-solver's result is returned unchanged when it solves
TEST(AutoSolverTest, FirstChoiceResultIsThatSolversOwn) {
  const QpExample convex = StrictlyConvexQp();
  AutoSolver solver;
  solver.Setup(convex.problem.dims(), QpOptions{});
  QpSolution s(convex.problem.dims());
  ASSERT_EQ(solver.Solve(convex.problem, false, &s), QpStatus::kSolved);
  EXPECT_EQ(s.info.solver, "dense");
  ASSERT_EQ(solver.attempts().size(), 1u);
  QpStatus status;
  ExpectSame(s, SolveWith<DenseSolver>(convex.problem, QpOptions{}, &status));

  const QpProblem linear = MostlyLinearQp();
  solver.Setup(linear.dims(), QpOptions{});
  QpSolution t(linear.dims());
  ASSERT_EQ(solver.Solve(linear, false, &t), QpStatus::kSolved);
  EXPECT_EQ(t.info.solver, "riccati");
  ASSERT_EQ(solver.attempts().size(), 1u);
  ExpectSame(t, SolveWith<RiccatiSolver>(linear, QpOptions{}, &status));
}

// with an iteration limit between the two solvers' counts, the first fails and the second
// solves: dense -> riccati on the strictly convex problem, riccati -> dense on the mostly
// linear one
TEST(AutoSolverTest, FallsBackToTheOtherSolverOnFailure) {
  struct Case {
    const char* first;
    const char* second;
    QpProblem p;
  };
  for (const Case& c : {Case{"dense", "riccati", StrictlyConvexQp().problem},
                        Case{"riccati", "dense", MostlyLinearQp()}}) {
    SCOPED_TRACE(c.first);
    QpStatus dense_status, riccati_status;
    const int dense_it = SolveWith<DenseSolver>(c.p, QpOptions{}, &dense_status).info.iterations;
    const int riccati_it =
        SolveWith<RiccatiSolver>(c.p, QpOptions{}, &riccati_status).info.iterations;
    ASSERT_EQ(dense_status, QpStatus::kSolved);
    ASSERT_EQ(riccati_status, QpStatus::kSolved);
    const bool dense_first = std::string(c.first) == "dense";
    // the limit lets the second solver finish but not the first
    const int first_it = dense_first ? dense_it : riccati_it;
    const int second_it = dense_first ? riccati_it : dense_it;
    ASSERT_GT(first_it, second_it) << "the example does not separate the solvers";
    QpOptions limited;
    limited.max_iterations = second_it;
    AutoSolver solver;
    solver.Setup(c.p.dims(), limited);
    QpSolution s(c.p.dims());
    ASSERT_EQ(solver.Solve(c.p, false, &s), QpStatus::kSolved);
    EXPECT_EQ(s.info.solver, c.second);
    ASSERT_EQ(solver.attempts().size(), 2u);
    EXPECT_EQ(solver.attempts()[0].solver, c.first);
    EXPECT_EQ(solver.attempts()[0].status, QpStatus::kMaxIterations);
    EXPECT_EQ(solver.attempts()[1].solver, c.second);
    EXPECT_EQ(solver.attempts()[1].status, QpStatus::kSolved);
    EXPECT_EQ(s.info.iterations, second_it);
  }
}

// infeasibility, unboundedness and non-convexity are answers: no second attempt
TEST(AutoSolverTest, AnswersAreNotRetried) {
  for (const auto& examples :
       {test::InfeasibleExamples(), test::UnboundedExamples(), test::NonConvexExamples()}) {
    for (const QpExample& e : examples) {
      SCOPED_TRACE(e.name);
      AutoSolver solver;
      solver.Setup(e.problem.dims(), QpOptions{});
      QpSolution s(e.problem.dims());
      EXPECT_EQ(solver.Solve(e.problem, false, &s), e.expected);
      EXPECT_EQ(solver.attempts().size(), 1u);
    }
  }
}

// both fail (a NaN in g): two attempts, an honest failure status, a finite result
TEST(AutoSolverTest, BothFailingKeepsAFailure) {
  QpProblem p = StrictlyConvexQp().problem;
  p.g(3) = std::nan("");
  AutoSolver solver;
  solver.Setup(p.dims(), QpOptions{});
  QpSolution s(p.dims());
  const QpStatus status = solver.Solve(p, false, &s);
  EXPECT_EQ(status, QpStatus::kNumericalError);
  EXPECT_EQ(solver.attempts().size(), 2u);
  EXPECT_TRUE(s.x.allFinite());
  EXPECT_EQ(s.info.status, status);
}

// a warm solve continues with the sub-solver that solved last, warm: the same iterates as
// that solver warm-started alone
TEST(AutoSolverTest, WarmStartStaysWithTheSolverThatSolved) {
  RandomQpSpec spec;
  spec.n = 40;
  spec.m = 80;
  spec.seed = 23;
  const QpExample base = RandomFeasibleQp(spec);
  const std::vector<QpProblem> seq =
      test::PerturbedSequence(base.problem, 3, 1e-2, 3, base.x_star);
  AutoSolver solver;
  DenseSolver dense;
  solver.Setup(base.problem.dims(), QpOptions{});
  dense.Setup(base.problem.dims(), QpOptions{});
  QpSolution s(base.problem.dims()), d(base.problem.dims());
  ASSERT_EQ(solver.Solve(base.problem, false, &s), QpStatus::kSolved);
  ASSERT_EQ(dense.Solve(base.problem, false, &d), QpStatus::kSolved);
  for (const QpProblem& p : seq) {
    ASSERT_EQ(solver.Solve(p, true, &s), QpStatus::kSolved);
    ASSERT_EQ(dense.Solve(p, true, &d), QpStatus::kSolved);
    EXPECT_EQ(s.info.solver, "dense");
    ExpectSame(s, d);
  }
}

// a random feasible OCP: N stages of nx states, nu inputs, input boxes of half-width box and ng
// rows around a dynamically consistent reference
OcpQp RandomOcp(int N, unsigned seed, int nx = 4, int nu = 2, int ng = 3, double box = 0.1) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  OcpDims d;
  d.N = N;
  for (int k = 0; k <= N; ++k) {
    d.nx.push_back(k == 0 ? 0 : nx);
    d.nu.push_back(k < N ? nu : 0);
    d.ng.push_back(k < N ? ng : 0);
  }
  OcpQp ocp(d);
  Eigen::VectorXd x(0);
  for (int k = 0; k <= N; ++k) {
    OcpStage& s = ocp.stages[k];
    const Eigen::VectorXd u = Eigen::VectorXd::NullaryExpr(d.nu[k], [&] { return normal(rng); });
    if (k > 0) {
      s.Q.setIdentity();
      s.q = Eigen::VectorXd::NullaryExpr(nx, [&] { return 3.0 * normal(rng); });
    }
    s.R = 0.1 * Eigen::MatrixXd::Identity(d.nu[k], d.nu[k]);
    s.r = Eigen::VectorXd::NullaryExpr(d.nu[k], [&] { return normal(rng); });
    s.lbu = u.array() - box;
    s.ubu = u.array() + box;
    s.D = Eigen::MatrixXd::NullaryExpr(d.ng[k], d.nu[k], [&] { return normal(rng); });
    if (d.nx[k] > 0) {
      s.C = Eigen::MatrixXd::NullaryExpr(d.ng[k], nx, [&] { return normal(rng); });
    }
    const Eigen::VectorXd g = s.C * x + s.D * u;
    s.lg = g.array() - 0.05;
    s.ug = g.array() + 0.05;
    if (k < N) {
      s.A = Eigen::MatrixXd::NullaryExpr(nx, d.nx[k], [&] { return 0.3 * normal(rng); });
      if (d.nx[k] > 0) s.A += Eigen::MatrixXd::Identity(nx, nx);
      s.B = Eigen::MatrixXd::NullaryExpr(nx, nu, [&] { return normal(rng); });
      s.b = Eigen::VectorXd::NullaryExpr(nx, [&] { return 0.1 * normal(rng); });
      x = s.A * x + s.B * u + s.b;
    }
  }
  return ocp;
}

// the stage-wise form: riccati first (its own result), the dense solver on the dense form when
// riccati fails
TEST(AutoSolverTest, OcpRunsRiccatiFirstAndFallsBackToTheDenseForm) {
  const OcpQp ocp = RandomOcp(6, 31);
  RiccatiSolver riccati;
  riccati.SetupOcp(ocp.dims, QpOptions{});
  OcpSolution r(ocp.dims);
  ASSERT_EQ(riccati.SolveOcp(ocp, false, &r), QpStatus::kSolved);
  AutoSolver solver;
  solver.SetupOcp(ocp.dims, QpOptions{});
  OcpSolution s(ocp.dims);
  ASSERT_EQ(solver.SolveOcp(ocp, false, &s), QpStatus::kSolved);
  EXPECT_EQ(s.info.solver, "riccati");
  EXPECT_EQ(solver.attempts().size(), 1u);
  EXPECT_EQ(s.info.iterations, r.info.iterations);
  for (int k = 0; k <= ocp.dims.N; ++k) EXPECT_TRUE(s.u[k] == r.u[k]);

  // a small OCP whose dense form the dense solver solves in fewer iterations than riccati:
  // a limit between the two makes riccati fail and the dense form take over
  const OcpQp small = RandomOcp(3, 5, 2, 1, 1, 0.1);
  RiccatiSolver riccati_small;
  riccati_small.SetupOcp(small.dims, QpOptions{});
  OcpSolution rs(small.dims);
  ASSERT_EQ(riccati_small.SolveOcp(small, false, &rs), QpStatus::kSolved);
  const QpProblem dense_form = OcpToQp(small);
  QpStatus dense_status;
  const QpSolution d = SolveWith<DenseSolver>(dense_form, QpOptions{}, &dense_status);
  ASSERT_EQ(dense_status, QpStatus::kSolved);
  ASSERT_LT(d.info.iterations, rs.info.iterations) << "the example does not separate the solvers";
  QpOptions limited;
  limited.max_iterations = d.info.iterations;
  AutoSolver fallback;
  fallback.SetupOcp(small.dims, limited);
  OcpSolution f(small.dims);
  ASSERT_EQ(fallback.SolveOcp(small, false, &f), QpStatus::kSolved);
  EXPECT_EQ(f.info.solver, "dense");
  ASSERT_EQ(fallback.attempts().size(), 2u);
  EXPECT_EQ(fallback.attempts()[0].solver, "riccati");
  EXPECT_EQ(fallback.attempts()[0].status, QpStatus::kMaxIterations);
  // the dense form's solution mapped back onto the stages
  QpSolution mapped(dense_form.dims());
  OcpSolutionToQp(f, &mapped);
  EXPECT_TRUE(mapped.x == d.x);
  EXPECT_NEAR(f.info.objective, Objective(dense_form, d.x), 1e-12);
}

}  // namespace
}  // namespace hector::qp

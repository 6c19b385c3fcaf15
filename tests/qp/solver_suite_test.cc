// One shared problem suite for every registered QP solver (STYLE.md section 9): random
// feasible QPs of MPC sizes with a known optimum, infeasible, unbounded and non-convex
// problems, degenerate cases, equality-only QPs, the warm-start protocol of qp::Solver
// (qp_types.h) and the no-allocation rule (STYLE.md section 5).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <tuple>
#include <vector>

#include "common/alloc_counter.h"
#include "hector/qp/qp_types.h"
#include "hector/qp/registry.h"
#include "qp/qp_examples.h"
#include "qp/solver_test_util.h"

namespace hector::qp::test {
namespace {

constexpr double kKktTolerance = 1e-8;      // scaled residuals at a known optimum
// objective and point at a known optimum: what a 1e-9 scaled complementarity allows an
// interior-point solver (sum of y_i s_i over the active set) with margin
constexpr double kObjectiveTolerance = 1e-6;  // relative to max(1, |f*|)
constexpr double kPointTolerance = 1e-4;      // unique minimizer, relative to max(1, |x*|)
constexpr double kWarmColdTolerance = 1e-7;    // objective of a warm against a cold solve

// expects status solved and the example's optimum
void ExpectOptimal(const QpExample& e, const QpSolution& s, QpStatus status) {
  ASSERT_EQ(status, QpStatus::kSolved) << e.name << ": got " << StatusName(status) << " after "
                                       << s.info.iterations << " iterations";
  const KktResiduals k = ComputeKkt(e.problem, s);
  EXPECT_LE(k.primal, kKktTolerance) << e.name;
  EXPECT_LE(k.dual, kKktTolerance) << e.name;
  EXPECT_LE(k.complementarity, kKktTolerance) << e.name;
  const double f = Objective(e.problem, s.x);
  EXPECT_LE(std::abs(f - e.f_star), kObjectiveTolerance * std::max(1.0, std::abs(e.f_star)))
      << e.name << ": f = " << f << ", f* = " << e.f_star;
  if (e.x_unique) {
    const double err = (s.x - e.x_star).lpNorm<Eigen::Infinity>();
    EXPECT_LE(err, kPointTolerance * std::max(1.0, e.x_star.lpNorm<Eigen::Infinity>())) << e.name;
  }
}

class SolverSuite : public ::testing::TestWithParam<std::string> {};

TEST_P(SolverSuite, ReportsItsRegisteredName) {
  SolverHarness h(GetParam());
  EXPECT_EQ(h.solver().name(), GetParam());
}

TEST_P(SolverSuite, NotSetUpBeforeSetup) {
  SolverHarness h(GetParam());
  const QpExample e = EqualityOnlyQp(4, 2, 3);
  QpSolution s(e.problem.dims());
  EXPECT_EQ(h.solver().Solve(e.problem, false, &s), QpStatus::kNotSetUp);
  EXPECT_TRUE(s.x.allFinite());
}

TEST_P(SolverSuite, InfeasibleDetected) {
  for (const QpExample& e : InfeasibleExamples()) {
    SolverHarness h(GetParam());
    QpSolution s;
    const QpStatus status = h.Solve(e.problem, false, &s);
    EXPECT_EQ(status, QpStatus::kPrimalInfeasible) << e.name << ": got " << StatusName(status);
  }
}

TEST_P(SolverSuite, UnboundedDetected) {
  for (const QpExample& e : UnboundedExamples()) {
    SolverHarness h(GetParam());
    QpSolution s;
    const QpStatus status = h.Solve(e.problem, false, &s);
    EXPECT_EQ(status, QpStatus::kDualInfeasible) << e.name << ": got " << StatusName(status);
  }
}

TEST_P(SolverSuite, NonConvexDetected) {
  for (const QpExample& e : NonConvexExamples()) {
    SolverHarness h(GetParam());
    QpSolution s;
    const QpStatus status = h.Solve(e.problem, false, &s);
    EXPECT_EQ(status, QpStatus::kNonConvex) << e.name << ": got " << StatusName(status);
  }
}

TEST_P(SolverSuite, NonFiniteDataNotSolved) {
  // a NaN or an infinity in H, g or A (one entry anywhere, the first or the last included) is
  // never reported solved, and the output stays finite
  RandomQpSpec spec;
  spec.n = 13;
  spec.m = 7;
  const QpExample base = RandomFeasibleQp(spec);
  const double bad_values[] = {std::nan(""), std::numeric_limits<double>::infinity(),
                               -std::numeric_limits<double>::infinity()};
  for (const double bad : bad_values) {
    for (int where = 0; where < 6; ++where) {
      QpProblem p = base.problem;
      switch (where) {
        case 0: p.H(0, 0) = bad; break;
        case 1: p.H(12, 12) = bad; break;
        case 2: p.H(5, 7) = p.H(7, 5) = bad; break;
        case 3: p.g(12) = bad; break;
        case 4: p.A(0, 0) = bad; break;
        default: p.A(6, 12) = bad; break;
      }
      SolverHarness h(GetParam());
      QpSolution s;
      const QpStatus status = h.Solve(p, false, &s);
      EXPECT_NE(status, QpStatus::kSolved) << "entry " << where << " = " << bad;
      EXPECT_TRUE(s.x.allFinite()) << "entry " << where << " = " << bad;
    }
  }
}

TEST_P(SolverSuite, DegenerateSolved) {
  for (const QpExample& e : DegenerateExamples()) {
    SCOPED_TRACE(e.name);
    SolverHarness h(GetParam());
    QpSolution s;
    const QpStatus status = h.Solve(e.problem, false, &s);
    ExpectOptimal(e, s, status);
  }
}

TEST_P(SolverSuite, EqualityOnly) {
  for (const auto& [n, m] : std::vector<std::pair<int, int>>{{12, 6}, {100, 40}, {300, 100}}) {
    const QpExample e = EqualityOnlyQp(n, m, static_cast<unsigned>(n));
    SCOPED_TRACE(e.name);
    SolverHarness h(GetParam());
    QpSolution s;
    const QpStatus status = h.Solve(e.problem, false, &s);
    ExpectOptimal(e, s, status);
  }
}

TEST_P(SolverSuite, EmptyAndUnconstrained) {
  // no rows and no finite bounds: x = -H^-1 g
  RandomQpSpec spec;
  spec.n = 30;
  spec.m = 0;
  spec.active_probability = 0.0;
  spec.infinite_probability = 1.0;
  const QpExample e = RandomFeasibleQp(spec);
  SolverHarness h(GetParam());
  QpSolution s;
  ExpectOptimal(e, s, h.Solve(e.problem, false, &s));
}

// warm starts along a sequence with H, A and g changing (as consecutive MPC ticks) agree with
// cold solves of the same problems
TEST_P(SolverSuite, WarmStartAgreesWithCold) {
  struct Case {
    int n, m;
    double relative;
  };
  for (const Case c : {Case{60, 120, 1e-2}, Case{100, 200, 1e-3}, Case{100, 200, 1e-1}}) {
    RandomQpSpec spec;
    spec.n = c.n;
    spec.m = c.m;
    spec.num_equalities = 4;
    spec.active_probability = 0.3;
    spec.seed = 101;
    const QpExample base = RandomFeasibleQp(spec);
    const std::vector<QpProblem> seq =
        PerturbedSequence(base.problem, 10, c.relative, 7, base.x_star);
    SolverHarness warm(GetParam());
    SolverHarness cold(GetParam());
    QpSolution sw, sc;
    ExpectOptimal(base, sw, warm.Solve(base.problem, false, &sw));
    for (std::size_t k = 0; k < seq.size(); ++k) {
      SCOPED_TRACE("n " + std::to_string(c.n) + " relative " + std::to_string(c.relative) +
                   " step " + std::to_string(k));
      const QpStatus status_warm = warm.Solve(seq[k], true, &sw);
      cold.solver().Reset();
      const QpStatus status_cold = cold.Solve(seq[k], false, &sc);
      ASSERT_TRUE(status_warm == QpStatus::kSolved && status_cold == QpStatus::kSolved)
          << "warm " << StatusName(status_warm) << ", cold " << StatusName(status_cold);
      // the point to the accuracy the tolerances give (an interior point ends within them at
      // another point than from a cold start), the objective closer
      const double scale = std::max(1.0, sc.x.lpNorm<Eigen::Infinity>());
      EXPECT_LE((sw.x - sc.x).lpNorm<Eigen::Infinity>(), kPointTolerance * scale);
      const double fc = Objective(seq[k], sc.x);
      EXPECT_LE(std::abs(Objective(seq[k], sw.x) - fc),
                kWarmColdTolerance * std::max(1.0, std::abs(fc)));
    }
  }
}

// expects two solves to agree exactly (same status, iterations and point)
void ExpectIdentical(const QpSolution& a, QpStatus status_a, const QpSolution& b,
                     QpStatus status_b) {
  EXPECT_EQ(status_a, status_b);
  EXPECT_EQ(a.info.iterations, b.info.iterations);
  EXPECT_EQ(a.info.solver, b.info.solver);
  EXPECT_TRUE(a.x == b.x) << "max difference " << (a.x - b.x).lpNorm<Eigen::Infinity>();
  EXPECT_TRUE(a.y_constraint == b.y_constraint);
}

// the protocol's examples: a base problem, a nearby one and an unrelated one, all n 40, m 80
struct ProtocolProblems {
  QpExample base, unrelated;
  std::vector<QpProblem> nearby;
};

ProtocolProblems MakeProtocolProblems() {
  RandomQpSpec spec;
  spec.n = 40;
  spec.m = 80;
  spec.num_equalities = 2;
  spec.seed = 401;
  ProtocolProblems out;
  out.base = RandomFeasibleQp(spec);
  spec.seed = 402;
  out.unrelated = RandomFeasibleQp(spec);
  out.nearby = PerturbedSequence(out.base.problem, 2, 1e-2, 9, out.base.x_star);
  return out;
}

// protocol: a cold solve depends on the problem only, whatever was solved, seeded or warm-
// started before
TEST_P(SolverSuite, ColdSolveIgnoresHistory) {
  const ProtocolProblems pp = MakeProtocolProblems();
  SolverHarness used(GetParam());
  QpSolution s;
  ASSERT_EQ(used.Solve(pp.base.problem, false, &s), QpStatus::kSolved);
  ASSERT_EQ(used.Solve(pp.nearby[0], true, &s), QpStatus::kSolved);
  QpSolution seed;
  SolverHarness other(GetParam());
  ASSERT_EQ(other.Solve(pp.unrelated.problem, false, &seed), QpStatus::kSolved);
  used.solver().SetWarmStart(seed);
  QpSolution after_history;
  const QpStatus status_history = used.Solve(pp.nearby[1], false, &after_history);
  SolverHarness fresh(GetParam());
  QpSolution from_fresh;
  const QpStatus status_fresh = fresh.Solve(pp.nearby[1], false, &from_fresh);
  ExpectIdentical(after_history, status_history, from_fresh, status_fresh);
}

// protocol: Reset() and a solve that does not end solved clear the warm-start point, so the
// next warm solve equals a cold one
TEST_P(SolverSuite, ResetAndFailedSolvesClearTheWarmStart) {
  const ProtocolProblems pp = MakeProtocolProblems();
  SolverHarness cold(GetParam());
  QpSolution reference;
  const QpStatus status_reference = cold.Solve(pp.nearby[0], false, &reference);
  ASSERT_EQ(status_reference, QpStatus::kSolved);

  SolverHarness reset(GetParam());
  QpSolution s;
  ASSERT_EQ(reset.Solve(pp.base.problem, false, &s), QpStatus::kSolved);
  reset.solver().Reset();
  QpSolution after_reset;
  const QpStatus status_reset = reset.Solve(pp.nearby[0], true, &after_reset);
  ExpectIdentical(after_reset, status_reset, reference, status_reference);

  // a failed solve of the same size (crossed bounds: infeasible) clears the point itself
  SolverHarness same_size(GetParam());
  QpProblem crossed = pp.base.problem;
  crossed.lb(0) = 1.0;
  crossed.ub(0) = 0.0;  // crossed bounds: infeasible
  ASSERT_EQ(same_size.Solve(pp.base.problem, false, &s), QpStatus::kSolved);
  EXPECT_EQ(same_size.Solve(crossed, true, &s), QpStatus::kPrimalInfeasible);
  QpSolution after_crossed;
  const QpStatus status_crossed = same_size.Solve(pp.nearby[0], true, &after_crossed);
  ExpectIdentical(after_crossed, status_crossed, reference, status_reference);
}

// protocol: a warm start from the solver's own last solution, and one from another instance's
// solution given to SetWarmStart(), both reach the optimum; on the same problem they need no
// more iterations than a cold solve
TEST_P(SolverSuite, WarmStartFromOwnAndFromSeededSolution) {
  const ProtocolProblems pp = MakeProtocolProblems();
  SolverHarness cold(GetParam());
  QpSolution s_cold;
  ExpectOptimal(pp.base, s_cold, cold.Solve(pp.base.problem, false, &s_cold));

  SolverHarness own(GetParam());
  QpSolution s_own;
  ASSERT_EQ(own.Solve(pp.base.problem, false, &s_own), QpStatus::kSolved);
  ExpectOptimal(pp.base, s_own, own.Solve(pp.base.problem, true, &s_own));
  EXPECT_LE(s_own.info.iterations, s_cold.info.iterations) << "warm from its own solution";

  SolverHarness seeded(GetParam());
  seeded.Prepare(pp.base.problem);
  seeded.solver().SetWarmStart(s_cold);
  QpSolution s_seeded(pp.base.problem.dims());
  ExpectOptimal(pp.base, s_seeded, seeded.Solve(pp.base.problem, true, &s_seeded));
  EXPECT_LE(s_seeded.info.iterations, s_cold.info.iterations) << "warm from a seed";

  // seeded with the base's solution, a nearby problem: solved (KKT checked by the harness)
  SolverHarness nearby(GetParam());
  nearby.Prepare(pp.nearby[0]);
  nearby.solver().SetWarmStart(s_cold);
  QpSolution s_nearby(pp.nearby[0].dims());
  EXPECT_EQ(nearby.Solve(pp.nearby[0], true, &s_nearby), QpStatus::kSolved);
}

// a warm start from a different problem of the same size (the active set is wrong) still
// ends at the right optimum
TEST_P(SolverSuite, WarmStartFromUnrelatedProblem) {
  RandomQpSpec spec;
  spec.n = 50;
  spec.m = 100;
  spec.seed = 201;
  const QpExample a = RandomFeasibleQp(spec);
  spec.seed = 202;
  const QpExample b = RandomFeasibleQp(spec);
  SolverHarness h(GetParam());
  QpSolution s;
  ExpectOptimal(a, s, h.Solve(a.problem, false, &s));
  ExpectOptimal(b, s, h.Solve(b.problem, true, &s));
  ExpectOptimal(a, s, h.Solve(a.problem, true, &s));
}

// no heap allocation in Solve() after Setup(): cold and warm, PD and PSD Hessians, and an
// infeasible problem, all of one size
TEST_P(SolverSuite, NoAllocationAfterSetup) {
  RandomQpSpec spec;
  spec.n = 50;
  spec.m = 100;
  spec.num_equalities = 3;
  spec.seed = 301;
  const QpExample base = RandomFeasibleQp(spec);
  const std::vector<QpProblem> seq =
      PerturbedSequence(base.problem, 10, 1e-2, 5, base.x_star);
  spec.hessian_rank = 25;
  spec.seed = 302;
  const QpExample psd = RandomFeasibleQp(spec);
  const QpExample infeasible = InfeasibleExamples()[3];  // random_unreachable_row, n 50 m 100
  ASSERT_EQ(infeasible.problem.dims(), base.problem.dims());

  auto solver = MakeSolver(GetParam());
  solver->Setup(base.problem.dims(), QpOptions{});
  QpSolution s(base.problem.dims());
  std::vector<QpStatus> statuses;
  statuses.reserve(64);
  std::int64_t allocations = 0;
  QpSolution seed(base.problem.dims());
  ASSERT_EQ(solver->Solve(base.problem, false, &seed), QpStatus::kSolved);
  {
    hector::test::AllocCounter counter;
    for (int rep = 0; rep < 2; ++rep) {
      statuses.push_back(solver->Solve(base.problem, false, &s));
      for (const QpProblem& p : seq) statuses.push_back(solver->Solve(p, true, &s));
      for (const QpProblem& p : seq) statuses.push_back(solver->Solve(p, false, &s));
      statuses.push_back(solver->Solve(psd.problem, false, &s));
      statuses.push_back(solver->Solve(psd.problem, true, &s));
      solver->SetWarmStart(seed);
      statuses.push_back(solver->Solve(base.problem, true, &s));
      statuses.push_back(solver->Solve(infeasible.problem, false, &s));
      solver->Reset();
    }
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0) << "heap allocations during " << statuses.size() << " solves";
  for (std::size_t k = 0; k < statuses.size(); ++k) {
    const bool infeasible_case = k % 25 == 24;
    EXPECT_EQ(statuses[k], infeasible_case ? QpStatus::kPrimalInfeasible : QpStatus::kSolved)
        << "solve " << k;
  }
}

std::string SolverParamName(const ::testing::TestParamInfo<std::string>& info) {
  return ParamName(info.param);
}

INSTANTIATE_TEST_SUITE_P(AllSolvers, SolverSuite, ::testing::ValuesIn(SolverNames()),
                         SolverParamName);

// random feasible QPs of MPC sizes, n from 12 to 600, one test per (solver, case)
struct RandomCase {
  const char* label;
  RandomQpSpec spec;
};

RandomQpSpec Spec(int n, int m, unsigned seed, int num_eq = 0, int rank = -1) {
  RandomQpSpec s;
  s.n = n;
  s.m = m;
  s.seed = seed;
  s.num_equalities = num_eq;
  s.hessian_rank = rank;
  return s;
}

const std::vector<RandomCase>& RandomCases() {
  static const std::vector<RandomCase> cases = {
      {"n12_m24_s1", Spec(12, 24, 1)},
      {"n12_m24_s2", Spec(12, 24, 2)},
      {"n12_m24_s3", Spec(12, 24, 3, 2)},
      {"n30_m60_s1", Spec(30, 60, 1)},
      {"n30_m60_eq5", Spec(30, 60, 2, 5)},
      {"n60_m120_s1", Spec(60, 120, 1)},
      {"n60_m120_eq10", Spec(60, 120, 2, 10)},
      {"n100_m200_s1", Spec(100, 200, 1)},
      {"n100_m200_eq10", Spec(100, 200, 2, 10)},
      {"n200_m400", Spec(200, 400, 1)},
      {"n400_m400", Spec(400, 400, 1, 8)},
      {"n600_m600", Spec(600, 600, 1)},
      {"psd_n40_m40_rank20", Spec(40, 40, 5, 0, 20)},
      {"psd_n100_m150_rank50_eq5", Spec(100, 150, 6, 5, 50)},
      {"lp_n30_m60", Spec(30, 60, 7, 0, 0)},
  };
  return cases;
}

class RandomQpTest : public ::testing::TestWithParam<std::tuple<std::string, int>> {};

TEST_P(RandomQpTest, MatchesKnownOptimum) {
  const auto& [solver, index] = GetParam();
  const RandomCase& c = RandomCases()[static_cast<std::size_t>(index)];
  const QpExample e = RandomFeasibleQp(c.spec);
  SolverHarness h(solver);
  QpSolution s;
  const QpStatus status = h.Solve(e.problem, false, &s);
  ExpectOptimal(e, s, status);
  // the same problem again, warm, must stay at the optimum
  const QpStatus again = h.Solve(e.problem, true, &s);
  ExpectOptimal(e, s, again);
}

std::string RandomParamName(const ::testing::TestParamInfo<std::tuple<std::string, int>>& info) {
  return ParamName(std::get<0>(info.param)) + "_" +
         RandomCases()[static_cast<std::size_t>(std::get<1>(info.param))].label;
}

INSTANTIATE_TEST_SUITE_P(
    AllSolvers, RandomQpTest,
    ::testing::Combine(::testing::ValuesIn(SolverNames()),
                       ::testing::Range(0, static_cast<int>(RandomCases().size()))),
    RandomParamName);

}  // namespace
}  // namespace hector::qp::test

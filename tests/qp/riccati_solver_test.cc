// Tests of the Riccati interior-point solver (SPEC section 6): random OCPs against their
// equivalent sparse dense QP (dynamics as equality rows, qp/ocp_qp.h OcpToQp), KKT checks
// <= 1e-8 scaled, statuses (infeasible, unbounded, non-convex, iteration limit), warm starts,
// no heap use in a solve, and an SRBD-like HECTOR OCP (SPEC sections 4-5). Its solve times are
// bench/riccati_bench.cc's (on the MPC's own OCPs).
#include "hector/qp/riccati_solver.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "common/alloc_counter.h"
#include "hector/qp/ocp_qp.h"
#include "hector/qp/qp_types.h"

namespace hector::qp {
namespace {

// ---------------------------------------------------------------------------------------------
// helpers: random OCPs and the equivalent dense QP

struct RandomOcpSpec {
  int N = 8;
  int nx = 4;
  int nu = 2;
  int ng = 2;
  bool free_x0 = false;          // nx[0] = nx with box bounds (else nx[0] = 0, x0 folded in b_0)
  bool input_at_N = false;       // nu[N] = nu
  bool time_varying = true;
  bool semidefinite = false;     // rank-deficient Q, zero R on some inputs
  int num_equalities = 0;        // general rows per stage that are equalities
  double active_fraction = 0.3;  // fraction of sides put at the reference trajectory
  double zero_fraction = 0.0;    // entries of A, B, C, D set to exactly 0 (sparse data)
  unsigned seed = 1;
};

Eigen::MatrixXd RandomMatrix(int r, int c, std::mt19937& rng, double scale = 1.0) {
  std::normal_distribution<double> n(0.0, scale);
  Eigen::MatrixXd m(r, c);
  for (int j = 0; j < c; ++j)
    for (int i = 0; i < r; ++i) m(i, j) = n(rng);
  return m;
}

// Stable random system: A with spectral radius about 0.95.
Eigen::MatrixXd StableA(int n, std::mt19937& rng) {
  Eigen::MatrixXd a = RandomMatrix(n, n, rng);
  const double rho = a.eigenvalues().cwiseAbs().maxCoeff();
  return a * (0.95 / std::max(rho, 1e-9));
}

// Sets each entry of m to exactly zero with probability frac.
void Sparsify(Eigen::MatrixXd* m, double frac, std::mt19937& rng) {
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  for (int j = 0; j < m->cols(); ++j)
    for (int i = 0; i < m->rows(); ++i)
      if (uni(rng) < frac) (*m)(i, j) = 0.0;
}

// Builds a feasible OCP: a random reference trajectory satisfies all constraints, some sides
// sit exactly at it (likely active), the rest have margin or are infinite.
OcpQp RandomOcp(const RandomOcpSpec& sp) {
  std::mt19937 rng(sp.seed);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  OcpDims d;
  d.N = sp.N;
  for (int k = 0; k <= sp.N; ++k) {
    d.nx.push_back(k == 0 && !sp.free_x0 ? 0 : sp.nx);
    d.nu.push_back(k < sp.N || sp.input_at_N ? sp.nu : 0);
    d.ng.push_back(sp.ng);
  }
  OcpQp qp(d);
  const Eigen::MatrixXd a_fixed = StableA(sp.nx, rng);
  const Eigen::MatrixXd b_fixed = RandomMatrix(sp.nx, sp.nu, rng);
  // reference trajectory
  std::vector<Eigen::VectorXd> xr(sp.N + 1), ur(sp.N + 1);
  for (int k = 0; k <= sp.N; ++k) {
    ur[k] = RandomMatrix(d.nu[k], 1, rng, 0.5);
    xr[k] = RandomMatrix(d.nx[k], 1, rng, 0.5);
  }
  auto bounds = [&](double v, double* lo, double* hi, bool allow_eq) {
    const double r = uni(rng);
    if (allow_eq) {
      *lo = *hi = v;
      return;
    }
    *lo = r < sp.active_fraction ? v : (uni(rng) < 0.3 ? -kInf : v - 0.1 - uni(rng));
    const double r2 = uni(rng);
    *hi = r2 < sp.active_fraction ? v : (uni(rng) < 0.3 ? kInf : v + 0.1 + uni(rng));
    if (*lo == v && *hi == v) *hi = v + 0.5;
  };
  for (int k = 0; k <= sp.N; ++k) {
    OcpStage& s = qp.stages[k];
    const int nx = d.nx[k], nu = d.nu[k], ng = d.ng[k], nv = nx + nu;
    if (k < sp.N) {
      const int nx1 = d.nx[k + 1];
      s.A = sp.time_varying ? StableA(nx1, rng).leftCols(nx).eval() : a_fixed.leftCols(nx).eval();
      if (nx == 0) s.A.resize(nx1, 0);
      s.B = sp.time_varying ? RandomMatrix(nx1, nu, rng) : b_fixed;
      if (sp.zero_fraction > 0.0) {
        Sparsify(&s.A, sp.zero_fraction, rng);
        Sparsify(&s.B, sp.zero_fraction, rng);
      }
      // b makes the reference trajectory dynamically consistent
      Eigen::VectorXd pred = s.B * ur[k];
      if (nx > 0) pred += s.A * xr[k];
      s.b = xr[k + 1] - pred;
    }
    // stage Hessian [R S; S' Q] = L L' (u first)
    const int rank = sp.semidefinite ? std::max(1, nv / 2) : nv + 2;
    const Eigen::MatrixXd L = RandomMatrix(nv, rank, rng);
    Eigen::MatrixXd H = L * L.transpose();
    if (!sp.semidefinite) H += 0.1 * Eigen::MatrixXd::Identity(nv, nv);
    s.R = H.topLeftCorner(nu, nu);
    s.S = H.bottomLeftCorner(nx, nu).transpose();
    s.Q = H.bottomRightCorner(nx, nx);
    s.r = RandomMatrix(nu, 1, rng);
    s.q = RandomMatrix(nx, 1, rng);
    for (int i = 0; i < nu; ++i) bounds(ur[k](i), &s.lbu(i), &s.ubu(i), false);
    for (int i = 0; i < nx; ++i) {
      if (uni(rng) < 0.5) bounds(xr[k](i), &s.lbx(i), &s.ubx(i), false);
    }
    s.C = RandomMatrix(ng, nx, rng);
    s.D = RandomMatrix(ng, nu, rng);
    if (sp.zero_fraction > 0.0) {
      Sparsify(&s.C, sp.zero_fraction, rng);
      Sparsify(&s.D, sp.zero_fraction, rng);
    }
    const Eigen::VectorXd gv = s.C * xr[k] + s.D * ur[k];
    for (int j = 0; j < ng; ++j) bounds(gv(j), &s.lg(j), &s.ug(j), j < sp.num_equalities);
  }
  return qp;
}

// Sparse dense equivalent (qp/ocp_qp.h): z = [u_0; x_0; u_1; x_1; ...]; rows: per stage its
// general rows, then the dynamics rows A x_k + B u_k - x_{k+1} = -b_k.
struct DenseOcp {
  QpProblem p;
};

DenseOcp ToDense(const OcpQp& qp) { return DenseOcp{OcpToQp(qp)}; }

QpSolution ToDenseSolution(const DenseOcp& dq, const OcpQp& qp, const OcpSolution& s) {
  (void)qp;
  QpSolution out(dq.p.dims());
  OcpSolutionToQp(s, &out);
  return out;
}

void ExpectKkt(const QpProblem& p, const QpSolution& s, double tol, const char* what) {
  const KktResiduals k = ComputeKkt(p, s);
  EXPECT_LE(k.primal, tol) << what;
  EXPECT_LE(k.dual, tol) << what;
  EXPECT_LE(k.complementarity, tol) << what;
}

struct OcpRun {
  QpStatus status;
  OcpSolution sol;
};

OcpRun SolveOcpOnce(const OcpQp& qp, const QpOptions& opt = QpOptions{}) {
  RiccatiSolver solver;
  solver.SetupOcp(qp.dims, opt);
  OcpRun run{QpStatus::kNotSetUp, OcpSolution(qp.dims)};
  run.status = solver.SolveOcp(qp, false, &run.sol);
  return run;
}

// Solution of an OCP by the same solver on the dense single-stage form (an independent code
// path through the Riccati recursion: one stage, no dynamics, equality rows).
QpSolution SolveDense(const QpProblem& p, QpStatus* status) {
  RiccatiSolver solver;
  QpOptions opt;
  opt.verbose = std::getenv("RICCATI_VERBOSE") != nullptr;
  solver.Setup(p.dims(), opt);
  QpSolution s(p.dims());
  *status = solver.Solve(p, false, &s);
  return s;
}

// ---------------------------------------------------------------------------------------------
// correctness on random OCPs

class RandomOcpTest : public ::testing::TestWithParam<int> {};

void CheckAgainstDense(const RandomOcpSpec& spec) {
  const OcpQp qp = RandomOcp(spec);
  const OcpRun run = SolveOcpOnce(qp);
  ASSERT_EQ(run.status, QpStatus::kSolved) << "seed " << spec.seed;
  const DenseOcp dq = ToDense(qp);
  const QpSolution s = ToDenseSolution(dq, qp, run.sol);
  ExpectKkt(dq.p, s, 1e-8, "OCP solution on the sparse dense form");
  EXPECT_NEAR(Objective(dq.p, s.x), run.sol.info.objective,
              1e-9 * std::max(1.0, std::abs(run.sol.info.objective)));
  QpStatus dense_status;
  const QpSolution ref = SolveDense(dq.p, &dense_status);
  ASSERT_EQ(dense_status, QpStatus::kSolved);
  ExpectKkt(dq.p, ref, 1e-8, "dense reference");
  const double f = Objective(dq.p, s.x), fref = Objective(dq.p, ref.x);
  EXPECT_NEAR(f, fref, 1e-7 * std::max(1.0, std::abs(fref)));
  if (!spec.semidefinite) {
    EXPECT_LE((s.x - ref.x).lpNorm<Eigen::Infinity>(), 1e-5 * std::max(1.0, ref.x.norm()));
  }
}

TEST_P(RandomOcpTest, MatchesDenseTimeVarying) {
  RandomOcpSpec spec;
  spec.seed = GetParam();
  spec.N = 6 + GetParam() % 5;
  spec.nx = 3 + GetParam() % 3;
  spec.nu = 1 + GetParam() % 3;
  spec.ng = GetParam() % 4;
  CheckAgainstDense(spec);
}

TEST_P(RandomOcpTest, MatchesDenseLtiFreeInitialStateAndTerminalInput) {
  RandomOcpSpec spec;
  spec.seed = 100 + GetParam();
  spec.time_varying = false;
  spec.free_x0 = true;
  spec.input_at_N = true;
  spec.ng = 3;
  CheckAgainstDense(spec);
}

TEST_P(RandomOcpTest, MatchesDenseSemidefiniteWithEqualities) {
  RandomOcpSpec spec;
  spec.seed = 200 + GetParam();
  spec.semidefinite = true;
  spec.ng = 3;
  spec.num_equalities = 1;
  CheckAgainstDense(spec);
}

// The solver compresses [B A], [D C] and the stage Hessian once per solve: data with many exact
// zeros (as the SRBD dynamics) must give the same solutions.
TEST_P(RandomOcpTest, MatchesDenseSparseData) {
  RandomOcpSpec spec;
  spec.seed = 300 + GetParam();
  spec.nx = 6;
  spec.nu = 3;
  spec.ng = 4;
  spec.free_x0 = GetParam() % 2 == 0;
  spec.zero_fraction = 0.6;
  // zero rows make some problems degenerate for the dense reference; KKT is the check here
  const OcpQp qp = RandomOcp(spec);
  const OcpRun run = SolveOcpOnce(qp);
  ASSERT_EQ(run.status, QpStatus::kSolved) << "seed " << spec.seed;
  const DenseOcp dq = ToDense(qp);
  const QpSolution s = ToDenseSolution(dq, qp, run.sol);
  ExpectKkt(dq.p, s, 1e-8, "sparse-data OCP on the sparse dense form");
  EXPECT_NEAR(Objective(dq.p, s.x), run.sol.info.objective,
              1e-9 * std::max(1.0, std::abs(run.sol.info.objective)));
}

INSTANTIATE_TEST_SUITE_P(Seeds, RandomOcpTest, ::testing::Range(1, 9));

// One solver, problems of the same dims whose zero patterns differ: the compressed structure
// is rebuilt on every solve (cold and warm).
TEST(RiccatiSolver, ZeroPatternChangesBetweenSolves) {
  RandomOcpSpec spec;
  spec.nx = 5;
  spec.nu = 3;
  spec.ng = 3;
  spec.free_x0 = true;
  std::vector<OcpQp> qps;
  for (const double frac : {0.7, 0.0, 0.4}) {
    spec.zero_fraction = frac;
    spec.seed += 7;
    qps.push_back(RandomOcp(spec));
  }
  RiccatiSolver solver;
  solver.SetupOcp(qps[0].dims, QpOptions{});
  OcpSolution sol(qps[0].dims);
  for (int r = 0; r < 6; ++r) {
    const OcpQp& qp = qps[r % 3];
    ASSERT_EQ(solver.SolveOcp(qp, r >= 3, &sol), QpStatus::kSolved) << "solve " << r;
    const DenseOcp dq = ToDense(qp);
    ExpectKkt(dq.p, ToDenseSolution(dq, qp, sol), 1e-8, "changing zero pattern");
  }
}

// SetOcpWarmStart: a fresh solver seeded with another instance's solution (the MPC carries the
// last solution across its per-pattern solvers this way) solves a perturbed problem with
// kSolved, in fewer iterations than a cold start; equality rows keep their signed multiplier;
// a cold solve ignores the seed (it equals a fresh solver's).
TEST(RiccatiSolver, ExternalWarmStart) {
  for (const int num_equalities : {0, 1}) {
    RandomOcpSpec spec;
    spec.N = 20;
    spec.nx = 6;
    spec.nu = 3;
    spec.ng = 4;
    spec.num_equalities = num_equalities;
    spec.active_fraction = 0.4;
    spec.seed = 11 + num_equalities;
    const OcpQp qp = RandomOcp(spec);
    OcpQp perturbed = qp;
    for (int k = 0; k <= spec.N; ++k) {  // a changed cost keeps the problem feasible
      perturbed.stages[k].q *= 1.05;
      perturbed.stages[k].r *= 1.05;
    }
    const OcpRun first = SolveOcpOnce(qp);
    ASSERT_EQ(first.status, QpStatus::kSolved);
    const OcpRun cold = SolveOcpOnce(perturbed);
    ASSERT_EQ(cold.status, QpStatus::kSolved);

    RiccatiSolver solver;
    solver.SetupOcp(qp.dims, QpOptions{});
    solver.SetOcpWarmStart(first.sol);
    OcpSolution sol(qp.dims);
    ASSERT_EQ(solver.SolveOcp(perturbed, true, &sol), QpStatus::kSolved) << num_equalities;
    const DenseOcp dq = ToDense(perturbed);
    ExpectKkt(dq.p, ToDenseSolution(dq, perturbed, sol), 1e-8, "external warm start");
    EXPECT_LT(sol.info.iterations, cold.sol.info.iterations) << num_equalities;
    EXPECT_NEAR(sol.info.objective, cold.sol.info.objective,
                1e-7 * std::max(1.0, std::abs(cold.sol.info.objective)));

    RiccatiSolver ignored;
    ignored.SetupOcp(qp.dims, QpOptions{});
    ignored.SetOcpWarmStart(first.sol);
    OcpSolution sol_cold(qp.dims);
    ASSERT_EQ(ignored.SolveOcp(perturbed, false, &sol_cold), QpStatus::kSolved);
    EXPECT_EQ(sol_cold.info.iterations, cold.sol.info.iterations);
    EXPECT_EQ(sol_cold.info.objective, cold.sol.info.objective);
  }
}

// A dense single-stage QP large enough for the blocked rank update of dense rows, with an
// allocation-free solve.
TEST(RiccatiSolver, DenseRowsLargeSingleStage) {
  // feasible by construction: the rows and boxes hold at x_r, some sides exactly there
  std::mt19937 rng(77);
  const int n = 40, m = 30;
  DenseOcp dq;
  QpProblem& p = dq.p;
  p = QpProblem(QpDims{n, m});
  const Eigen::MatrixXd L = RandomMatrix(n, n + 2, rng);
  p.H = L * L.transpose() + 0.1 * Eigen::MatrixXd::Identity(n, n);
  p.g = RandomMatrix(n, 1, rng, 5.0);
  p.A = RandomMatrix(m, n, rng);
  const Eigen::VectorXd xr = RandomMatrix(n, 1, rng, 0.5);
  const Eigen::VectorXd ax = p.A * xr;
  for (int i = 0; i < m; ++i) {
    p.lbA(i) = i < 2 ? ax(i) : ax(i) - 0.5 * (i % 3);
    p.ubA(i) = i < 2 ? ax(i) : (i % 4 == 0 ? kInf : ax(i) + 0.1 * (i % 5));
  }
  for (int i = 0; i < n; i += 3) {
    p.lb(i) = xr(i) - 0.05 * (i % 2);
    p.ub(i) = xr(i) + 1.0;
  }
  RiccatiSolver solver;
  solver.Setup(dq.p.dims(), QpOptions{});
  QpSolution s(dq.p.dims());
  ASSERT_EQ(solver.Solve(dq.p, false, &s), QpStatus::kSolved);
  ExpectKkt(dq.p, s, 1e-8, "dense rows, n = 40");
  QpStatus dense_status;
  const QpSolution ref = SolveDense(dq.p, &dense_status);
  ASSERT_EQ(dense_status, QpStatus::kSolved);
  EXPECT_NEAR(Objective(dq.p, s.x), Objective(dq.p, ref.x),
              1e-7 * std::max(1.0, std::abs(Objective(dq.p, ref.x))));
  std::int64_t count = 0;
  {
    test::AllocCounter counter;
    solver.Solve(dq.p, false, &s);
    count = counter.count();
  }
  EXPECT_EQ(count, 0);
  EXPECT_EQ(s.info.status, QpStatus::kSolved);
}

TEST(RiccatiSolver, UnconstrainedLqrIsOneNewtonStep) {
  RandomOcpSpec spec;
  spec.ng = 0;
  spec.active_fraction = 0.0;
  OcpQp qp = RandomOcp(spec);
  for (auto& s : qp.stages) {
    s.lbu.setConstant(-kInf);
    s.ubu.setConstant(kInf);
    s.lbx.setConstant(-kInf);
    s.ubx.setConstant(kInf);
  }
  const OcpRun run = SolveOcpOnce(qp);
  ASSERT_EQ(run.status, QpStatus::kSolved);
  EXPECT_LE(run.sol.info.iterations, 2);
  const DenseOcp dq = ToDense(qp);
  ExpectKkt(dq.p, ToDenseSolution(dq, qp, run.sol), 1e-10, "LQR");
}

// ---------------------------------------------------------------------------------------------
// statuses

TEST(RiccatiSolver, PrimalInfeasibleStateBox) {
  // x1 = u0 + 0 with |u0| <= 1, but x1 >= 5
  OcpDims d{1, {0, 1}, {1, 0}, {0, 0}};
  OcpQp qp(d);
  qp.stages[0].B.setConstant(1.0);
  qp.stages[0].R.setConstant(1.0);
  qp.stages[0].lbu.setConstant(-1.0);
  qp.stages[0].ubu.setConstant(1.0);
  qp.stages[1].Q.setConstant(1.0);
  qp.stages[1].lbx.setConstant(5.0);
  const OcpRun run = SolveOcpOnce(qp);
  EXPECT_EQ(run.status, QpStatus::kPrimalInfeasible);
  EXPECT_TRUE(run.sol.u[0].allFinite());
}

TEST(RiccatiSolver, PrimalInfeasibleGeneralRows) {
  // u1 + u2 >= 2 and u1 + u2 <= 1 in two rows
  OcpDims d{0, {0}, {2}, {2}};
  OcpQp qp(d);
  qp.stages[0].R = Eigen::Matrix2d::Identity();
  qp.stages[0].D.setConstant(1.0);
  qp.stages[0].lg << 2.0, -kInf;
  qp.stages[0].ug << kInf, 1.0;
  EXPECT_EQ(SolveOcpOnce(qp).status, QpStatus::kPrimalInfeasible);
}

TEST(RiccatiSolver, DualInfeasibleLinearCost) {
  // R = 0 on u1, r1 = 1, u1 free below through the dynamics too
  OcpDims d{2, {0, 1, 1}, {2, 2, 0}, {0, 0, 0}};
  OcpQp qp(d);
  for (int k = 0; k < 2; ++k) {
    qp.stages[k].B << 1.0, 0.0;
    qp.stages[k].R(1, 1) = 1.0;
    qp.stages[k].r << 1.0, 0.0;
  }
  qp.stages[1].A.setConstant(0.5);
  qp.stages[2].Q.setConstant(0.0);
  const OcpRun run = SolveOcpOnce(qp);
  EXPECT_EQ(run.status, QpStatus::kDualInfeasible);
  EXPECT_TRUE(run.sol.u[0].allFinite());
}

TEST(RiccatiSolver, NonConvexStageHessian) {
  OcpDims d{1, {0, 2}, {2, 0}, {0, 0}};
  OcpQp qp(d);
  qp.stages[0].B = Eigen::Matrix2d::Identity();
  qp.stages[0].R = Eigen::Matrix2d::Identity();
  qp.stages[0].lbu.setConstant(-1.0);
  qp.stages[0].ubu.setConstant(1.0);
  qp.stages[1].Q << 1.0, 0.0, 0.0, -0.5;
  const OcpRun run = SolveOcpOnce(qp);
  EXPECT_EQ(run.status, QpStatus::kNonConvex);
  EXPECT_TRUE(run.sol.x[1].allFinite());
}

TEST(RiccatiSolver, IterationLimit) {
  RandomOcpSpec spec;
  spec.ng = 3;
  const OcpQp qp = RandomOcp(spec);
  QpOptions opt;
  opt.max_iterations = 2;
  const OcpRun run = SolveOcpOnce(qp, opt);
  EXPECT_EQ(run.status, QpStatus::kMaxIterations);
  EXPECT_EQ(run.sol.info.iterations, 2);
}

TEST(RiccatiSolver, NotSetUpAndDimensionMismatch) {
  RiccatiSolver solver;
  OcpDims d{0, {0}, {1}, {0}};
  OcpQp qp(d);
  OcpSolution sol(d);
  EXPECT_EQ(solver.SolveOcp(qp, false, &sol), QpStatus::kNotSetUp);
  QpProblem p(QpDims{2, 1});
  QpSolution s(QpDims{2, 1});
  solver.Setup(QpDims{3, 1}, QpOptions{});
  EXPECT_EQ(solver.Solve(p, false, &s), QpStatus::kNotSetUp);
  EXPECT_EQ(solver.name(), "riccati");
}

TEST(RiccatiSolver, DenseInterfaceSmallQp) {
  // min 1/2 |x|^2 - [1 1]x, x1 + x2 <= 1, x >= 0: x = (0.5, 0.5)
  QpProblem p(QpDims{2, 1});
  p.H.setIdentity();
  p.g << -1.0, -1.0;
  p.A << 1.0, 1.0;
  p.ubA << 1.0;
  p.lb.setZero();
  p.objective_constant = 3.0;
  RiccatiSolver solver;
  solver.Setup(p.dims(), QpOptions{});
  QpSolution s(p.dims());
  ASSERT_EQ(solver.Solve(p, false, &s), QpStatus::kSolved);
  EXPECT_NEAR(s.x(0), 0.5, 1e-8);
  EXPECT_NEAR(s.x(1), 0.5, 1e-8);
  EXPECT_NEAR(s.y_constraint(0), 0.5, 1e-8);
  EXPECT_NEAR(s.info.objective, Objective(p, s.x), 1e-12);
  ExpectKkt(p, s, 1e-9, "small dense QP");
  // warm start on the same problem
  ASSERT_EQ(solver.Solve(p, true, &s), QpStatus::kSolved);
  ExpectKkt(p, s, 1e-9, "small dense QP, warm");
}

// ---------------------------------------------------------------------------------------------
// SRBD-like HECTOR OCP (SPEC sections 4-6): 12 states [p; Theta; v; omega], constant state
// folded into b_k, inputs [F1; My1; Mz1; F2; My2; Mz2] (world forces, foot-frame moments with
// flat, yaw-aligned feet), friction pyramid and toe/heel moment rows, Fz bounds.

struct SrbdSpec {
  int N = 10;
  double dt = 0.04;
  bool walking = false;  // alternate single-stance phases (5 inputs) every 5 steps
  bool pushed = false;   // large initial velocity error: many active constraints
};

OcpQp SrbdOcp(const SrbdSpec& sp) {
  const double m = 16.0, g = 9.81, mu = 0.6 / std::sqrt(2.0), lt = 0.1, lh = 0.05;
  const double fmin = 2.0, fmax = 250.0;
  const Eigen::Vector3d inertia(0.541, 0.520, 0.069);
  const Eigen::Vector3d feet[2] = {{0.02, 0.1, -0.55}, {-0.02, -0.1, -0.55}};
  // contact schedule: stance[k][foot]
  std::vector<std::array<bool, 2>> stance(sp.N);
  for (int k = 0; k < sp.N; ++k) {
    const int phase = (k / 5) % 2;
    stance[k] = sp.walking ? std::array<bool, 2>{phase == 0, phase == 1}
                           : std::array<bool, 2>{true, true};
  }
  OcpDims d;
  d.N = sp.N;
  for (int k = 0; k <= sp.N; ++k) {
    int feet_in = 0;
    if (k < sp.N) feet_in = int(stance[k][0]) + int(stance[k][1]);
    d.nx.push_back(k == 0 ? 0 : 12);
    d.nu.push_back(5 * feet_in);
    d.ng.push_back(6 * feet_in);
  }
  OcpQp qp(d);
  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(12);
  x0(2) = 0.55;
  if (sp.pushed) {
    x0.segment<3>(6) << 1.5, -1.2, 0.4;   // velocity
    x0.segment<3>(9) << 1.5, 2.0, -1.0;   // angular velocity
    x0.segment<3>(3) << 0.15, -0.1, 0.2;  // attitude error
  }
  Eigen::VectorXd xref = Eigen::VectorXd::Zero(12);
  xref(2) = 0.55;
  const Eigen::VectorXd qw =
      (Eigen::VectorXd(12) << 500, 500, 500, 150, 150, 150, 1, 1, 3, 1, 1, 1).finished();
  // continuous dynamics (small angles: Theta_dot = omega)
  Eigen::MatrixXd Ac = Eigen::MatrixXd::Zero(12, 12);
  Ac.block<3, 3>(0, 6).setIdentity();
  Ac.block<3, 3>(3, 9).setIdentity();
  Eigen::VectorXd cc = Eigen::VectorXd::Zero(12);
  cc(8) = -g;
  const Eigen::MatrixXd A = Eigen::MatrixXd::Identity(12, 12) + sp.dt * Ac;
  for (int k = 0; k <= sp.N; ++k) {
    OcpStage& s = qp.stages[k];
    if (k > 0) {
      s.Q = 2.0 * qw.asDiagonal();
      s.q = -2.0 * qw.cwiseProduct(xref);
    }
    if (k == sp.N) break;
    const int nu = d.nu[k];
    Eigen::MatrixXd Bc = Eigen::MatrixXd::Zero(12, nu);
    int col = 0, row = 0;
    for (int f = 0; f < 2; ++f) {
      if (!stance[k][f]) continue;
      const Eigen::Vector3d& r = feet[f];
      Eigen::Matrix3d rx;
      rx << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
      Bc.block<3, 3>(6, col) = Eigen::Matrix3d::Identity() / m;
      Bc.block<3, 3>(9, col) = inertia.cwiseInverse().asDiagonal() * rx;
      Bc(10, col + 3) = 1.0 / inertia.y();  // My
      Bc(11, col + 4) = 1.0 / inertia.z();  // Mz
      // Fz bounds, friction pyramid, -l_t Fz <= My <= l_h Fz
      s.lbu(col + 2) = fmin;
      s.ubu(col + 2) = fmax;
      const int fx = col, fy = col + 1, fz = col + 2, my = col + 3;
      auto add_row = [&](std::initializer_list<std::pair<int, double>> coeffs) {
        for (const auto& [c, v] : coeffs) s.D(row, c) = v;
        s.ug(row) = 0.0;
        ++row;
      };
      add_row({{fx, 1.0}, {fz, -mu}});
      add_row({{fx, -1.0}, {fz, -mu}});
      add_row({{fy, 1.0}, {fz, -mu}});
      add_row({{fy, -1.0}, {fz, -mu}});
      add_row({{my, -1.0}, {fz, -lt}});
      add_row({{my, 1.0}, {fz, -lh}});
      for (int i = 0; i < 5; ++i) s.R(col + i, col + i) = 2e-3 * (i < 3 ? 1.0 : 5.0);
      col += 5;
    }
    const Eigen::MatrixXd B = sp.dt * Bc;
    s.B = B;
    if (k == 0) {
      s.b = A * x0 + sp.dt * cc;
    } else {
      s.A = A;
      s.b = sp.dt * cc;
    }
  }
  return qp;
}

int CountActive(const OcpQp& qp, const OcpSolution& s) {
  int active = 0;
  for (int k = 0; k <= qp.dims.N; ++k) {
    for (int i = 0; i < s.y_u[k].size(); ++i) active += std::abs(s.y_u[k](i)) > 1e-6;
    for (int i = 0; i < s.y_g[k].size(); ++i) active += std::abs(s.y_g[k](i)) > 1e-6;
  }
  return active;
}

// a cold solve of the SRBD OCP meets the KKT tolerance and every constraint it enforces
// (SPEC section 5)
void CheckSrbd(const SrbdSpec& sp, const char* label) {
  const OcpQp qp = SrbdOcp(sp);
  RiccatiSolver solver;
  solver.SetupOcp(qp.dims, QpOptions{});
  OcpSolution sol(qp.dims);
  ASSERT_EQ(solver.SolveOcp(qp, false, &sol), QpStatus::kSolved) << label;
  const DenseOcp dq = ToDense(qp);
  ExpectKkt(dq.p, ToDenseSolution(dq, qp, sol), 1e-8, label);
  for (int k = 0; k < qp.dims.N; ++k) {
    const OcpStage& s = qp.stages[k];
    const Eigen::VectorXd gv = s.D * sol.u[k];
    EXPECT_LE((gv - s.ug).maxCoeff(), 1e-6) << label << " stage " << k;
    for (int i = 0; i < qp.dims.nu[k]; ++i) {
      EXPECT_GE(sol.u[k](i), s.lbu(i) - 1e-6);
      EXPECT_LE(sol.u[k](i), s.ubu(i) + 1e-6);
    }
  }
  // the pushed cases are the ones with active constraints
  if (sp.pushed) {
    EXPECT_GT(CountActive(qp, sol), 0) << label;
  }
}

TEST(RiccatiSolverSrbd, StandingH10) { CheckSrbd({10, 0.04, false, false}, "standing h10"); }
TEST(RiccatiSolverSrbd, PushedH10) { CheckSrbd({10, 0.04, false, true}, "pushed h10"); }
TEST(RiccatiSolverSrbd, WalkingH10) { CheckSrbd({10, 0.04, true, false}, "walking h10"); }
TEST(RiccatiSolverSrbd, StandingH50) { CheckSrbd({50, 0.03, false, false}, "standing h50"); }
TEST(RiccatiSolverSrbd, PushedH50) { CheckSrbd({50, 0.03, false, true}, "pushed h50"); }
TEST(RiccatiSolverSrbd, WalkingPushedH50) {
  CheckSrbd({50, 0.03, true, true}, "walking pushed h50");
}

// ---------------------------------------------------------------------------------------------
// real-time memory rule (STYLE 5)

TEST(RiccatiSolver, SolveDoesNotAllocate) {
  SrbdSpec sp{50, 0.03, true, true};
  OcpQp qp = SrbdOcp(sp);
  RiccatiSolver solver;
  solver.SetupOcp(qp.dims, QpOptions{});
  OcpSolution sol(qp.dims);
  solver.SolveOcp(qp, false, &sol);
  std::int64_t count = 0;
  {
    test::AllocCounter counter;
    for (int r = 0; r < 5; ++r) {
      qp.stages[0].b(7) += 0.1;  // data changes every tick
      if (r == 3) solver.SetOcpWarmStart(sol);  // external seed (here its own last solution)
      solver.SolveOcp(qp, (r % 2) == 1, &sol);
    }
    count = counter.count();
  }
  EXPECT_EQ(count, 0);
  EXPECT_EQ(sol.info.status, QpStatus::kSolved);

  // dense single-stage path as well
  RandomOcpSpec spec;
  spec.ng = 3;
  const DenseOcp dq = ToDense(RandomOcp(spec));
  RiccatiSolver dense;
  dense.Setup(dq.p.dims(), QpOptions{});
  QpSolution s(dq.p.dims());
  dense.Solve(dq.p, false, &s);
  {
    test::AllocCounter counter;
    for (int r = 0; r < 3; ++r) dense.Solve(dq.p, r == 1, &s);
    count = counter.count();
  }
  EXPECT_EQ(count, 0);
  EXPECT_EQ(s.info.status, QpStatus::kSolved);
}

}  // namespace
}  // namespace hector::qp

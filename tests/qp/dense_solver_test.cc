// Tests of the dense dual active-set solver (src/hector/qp/dense_solver.h): KKT residuals on
// random QPs, degenerate and infeasible cases, warm start, the HECTOR sample QPs against
// qpOASES, and no heap allocation in Solve().
#include "hector/qp/dense_solver.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "common/alloc_counter.h"
#include "hector/qp/qp_dump.h"

namespace hector::qp {
namespace {

constexpr double kKktTol = 1e-8;

struct Rng {
  explicit Rng(unsigned seed) : gen(seed) {}
  double Uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(gen); }
  Eigen::MatrixXd Matrix(int r, int c) {
    Eigen::MatrixXd M(r, c);
    for (int i = 0; i < r; ++i)
      for (int j = 0; j < c; ++j) M(i, j) = Uniform(-1, 1);
    return M;
  }
  std::mt19937 gen;
};

// Random QP feasible at a known point x0: rows and bounds are placed around x0, some one-sided
// or infinite, so that a fair share is active at the optimum. rank < n gives a singular H.
QpProblem RandomQp(Rng* rng, int n, int m, int rank = -1, int equalities = 0) {
  QpProblem p(QpDims{n, m});
  if (rank < 0) rank = n;
  const Eigen::MatrixXd B = rng->Matrix(rank, n);
  p.H = B.transpose() * B;
  if (rank == n) p.H.diagonal().array() += 0.1;
  p.g = 5.0 * rng->Matrix(n, 1);
  p.A = rng->Matrix(m, n);
  const Eigen::VectorXd x0 = rng->Matrix(n, 1);
  const Eigen::VectorXd ax0 = p.A * x0;
  for (int i = 0; i < n; ++i) {
    const double kind = rng->Uniform(0, 1);
    if (kind < 0.6) {
      p.lb(i) = x0(i) - rng->Uniform(0, 1);
      p.ub(i) = x0(i) + rng->Uniform(0, 1);
    } else if (kind < 0.8) {
      p.lb(i) = x0(i) - rng->Uniform(0, 1);
    }
  }
  for (int j = 0; j < m; ++j) {
    const double kind = rng->Uniform(0, 1);
    if (j < equalities) {
      p.lbA(j) = p.ubA(j) = ax0(j);
    } else if (kind < 0.4) {
      p.lbA(j) = ax0(j) - rng->Uniform(0, 1);
      p.ubA(j) = ax0(j) + rng->Uniform(0, 1);
    } else if (kind < 0.7) {
      p.ubA(j) = ax0(j) + rng->Uniform(0, 0.5);
    } else if (kind < 0.9) {
      p.lbA(j) = ax0(j) - rng->Uniform(0, 0.5);
    }
  }
  return p;
}

struct SolveRun {
  QpStatus status;
  QpSolution sol;
};

SolveRun SolveOnce(const QpProblem& p, QpOptions options = QpOptions{}) {
  DenseSolver solver;
  solver.Setup(p.dims(), options);
  SolveRun r{QpStatus::kNotSetUp, QpSolution(p.dims())};
  r.status = solver.Solve(p, false, &r.sol);
  return r;
}

void ExpectKkt(const QpProblem& p, const QpSolution& s, double tol = kKktTol) {
  ASSERT_TRUE(s.x.allFinite());
  const KktResiduals k = ComputeKkt(p, s);
  EXPECT_LE(k.primal, tol);
  EXPECT_LE(k.dual, tol);
  EXPECT_LE(k.complementarity, tol);
  EXPECT_NEAR(s.info.objective, Objective(p, s.x), 1e-9 * (1 + std::abs(s.info.objective)));
}

TEST(DenseSolver, Name) {
  DenseSolver s;
  EXPECT_EQ(s.name(), "dense");
}

TEST(DenseSolver, RandomFeasibleKkt) {
  Rng rng(1234);
  for (int n : {12, 25, 50, 100, 200}) {
    for (int rep = 0; rep < 3; ++rep) {
      const QpProblem p = RandomQp(&rng, n, 2 * n);
      const SolveRun r = SolveOnce(p);
      ASSERT_EQ(r.status, QpStatus::kSolved) << "n " << n << " rep " << rep;
      ExpectKkt(p, r.sol);
      EXPECT_GT(r.sol.info.iterations, 0);
      EXPECT_LE(r.sol.info.primal_residual, 1e-9);
    }
  }
}

TEST(DenseSolver, EqualityConstrainedMatchesKktSystem) {
  Rng rng(7);
  const int n = 30, me = 10;
  QpProblem p = RandomQp(&rng, n, me, -1, me);
  p.lb.setConstant(-kInf);
  p.ub.setConstant(kInf);
  const SolveRun r = SolveOnce(p);
  ASSERT_EQ(r.status, QpStatus::kSolved);
  ExpectKkt(p, r.sol);
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + me, n + me);
  K.topLeftCorner(n, n) = p.H;
  K.topRightCorner(n, me) = p.A.transpose();
  K.bottomLeftCorner(me, n) = p.A;
  Eigen::VectorXd rhs(n + me);
  rhs << -p.g, p.lbA;
  const Eigen::VectorXd z = K.partialPivLu().solve(rhs);
  EXPECT_LE((r.sol.x - z.head(n)).lpNorm<Eigen::Infinity>(), 1e-8);
  EXPECT_LE((r.sol.y_constraint - z.tail(me)).lpNorm<Eigen::Infinity>(), 1e-7);
}

TEST(DenseSolver, RandomWithEqualitiesAndBounds) {
  Rng rng(99);
  for (int n : {20, 60, 120}) {
    const QpProblem p = RandomQp(&rng, n, n, -1, n / 4);
    const SolveRun r = SolveOnce(p);
    ASSERT_EQ(r.status, QpStatus::kSolved) << n;
    ExpectKkt(p, r.sol);
  }
}

TEST(DenseSolver, SemidefiniteHessian) {
  Rng rng(42);
  for (int n : {12, 40, 80}) {
    const QpProblem p = RandomQp(&rng, n, n, n / 2);
    const SolveRun r = SolveOnce(p);
    ASSERT_EQ(r.status, QpStatus::kSolved) << n;
    ExpectKkt(p, r.sol);
  }
  // an LP (H = 0) on a box: x = argmin g'x
  QpProblem lp(QpDims{3, 1});
  lp.g << 1, -2, 0.5;
  lp.lb.setConstant(-1);
  lp.ub.setConstant(2);
  lp.A << 1, 1, 1;
  lp.ubA << 3;
  DenseSolver solver;
  solver.Setup(lp.dims(), QpOptions{});
  QpSolution s(lp.dims());
  ASSERT_EQ(solver.Solve(lp, false, &s), QpStatus::kSolved);
  EXPECT_TRUE(solver.used_proximal());
  EXPECT_NEAR(s.x(0), -1, 1e-8);
  EXPECT_NEAR(s.x(1), 2, 1e-8);
  EXPECT_NEAR(s.x(2), -1, 1e-8);
  ExpectKkt(lp, s);
}

TEST(DenseSolver, PrimalInfeasible) {
  QpProblem p(QpDims{2, 1});
  p.H.setIdentity();
  p.lb.setZero();
  p.ub.setOnes();
  p.A << 1, 1;
  p.lbA << 3;
  EXPECT_EQ(SolveOnce(p).status, QpStatus::kPrimalInfeasible);
  // inconsistent equalities through a dependent row
  QpProblem q(QpDims{3, 3});
  q.H.setIdentity();
  q.A << 1, 0, 1, 0, 1, 1, 1, 1, 2;
  q.lbA << 1, 1, 3;
  q.ubA = q.lbA;
  const SolveRun r = SolveOnce(q);
  EXPECT_EQ(r.status, QpStatus::kPrimalInfeasible);
  EXPECT_TRUE(r.sol.x.allFinite());
  // crossed bounds
  QpProblem c(QpDims{1, 0});
  c.H.setIdentity();
  c.lb << 1;
  c.ub << 0;
  EXPECT_EQ(SolveOnce(c).status, QpStatus::kPrimalInfeasible);
}

TEST(DenseSolver, Unbounded) {
  QpProblem p(QpDims{2, 1});
  p.H(0, 0) = 1;
  p.g << 0, -1;
  p.A << 1, 0;
  p.lbA << -1;
  p.ubA << 1;
  p.lb(1) = 0;  // x1 bounded below only, pulled to +inf
  const SolveRun r = SolveOnce(p);
  EXPECT_EQ(r.status, QpStatus::kDualInfeasible);
  EXPECT_TRUE(r.sol.x.allFinite());
}

TEST(DenseSolver, NonConvex) {
  QpProblem p(QpDims{2, 0});
  p.H << 1, 0, 0, -1;
  p.lb.setConstant(-1);
  p.ub.setConstant(1);
  const SolveRun r = SolveOnce(p);
  EXPECT_EQ(r.status, QpStatus::kNonConvex);
  EXPECT_TRUE(r.sol.x.allFinite());
}

TEST(DenseSolver, DuplicateRows) {
  Rng rng(5);
  const int n = 40, m = 40;
  const QpProblem p = RandomQp(&rng, n, m);
  QpProblem d(QpDims{n, 3 * m});
  d.H = p.H;
  d.g = p.g;
  d.lb = p.lb;
  d.ub = p.ub;
  for (int k = 0; k < 3; ++k) {
    d.A.middleRows(k * m, m) = p.A * (k + 1.0);  // scaled copies
    d.lbA.segment(k * m, m) = p.lbA * (k + 1.0);
    d.ubA.segment(k * m, m) = p.ubA * (k + 1.0);
  }
  for (int j = 0; j < 3 * m; ++j) {  // keep infinities infinite
    if (!(std::abs(d.lbA(j)) < kInf)) d.lbA(j) = -kInf;
    if (!(std::abs(d.ubA(j)) < kInf)) d.ubA(j) = kInf;
  }
  const SolveRun a = SolveOnce(p), b = SolveOnce(d);
  ASSERT_EQ(a.status, QpStatus::kSolved);
  ASSERT_EQ(b.status, QpStatus::kSolved);
  ExpectKkt(d, b.sol);
  EXPECT_NEAR(a.sol.info.objective, b.sol.info.objective, 1e-8 * (1 + std::abs(a.sol.info.objective)));
}

TEST(DenseSolver, DependentEqualities) {
  Rng rng(11);
  const int n = 20;
  QpProblem p = RandomQp(&rng, n, 6, -1, 6);
  p.A.row(4) = p.A.row(0) + 2 * p.A.row(1);  // consistent dependent rows
  p.lbA(4) = p.ubA(4) = p.lbA(0) + 2 * p.lbA(1);
  p.A.row(5) = p.A.row(2);
  p.lbA(5) = p.ubA(5) = p.lbA(2);
  const SolveRun r = SolveOnce(p);
  ASSERT_EQ(r.status, QpStatus::kSolved);
  ExpectKkt(p, r.sol);
  p.lbA(5) = p.ubA(5) = p.lbA(2) + 0.1;  // now inconsistent
  EXPECT_EQ(SolveOnce(p).status, QpStatus::kPrimalInfeasible);
}

TEST(DenseSolver, ZeroRowsWithRoundoffRhs) {
  Rng rng(3);
  QpProblem p = RandomQp(&rng, 16, 4);
  p.A.row(2).setZero();
  p.lbA(2) = -kInf;
  p.ubA(2) = -1e-17;  // 0 <= -1e-17: feasible within tolerance
  p.A.row(3).setZero();
  p.lbA(3) = 1e-17;
  p.ubA(3) = kInf;
  const SolveRun r = SolveOnce(p);
  ASSERT_EQ(r.status, QpStatus::kSolved);
  ExpectKkt(p, r.sol);
  p.ubA(2) = -1e-3;  // clearly infeasible
  EXPECT_EQ(SolveOnce(p).status, QpStatus::kPrimalInfeasible);
}

TEST(DenseSolver, WarmStartSequenceMatchesCold) {
  Rng rng(2024);
  const int n = 60, m = 120;
  QpProblem p = RandomQp(&rng, n, m);
  DenseSolver warm, cold;
  warm.Setup(p.dims(), QpOptions{});
  cold.Setup(p.dims(), QpOptions{});
  QpSolution sw(p.dims()), sc(p.dims());
  int it_warm = 0, it_cold = 0;
  for (int k = 0; k < 30; ++k) {
    const Eigen::MatrixXd dB = 0.02 * rng.Matrix(n, n);
    p.H += dB.transpose() * dB;
    p.A += 0.01 * rng.Matrix(m, n);
    p.g += 0.05 * rng.Matrix(n, 1);
    ASSERT_EQ(warm.Solve(p, true, &sw), QpStatus::kSolved) << k;
    ASSERT_EQ(cold.Solve(p, false, &sc), QpStatus::kSolved) << k;
    ExpectKkt(p, sw);
    EXPECT_LE((sw.x - sc.x).lpNorm<Eigen::Infinity>(), 1e-8) << k;
    it_warm += sw.info.iterations;
    it_cold += sc.info.iterations;
  }
  EXPECT_LT(it_warm, it_cold);
}

// qpOASES' objective per HECTOR sample (tests/data/qp/hector/problems.tsv); a missing table
// fails
std::map<std::string, double> HectorReference() {
  std::map<std::string, double> ref;
  const std::string table = std::string(HECTOR_QP_DATA_DIR) + "/hector/problems.tsv";
  std::ifstream f(table);
  EXPECT_TRUE(f.good()) << "QP data table missing: " << table;
  std::string line;
  std::getline(f, line);
  while (std::getline(f, line)) {
    std::istringstream ss(line);
    std::string name;
    int n = 0, m = 0;
    double obj = 0;
    if (ss >> name >> n >> m >> obj) ref[name] = obj;
  }
  EXPECT_EQ(ref.size(), 24u) << table;
  return ref;
}

TEST(DenseSolver, HectorSamplesMatchQpOases) {
  const auto ref = HectorReference();
  const std::string dir = std::string(HECTOR_QP_DATA_DIR) + "/hector/";
  DenseSolver warm_solver;
  std::string family;
  for (const auto& [name, obj] : ref) {
    const QpProblem p = ReadQpFile(dir + name + ".txt");
    const SolveRun r = SolveOnce(p);
    ASSERT_EQ(r.status, QpStatus::kSolved) << name;
    ExpectKkt(p, r.sol, 1e-9);
    EXPECT_LE(std::abs(r.sol.info.objective - obj) / std::max(1.0, std::abs(obj)), 1e-6) << name;
    // warm start along the family's sequence (files are sorted by tick)
    const std::string fam = name.substr(0, name.size() - 5);
    if (fam != family) {
      warm_solver.Setup(p.dims(), QpOptions{});
      family = fam;
    }
    QpSolution s(p.dims());
    ASSERT_EQ(warm_solver.Solve(p, true, &s), QpStatus::kSolved) << name;
    EXPECT_LE(std::abs(s.info.objective - obj) / std::max(1.0, std::abs(obj)), 1e-6) << name;
  }
}

TEST(DenseSolver, NoHeapAllocationInSolve) {
  Rng rng(77);
  const int n = 50, m = 100;
  QpProblem p = RandomQp(&rng, n, m);
  QpProblem psd = RandomQp(&rng, n, m, n / 2);
  QpProblem infeasible = p;
  infeasible.lb(0) = 1;
  infeasible.ub(0) = 0.5;
  QpProblem dep = infeasible;
  dep.lb(0) = -kInf;
  dep.ub(0) = kInf;
  dep.A.row(1) = dep.A.row(0);
  dep.lbA(0) = 1;
  dep.ubA(0) = 1;
  dep.lbA(1) = 2;
  dep.ubA(1) = 2;
  DenseSolver solver;
  solver.Setup(p.dims(), QpOptions{});
  QpSolution s(p.dims());
  const Eigen::MatrixXd dB = 0.05 * rng.Matrix(n, n);
  const Eigen::MatrixXd dH = dB.transpose() * dB;
  const Eigen::MatrixXd dA = 0.01 * rng.Matrix(m, n);
  int solved = 0;
  {
    test::AllocCounter counter;
    for (int k = 0; k < 20; ++k) {
      p.H += dH;
      p.A += dA;
      solved += solver.Solve(p, k % 2 == 0, &s) == QpStatus::kSolved;
      solved += solver.Solve(psd, true, &s) == QpStatus::kSolved;
      solver.Solve(infeasible, true, &s);
      solver.Solve(dep, false, &s);
    }
    EXPECT_EQ(counter.count(), 0);
  }
  EXPECT_EQ(solved, 40);
}

TEST(DenseSolver, NoHeapAllocationOnHectorSequence) {
  ASSERT_FALSE(HectorReference().empty());
  const std::string dir = std::string(HECTOR_QP_DATA_DIR) + "/hector/";
  std::vector<QpProblem> seq;
  for (const char* t : {"0000", "0060", "0120", "0180", "0240"}) {
    seq.push_back(ReadQpFile(dir + "h10_standing_amp10_" + t + ".txt"));
  }
  DenseSolver solver;
  solver.Setup(seq[0].dims(), QpOptions{});
  QpSolution s(seq[0].dims());
  test::AllocCounter counter;
  for (int rep = 0; rep < 3; ++rep) {
    for (const QpProblem& p : seq) {
      EXPECT_EQ(solver.Solve(p, true, &s), QpStatus::kSolved);
      EXPECT_EQ(solver.Solve(p, false, &s), QpStatus::kSolved);
    }
  }
  EXPECT_EQ(counter.count(), 0);
}

TEST(DenseSolver, NotSetUp) {
  DenseSolver solver;
  QpProblem p(QpDims{2, 0});
  QpSolution s(p.dims());
  EXPECT_EQ(solver.Solve(p, false, &s), QpStatus::kNotSetUp);
}

}  // namespace
}  // namespace hector::qp

#include "qp/qp_examples.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

namespace hector::qp::test {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

MatrixXd RandomNormal(int rows, int cols, std::mt19937* rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  MatrixXd M(rows, cols);
  for (int j = 0; j < cols; ++j) {
    for (int i = 0; i < rows; ++i) M(i, j) = normal(*rng);
  }
  return M;
}

double Uniform(double lo, double hi, std::mt19937* rng) {
  return std::uniform_real_distribution<double>(lo, hi)(*rng);
}

// fills f_star from x_star
void Finish(QpExample* e) { e->f_star = Objective(e->problem, e->x_star); }

}  // namespace

QpExample RandomFeasibleQp(const RandomQpSpec& spec) {
  std::mt19937 rng(spec.seed);
  const int n = spec.n;
  const int m = spec.m;
  QpExample e;
  e.name = "random_n" + std::to_string(n) + "_m" + std::to_string(m) + "_s" +
           std::to_string(spec.seed);
  QpProblem& p = e.problem;
  p = QpProblem(QpDims{n, m});

  // hessian: M M' (+ a positive diagonal when definite)
  const bool definite = spec.hessian_rank < 0 || spec.hessian_rank >= n;
  const int rank = definite ? n : spec.hessian_rank;
  const MatrixXd M =
      RandomNormal(n, rank, &rng) / std::sqrt(static_cast<double>(std::max(1, rank)));
  p.H = M * M.transpose();
  if (definite) {
    for (int i = 0; i < n; ++i) p.H(i, i) += Uniform(0.1, 1.0, &rng);
  }
  p.H = (0.5 * (p.H + p.H.transpose())).eval();

  // rows with scales over a few decades
  p.A = RandomNormal(m, n, &rng);
  VectorXd row_scale(m);
  for (int j = 0; j < m; ++j) {
    row_scale(j) = std::pow(10.0, Uniform(-spec.row_scale_decades, spec.row_scale_decades, &rng));
    p.A.row(j) *= row_scale(j);
  }

  e.x_star = VectorXd(n);
  for (int i = 0; i < n; ++i) e.x_star(i) = Uniform(-1.0, 1.0, &rng);
  const VectorXd ax = p.A * e.x_star;

  VectorXd y_bound = VectorXd::Zero(n);
  VectorXd y_row = VectorXd::Zero(m);
  int budget = static_cast<int>(0.7 * n) - spec.num_equalities;

  // equalities first: always active, multipliers of any sign
  for (int j = 0; j < spec.num_equalities && j < m; ++j) {
    p.lbA(j) = p.ubA(j) = ax(j);
    y_row(j) = Uniform(-1.0, 1.0, &rng);
  }
  // the remaining constraints (bounds 0..n-1, rows n..n+m-1) in random order
  std::vector<int> order;
  for (int c = 0; c < n + m; ++c) {
    if (c >= n && c - n < spec.num_equalities) continue;
    order.push_back(c);
  }
  std::shuffle(order.begin(), order.end(), rng);
  for (const int c : order) {
    const bool is_row = c >= n;
    const double value = is_row ? ax(c - n) : e.x_star(c);
    const double scale = is_row ? row_scale(c - n) * std::sqrt(static_cast<double>(n)) : 1.0;
    double lo, hi, y = 0.0;
    const bool active = budget > 0 && Uniform(0.0, 1.0, &rng) < spec.active_probability;
    auto slack = [&] { return Uniform(0.1, 1.0, &rng) * scale; };
    auto maybe_inf = [&](double v, double inf) {
      return Uniform(0.0, 1.0, &rng) < spec.infinite_probability ? inf : v;
    };
    if (active) {
      --budget;
      const double mu = Uniform(0.1, 1.0, &rng);
      if (Uniform(0.0, 1.0, &rng) < 0.5) {  // at the lower side
        lo = value;
        hi = maybe_inf(value + slack(), kInf);
        y = -mu;
      } else {
        hi = value;
        lo = maybe_inf(value - slack(), -kInf);
        y = mu;
      }
    } else {
      lo = maybe_inf(value - slack(), -kInf);
      hi = maybe_inf(value + slack(), kInf);
    }
    if (is_row) {
      p.lbA(c - n) = lo;
      p.ubA(c - n) = hi;
      y_row(c - n) = y;
    } else {
      p.lb(c) = lo;
      p.ub(c) = hi;
      y_bound(c) = y;
    }
  }
  // stationarity at x*: H x* + g + y_bound + A' y_row = 0
  p.g = -(p.H * e.x_star + y_bound + p.A.transpose() * y_row);
  e.x_unique = definite;
  Finish(&e);
  return e;
}

QpExample EqualityOnlyQp(int n, int m, unsigned seed) {
  RandomQpSpec spec;
  spec.n = n;
  spec.m = m;
  spec.num_equalities = m;
  spec.active_probability = 0.0;
  spec.infinite_probability = 1.0;
  spec.seed = seed;
  QpExample e = RandomFeasibleQp(spec);
  e.name = "equality_only_n" + std::to_string(n) + "_m" + std::to_string(m);
  return e;
}

std::vector<QpExample> InfeasibleExamples() {
  std::vector<QpExample> out;
  {
    QpExample e;
    e.name = "rows_contradict";
    e.problem = QpProblem(QpDims{4, 2});
    e.problem.H.setIdentity();
    e.problem.A.row(0) << 1, 1, 0, 0;
    e.problem.A.row(1) << 1, 1, 0, 0;
    e.problem.lbA(0) = 2.0;
    e.problem.ubA(1) = 1.0;
    e.expected = QpStatus::kPrimalInfeasible;
    out.push_back(e);
  }
  {
    const int n = 6;
    QpExample e;
    e.name = "rows_against_bounds";
    e.problem = QpProblem(QpDims{n, 1});
    e.problem.H.setIdentity();
    e.problem.lb.setZero();
    e.problem.ub.setOnes();
    e.problem.A.setOnes();
    e.problem.lbA(0) = n + 1.0;
    e.expected = QpStatus::kPrimalInfeasible;
    out.push_back(e);
  }
  {
    QpExample e;
    e.name = "inconsistent_equalities";
    e.problem = QpProblem(QpDims{3, 3});
    e.problem.H.setIdentity();
    e.problem.A << 1, 1, 0, 0, 1, 1, 1, 2, 1;  // row 2 = row 0 + row 1
    e.problem.lbA << 1, 1, 3;                  // but 1 + 1 != 3
    e.problem.ubA = e.problem.lbA;
    e.expected = QpStatus::kPrimalInfeasible;
    out.push_back(e);
  }
  {
    // random MPC-sized QP with one row that no point of the box can reach
    RandomQpSpec spec;
    spec.n = 50;
    spec.m = 100;
    spec.seed = 11;
    spec.infinite_probability = 0.0;
    QpExample e = RandomFeasibleQp(spec);
    e.name = "random_unreachable_row";
    QpProblem& p = e.problem;
    p.lb.setConstant(-1.0);
    p.ub.setConstant(1.0);
    const int row = 7;
    p.lbA(row) = p.A.row(row).cwiseAbs().sum() * 1.01 + 0.1;
    p.ubA(row) = kInf;
    e.expected = QpStatus::kPrimalInfeasible;
    out.push_back(e);
  }
  return out;
}

std::vector<QpExample> UnboundedExamples() {
  std::vector<QpExample> out;
  {
    QpExample e;
    e.name = "zero_curvature_direction";
    e.problem = QpProblem(QpDims{4, 1});
    e.problem.H.diagonal() << 1, 1, 1, 0;
    e.problem.g << 0.5, -0.2, 0.1, -1.0;
    e.problem.A.row(0) << 1, 1, 1, 0;  // does not restrict x3
    e.problem.lbA(0) = -1.0;
    e.problem.ubA(0) = 1.0;
    e.problem.lb.setConstant(-10.0);
    e.problem.lb(3) = 0.0;  // x3 in [0, inf), g(3) < 0
    e.problem.ub.setConstant(10.0);
    e.problem.ub(3) = kInf;
    e.expected = QpStatus::kDualInfeasible;
    out.push_back(e);
  }
  {
    QpExample e;
    e.name = "unbounded_lp";
    e.problem = QpProblem(QpDims{3, 1});
    e.problem.g << 1, 1, -1;
    e.problem.lb.setZero();
    e.problem.A.row(0) << 1, 1, -1;  // x1 + x2 - x3 <= 1 lets x3 grow
    e.problem.ubA(0) = 1.0;
    e.expected = QpStatus::kDualInfeasible;
    out.push_back(e);
  }
  return out;
}

std::vector<QpExample> NonConvexExamples() {
  std::vector<QpExample> out;
  {
    QpExample e;
    e.name = "saddle_on_box";
    e.problem = QpProblem(QpDims{2, 0});
    e.problem.H.diagonal() << 1, -1;
    e.problem.g << 0.1, 0.1;
    e.problem.lb.setConstant(-1.0);
    e.problem.ub.setConstant(1.0);
    e.expected = QpStatus::kNonConvex;
    out.push_back(e);
  }
  {
    std::mt19937 rng(23);
    const int n = 20;
    QpExample e;
    e.name = "random_one_negative_eigenvalue";
    e.problem = QpProblem(QpDims{n, 10});
    const Eigen::HouseholderQR<MatrixXd> qr(RandomNormal(n, n, &rng));
    const MatrixXd Q = qr.householderQ();
    VectorXd eig(n);
    for (int i = 0; i < n; ++i) eig(i) = Uniform(0.1, 1.0, &rng);
    eig(3) = -0.5;
    e.problem.H = Q * eig.asDiagonal() * Q.transpose();
    e.problem.H = (0.5 * (e.problem.H + e.problem.H.transpose())).eval();
    e.problem.g = RandomNormal(n, 1, &rng);
    e.problem.A = RandomNormal(10, n, &rng);
    e.problem.lbA.setConstant(-1.0);
    e.problem.ubA.setConstant(1.0);
    e.problem.lb.setConstant(-2.0);
    e.problem.ub.setConstant(2.0);
    e.expected = QpStatus::kNonConvex;
    out.push_back(e);
  }
  return out;
}

std::vector<QpExample> DegenerateExamples() {
  std::vector<QpExample> out;
  auto base = [](int n, int m, int num_eq, unsigned seed) {
    RandomQpSpec spec;
    spec.n = n;
    spec.m = m;
    spec.num_equalities = num_eq;
    spec.seed = seed;
    spec.active_probability = 0.35;
    return RandomFeasibleQp(spec);
  };
  auto append_rows = [](QpProblem* p, const MatrixXd& rows, const VectorXd& lo,
                        const VectorXd& hi) {
    const int m0 = static_cast<int>(p->A.rows());
    const int k = static_cast<int>(rows.rows());
    MatrixXd A(m0 + k, p->A.cols());
    A << p->A, rows;
    VectorXd lb(m0 + k), ub(m0 + k);
    lb << p->lbA, lo;
    ub << p->ubA, hi;
    p->A = A;
    p->lbA = lb;
    p->ubA = ub;
  };
  {
    // every active row appears twice (the KKT point keeps its multipliers, the copies get 0)
    QpExample e = base(20, 20, 2, 31);
    e.name = "duplicate_active_rows";
    const VectorXd ax = e.problem.A * e.x_star;
    std::vector<int> active;
    for (int j = 0; j < e.problem.A.rows(); ++j) {
      if (std::abs(ax(j) - e.problem.lbA(j)) < 1e-12 ||
          std::abs(ax(j) - e.problem.ubA(j)) < 1e-12) {
        active.push_back(j);
      }
    }
    active.push_back(5);  // and one inactive row
    MatrixXd rows(active.size(), 20);
    VectorXd lo(active.size()), hi(active.size());
    for (std::size_t k = 0; k < active.size(); ++k) {
      rows.row(k) = e.problem.A.row(active[k]);
      lo(k) = e.problem.lbA(active[k]);
      hi(k) = e.problem.ubA(active[k]);
    }
    append_rows(&e.problem, rows, lo, hi);
    Finish(&e);
    out.push_back(e);
  }
  {
    // equalities e0 + e1 and 2 e2 - e3 repeated as extra equality rows
    QpExample e = base(20, 16, 4, 37);
    e.name = "dependent_equalities";
    MatrixXd rows(2, 20);
    rows.row(0) = e.problem.A.row(0) + e.problem.A.row(1);
    rows.row(1) = 2.0 * e.problem.A.row(2) - e.problem.A.row(3);
    const VectorXd b = rows * e.x_star;
    append_rows(&e.problem, rows, b, b);
    Finish(&e);
    out.push_back(e);
  }
  {
    // LIPMWALK: all-zero rows "0 <= h" with h = -1e-17 (and the mirrored and equality forms)
    QpExample e = base(16, 32, 0, 41);
    e.name = "zero_rows_tiny_rhs";
    MatrixXd rows = MatrixXd::Zero(5, 16);
    VectorXd lo(5), hi(5);
    lo << -kInf, 1e-17, -1e-17, 0.0, -kInf;
    hi << -1e-17, kInf, -1e-17, 0.0, -2.78e-17;
    append_rows(&e.problem, rows, lo, hi);
    Finish(&e);
    out.push_back(e);
  }
  {
    // weakly active: inactive rows and bounds moved onto x* with zero multiplier, so more
    // constraints are active than there are variables
    QpExample e = base(20, 30, 0, 43);
    e.name = "weakly_active";
    QpProblem& p = e.problem;
    const VectorXd ax = p.A * e.x_star;
    int moved = 0;
    for (int j = 0; j < p.A.rows() && moved < 10; ++j) {
      if (std::abs(ax(j) - p.lbA(j)) > 1e-9 && std::abs(ax(j) - p.ubA(j)) > 1e-9) {
        if (j % 2 == 0) p.lbA(j) = ax(j);
        else p.ubA(j) = ax(j);
        ++moved;
      }
    }
    for (int i = 0; i < p.lb.size() && moved < 20; ++i) {
      if (std::abs(e.x_star(i) - p.lb(i)) > 1e-9 && std::abs(e.x_star(i) - p.ub(i)) > 1e-9) {
        p.ub(i) = e.x_star(i);
        ++moved;
      }
    }
    Finish(&e);
    out.push_back(e);
  }
  {
    // fixed variables lb == ub at inactive variables (zero multiplier)
    QpExample e = base(24, 24, 2, 47);
    e.name = "fixed_variables";
    QpProblem& p = e.problem;
    int fixed = 0;
    for (int i = 0; i < p.lb.size() && fixed < 5; ++i) {
      if (std::abs(e.x_star(i) - p.lb(i)) > 1e-9 && std::abs(e.x_star(i) - p.ub(i)) > 1e-9) {
        p.lb(i) = p.ub(i) = e.x_star(i);
        ++fixed;
      }
    }
    Finish(&e);
    out.push_back(e);
  }
  return out;
}

std::vector<QpProblem> PerturbedSequence(const QpProblem& base, int steps, double relative,
                                         unsigned seed, const VectorXd& feasible_point) {
  std::mt19937 rng(seed);
  std::vector<QpProblem> out;
  QpProblem p = base;
  const int n = static_cast<int>(base.g.size());
  const int m = static_cast<int>(base.A.rows());
  const double h_scale = std::max(1.0, base.H.cwiseAbs().maxCoeff());
  const double g_scale = std::max(1.0, n > 0 ? base.g.cwiseAbs().maxCoeff() : 0.0);
  for (int k = 0; k < steps; ++k) {
    // H + relative * (PSD matrix): stays positive definite
    const MatrixXd B = RandomNormal(n, n, &rng) / std::sqrt(static_cast<double>(n));
    p.H += relative * h_scale * (B * B.transpose());
    p.H = (0.5 * (p.H + p.H.transpose())).eval();
    for (int j = 0; j < m; ++j) {
      const double row = std::max(1e-12, base.A.row(j).cwiseAbs().maxCoeff());
      const Eigen::RowVectorXd delta = relative * row * RandomNormal(1, n, &rng);
      p.A.row(j) += delta;
      const double shift = delta.dot(feasible_point);
      if (p.lbA(j) > -kInf) p.lbA(j) += shift;
      if (p.ubA(j) < kInf) p.ubA(j) += shift;
    }
    p.g += relative * g_scale * RandomNormal(n, 1, &rng);
    out.push_back(p);
  }
  return out;
}

}  // namespace hector::qp::test

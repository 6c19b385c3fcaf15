#include "hector/qp/dense_solver.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "hector/common/error.h"
#include "hector/common/simd_clones.h"
#include "hector/qp/cholesky_panel.h"

namespace hector::qp {

namespace {

using Eigen::Map;
using Eigen::VectorXd;

bool IsFinite(double b) { return std::abs(b) < kInf; }

// SetWarmStart(): multipliers below this fraction of the largest (or of 1) count as inactive
constexpr double kWarmMultiplierFraction = 1e-9;

// true when no entry of x[0, n) is infinite or NaN: x * 0 is +-0 for finite x and NaN
// otherwise, summed in four independent lanes (vectorizes; Eigen's allFinite() compares and
// branches per entry)
bool AllFiniteEntries(const double* x, Eigen::Index n) {
  double acc[4] = {0.0, 0.0, 0.0, 0.0};
  Eigen::Index i = 0;
  for (; i + 4 <= n; i += 4) {
    for (int j = 0; j < 4; ++j) acc[j] += x[i + j] * 0.0;
  }
  for (; i < n; ++i) acc[0] += x[i] * 0.0;
  return (acc[0] + acc[1]) + (acc[2] + acc[3]) == 0.0;
}

}  // namespace

void DenseSolver::Setup(const QpDims& dims, const QpOptions& options) {
  n_ = dims.n;
  m_ = dims.m;
  options_ = options;
  const int n = n_, m = m_, nc = n + m;
  L_ = Eigen::MatrixXd::Zero(n, n);
  N_ = Eigen::MatrixXd::Zero(n, n + 1);
  C_ = Eigen::MatrixXd::Zero(n + 1, n + 1);
  for (VectorXd* v : {&v_, &u_, &x_, &gk_, &xk_, &dx_, &wn_, &wn2_, &hx_, &res_, &warm_x_,
                      &cg_g_, &cg_z_, &cg_p_, &cg_hp_, &cg_vh_, &cg_best_}) {
    *v = VectorXd::Zero(n);
  }
  for (VectorXd* v : {&lam_, &lam_star_, &beta_, &dep_, &wq_}) *v = VectorXd::Zero(n + 1);
  ax_ = VectorXd::Zero(m);
  cg_ax_ = VectorXd::Zero(m);
  cg_ap_ = VectorXd::Zero(m);
  cg_w_ = VectorXd::Zero(n + 1);
  aty_ = VectorXd::Zero(n);
  row_norm_ = VectorXd::Zero(m);
  cand_ = VectorXd::Zero(2 * nc + 1);
  cand_idx_.assign(2 * nc + 1, 0);
  order_.assign(2 * nc + 1, 0);
  act_.assign(n + 1, 0);
  side_.assign(n + 1, 0);
  eq_.assign(n + 1, 0);
  state_.assign(nc, 0);
  warm_act_.assign(n + 1, 0);
  warm_side_.assign(n + 1, 0);
  q_ = 0;
  warm_count_ = 0;
  has_warm_x_ = false;
  eps_ = 0.0;
  setup_ = true;
}

// Left-looking Cholesky H + shift I = L L' (lower triangle of H read). False if a pivot is not
// above min_pivot (also when it is NaN).
HECTOR_SIMD_CLONES
bool DenseSolver::Factorize(const Eigen::MatrixXd& H, double shift, double min_pivot) {
  // L = lower(H + shift I), then in place a right-looking Cholesky by panels of 4 columns:
  // each panel column by column, then one update of the trailing columns (cholesky_panel.h;
  // plain loops that vectorize in each clone). A pivot d at or below min_pivot fails.
  const int n = n_;
  const std::ptrdiff_t ld = L_.outerStride();
  double* __restrict a = L_.data();
  for (int j = 0; j < n; ++j) {
    const double* __restrict hj = H.data() + static_cast<std::ptrdiff_t>(j) * H.outerStride();
    double* __restrict lj = a + j * ld;
    for (int i = j; i < n; ++i) lj[i] = hj[i];
    lj[j] += shift;
  }
  for (int jb = 0; jb < n; jb += 4) {
    const int je = std::min(jb + 4, n);
    for (int j = jb; j < je; ++j) {
      double* __restrict cj = a + j * ld;
      const double d = cj[j];
      if (!(d > min_pivot)) return false;
      const double ljj = std::sqrt(d);
      cj[j] = ljj;
      const double inv = 1.0 / ljj;
      for (int i = j + 1; i < n; ++i) cj[i] *= inv;
      for (int c = j + 1; c < je; ++c) {
        const double f = cj[c];
        double* __restrict cc = a + c * ld;
        for (int i = c; i < n; ++i) cc[i] -= cj[i] * f;
      }
    }
    internal::CholeskyPanelUpdate(a, ld, n, jb, je);
  }
  return true;
}

HECTOR_SIMD_CLONES
void DenseSolver::ForwardSolve(int start, double* y) const {
  // column-oriented forward substitution (an axpy per column: vectorizes in each clone)
  const int n = n_;
  const std::ptrdiff_t ld = L_.outerStride();
  const double* __restrict a = L_.data();
  for (int j = start; j < n; ++j) {
    const double* __restrict cj = a + j * ld;
    const double yj = y[j] / cj[j];
    y[j] = yj;
    if (yj == 0.0) continue;  // exact: the column adds nothing
    for (int i = j + 1; i < n; ++i) y[i] -= cj[i] * yj;
  }
}

void DenseSolver::BackwardSolve(double* y) const {
  Map<VectorXd> vec(y, n_);
  L_.transpose().triangularView<Eigen::Upper>().solveInPlace(vec);
}

double DenseSolver::Lower(const QpProblem& p, int c) const {
  return c < n_ ? p.lb(c) : p.lbA(c - n_);
}
double DenseSolver::Upper(const QpProblem& p, int c) const {
  return c < n_ ? p.ub(c) : p.ubA(c - n_);
}

double DenseSolver::Beta(const QpProblem& p, int k) const {
  const int c = act_[k];
  const double bnd = side_[k] > 0 ? Upper(p, c) : Lower(p, c);
  return side_[k] * bnd + N_.col(k).dot(v_);
}

bool DenseSolver::Add(const QpProblem& p, int c, int sigma, bool equality, double dep_tol) {
  const int q = q_;
  double* col = N_.col(q).data();
  if (c < n_) {
    N_.col(q).setZero();
    col[c] = 1.0;
    ForwardSolve(c, col);
  } else {
    N_.col(q) = p.A.row(c - n_).transpose();
    ForwardSolve(0, col);
  }
  if (sigma < 0) N_.col(q) = -N_.col(q);
  const double nn = N_.col(q).squaredNorm();
  auto w = wq_.head(q);
  if (q > 0) {
    w.noalias() = N_.leftCols(q).transpose() * N_.col(q);
    C_.topLeftCorner(q, q).triangularView<Eigen::Lower>().solveInPlace(w);
  }
  const double d2 = nn - w.squaredNorm();
  if (q < n_ && nn > 0.0 && d2 > dep_tol * nn) {
    for (int k = 0; k < q; ++k) C_(q, k) = w(k);
    C_(q, q) = std::sqrt(d2);
    act_[q] = c;
    side_[q] = static_cast<signed char>(sigma);
    eq_[q] = equality ? 1 : 0;
    state_[c] = static_cast<signed char>(sigma);
    lam_(q) = 0.0;
    q_ = q + 1;
    beta_(q) = Beta(p, q);
    return true;
  }
  // Dependent: N p = n_new with p = (N'N)^-1 N' n_new = C'^-1 w.
  auto dep = dep_.head(q);
  dep = w;
  if (q > 0) C_.topLeftCorner(q, q).triangularView<Eigen::Lower>().transpose().solveInPlace(dep);
  return false;
}

void DenseSolver::Remove(int k) {
  const int q = q_;
  state_[act_[k]] = 0;
  for (int j = k; j < q - 1; ++j) {
    act_[j] = act_[j + 1];
    side_[j] = side_[j + 1];
    eq_[j] = eq_[j + 1];
    lam_(j) = lam_(j + 1);
    beta_(j) = beta_(j + 1);
    N_.col(j) = N_.col(j + 1);
  }
  // Delete row and column k of C, then restore C C' = N'N on the trailing block by a rank-one
  // update with the old column below the diagonal (Givens rotations).
  for (int j = 0; j < k; ++j) {
    for (int i = k; i < q - 1; ++i) C_(i, j) = C_(i + 1, j);
  }
  const int t = q - 1 - k;
  for (int i = 0; i < t; ++i) wq_(i) = C_(k + 1 + i, k);
  for (int j = k + 1; j < q; ++j) {
    for (int i = j; i < q; ++i) C_(i - 1, j - 1) = C_(i, j);
  }
  for (int i = 0; i < t; ++i) {
    const int ii = k + i;
    const double cii = C_(ii, ii);
    const double wi = wq_(i);
    const double r = std::hypot(cii, wi);
    const double cs = cii / r, sn = wi / r;
    C_(ii, ii) = r;
    for (int l = i + 1; l < t; ++l) {
      const double a = C_(k + l, ii), b = wq_(l);
      C_(k + l, ii) = cs * a + sn * b;
      wq_(l) = -sn * a + cs * b;
    }
  }
  q_ = q - 1;
}

void DenseSolver::ComputePrimal(const QpProblem& p) {
  const int q = q_;
  if (q > 0) {
    u_.noalias() = N_.leftCols(q) * lam_.head(q);
    x_ = -u_ - v_;
  } else {
    x_ = -v_;
  }
  BackwardSolve(x_.data());
  if (m_ > 0) ax_.noalias() = p.A * x_;
}

// Iterative refinement of the working-set equations: the active rows' residuals, measured in
// x, are pushed back through the Gram factor. Returns true if lambda changed.
bool DenseSolver::Refine(const QpProblem& p) {
  const int q = q_;
  if (q == 0) return false;
  auto e = wq_.head(q);
  double emax = 0.0;
  for (int k = 0; k < q; ++k) {
    const int c = act_[k];
    const double val = c < n_ ? x_(c) : ax_(c - n_);
    const double bnd = side_[k] > 0 ? Upper(p, c) : Lower(p, c);
    e(k) = side_[k] * (val - bnd);
    emax = std::max(emax, std::abs(e(k)));
  }
  if (!(emax > 1e-3 * ptol_)) return false;
  auto Cq = C_.topLeftCorner(q, q);
  Cq.triangularView<Eigen::Lower>().solveInPlace(e);
  Cq.triangularView<Eigen::Lower>().transpose().solveInPlace(e);
  if (!std::isfinite(e.sum())) return false;
  lam_.head(q) += e;
  return true;
}

void DenseSolver::Candidate(int c, int side, double viol, int* count) {
  const int k = *count;
  cand_(k) = viol;
  cand_idx_[k] = side > 0 ? c + 1 : -(c + 1);
  *count = k + 1;
}

// After the most violated constraint `best` entered W, also add the other violated constraints
// whose scaled violation is at least bulk_fraction of the largest, most violated first, as long
// as they are clearly independent of W (one primal solve for many additions). Their
// multipliers start at zero, so the dual stays feasible; the next dual step drops the ones
// that do not belong.
void DenseSolver::AddBulk(const QpProblem& p, int best, double best_v, int ncand) {
  if (settings_.bulk_fraction >= 1.0 || ncand <= 1) return;
  const double thr = settings_.bulk_fraction * best_v;
  int k = 0;
  for (int i = 0; i < ncand; ++i) {
    if (cand_(i) >= thr) {
      cand_(k) = cand_(i);
      cand_idx_[k] = cand_idx_[i];
      ++k;
    }
  }
  for (int i = 0; i < k; ++i) order_[i] = i;
  std::sort(order_.begin(), order_.begin() + k,
            [&](int a, int b) { return cand_(a) > cand_(b); });
  int added = 0;
  for (int i = 0; i < k && q_ < n_ && added < settings_.bulk_max; ++i) {
    const int code = cand_idx_[order_[i]];
    const int c = std::abs(code) - 1;
    if (c == best || state_[c] != 0) continue;
    const int side = code > 0 ? 1 : -1;
    if (Add(p, c, side, Lower(p, c) == Upper(p, c), settings_.bulk_dependency_tol)) ++added;
  }
}

DenseSolver::Inner DenseSolver::RunActiveSet(const QpProblem& p, int max_iter) {
  int refined = 0;
  bool skip_dual = false;  // after a refinement, check the refined lambda directly
  for (;;) {
    const int q = q_;
    if (!skip_dual) {
    // Dual step: minimizer of the dual on W, then a line search that keeps lambda >= 0.
    auto ls = lam_star_.head(q);
    if (q > 0) {
      ls = -beta_.head(q);
      auto Cq = C_.topLeftCorner(q, q);
      Cq.triangularView<Eigen::Lower>().solveInPlace(ls);
      Cq.triangularView<Eigen::Lower>().transpose().solveInPlace(ls);
      if (!std::isfinite(ls.sum())) return Inner::kNumerical;
    }
    double lam_scale = 1.0;
    for (int k = 0; k < q; ++k) lam_scale = std::max(lam_scale, std::abs(ls(k)));
    const double neg_tol = 1e-13 * lam_scale;
    int block = -1;
    double alpha = 1.0;
    for (int k = 0; k < q; ++k) {
      if (eq_[k] || ls(k) >= -neg_tol) continue;
      const double denom = lam_(k) - ls(k);
      const double a = denom > 0.0 ? std::max(0.0, lam_(k)) / denom : 0.0;
      if (a < alpha || block < 0) {
        alpha = a;
        block = k;
      }
    }
    if (block >= 0) {
      // the limit is checked where an iteration starts, so K iterations fit a limit of K
      if (iterations_ >= max_iter) return Inner::kMaxIter;
      ++iterations_;
      lam_.head(q) += alpha * (ls - lam_.head(q));
      Remove(block);
      continue;
    }
    lam_.head(q) = ls;
    }
    skip_dual = false;

    // Primal: x for this lambda, then the most violated constraint (scaled by its norm).
    ComputePrimal(p);
    int best = -1, best_side = 0, ncand = 0;
    double best_v = 0.0;
    const double tol = ptol_;
    for (int i = 0; i < n_; ++i) {
      if (state_[i] != 0) continue;
      const double xi = x_(i);
      const double lo = p.lb(i), hi = p.ub(i);
      if (lo > -kInf && lo - xi > tol) {
        Candidate(i, -1, lo - xi, &ncand);
        if (lo - xi > best_v) { best_v = lo - xi; best = i; best_side = -1; }
      }
      if (hi < kInf && xi - hi > tol) {
        Candidate(i, 1, xi - hi, &ncand);
        if (xi - hi > best_v) { best_v = xi - hi; best = i; best_side = 1; }
      }
    }
    for (int j = 0; j < m_; ++j) {
      const int c = n_ + j;
      if (state_[c] != 0) continue;
      const double aj = ax_(j);
      const double lo = p.lbA(j), hi = p.ubA(j);
      const double s = row_norm_(j);
      if (lo > -kInf && lo - aj > tol) {
        Candidate(c, -1, (lo - aj) * s, &ncand);
        if ((lo - aj) * s > best_v) { best_v = (lo - aj) * s; best = c; best_side = -1; }
      }
      if (hi < kInf && aj - hi > tol) {
        Candidate(c, 1, (aj - hi) * s, &ncand);
        if ((aj - hi) * s > best_v) { best_v = (aj - hi) * s; best = c; best_side = 1; }
      }
    }
    if (best < 0) {
      if (refined >= 3 || !Refine(p)) return Inner::kOptimal;
      ++refined;
      skip_dual = true;
      continue;
    }
    if (iterations_ >= max_iter) return Inner::kMaxIter;
    ++iterations_;
    const bool equality = Lower(p, best) == Upper(p, best);
    if (Add(p, best, best_side, equality, settings_.dependency_tol)) {
      AddBulk(p, best, best_v, ncand);
      continue;
    }

    // Dependent violated row: move lambda along the dual ray (-p, +1) until an inequality in W
    // reaches zero; without one the dual is unbounded, i.e. the QP is infeasible.
    double pmax = 0.0;
    for (int k = 0; k < q; ++k) pmax = std::max(pmax, std::abs(dep_(k)));
    const double ptol = 1e-12 * std::max(1.0, pmax);
    int blk = -1;
    double tstep = std::numeric_limits<double>::infinity();
    for (int k = 0; k < q; ++k) {
      if (eq_[k] || dep_(k) <= ptol) continue;
      const double r = std::max(0.0, lam_(k)) / dep_(k);
      if (r < tstep) {
        tstep = r;
        blk = k;
      }
    }
    if (blk < 0) {
      if (refined >= 3 || !Refine(p)) return Inner::kInfeasible;
      ++refined;
      skip_dual = true;
      continue;
    }
    lam_.head(q) -= tstep * dep_.head(q);
    lam_(blk) = 0.0;
    Remove(blk);
    if (Add(p, best, best_side, equality, settings_.dependency_tol)) lam_(q_ - 1) = tstep;
  }
}

bool DenseSolver::UnboundedDirection(const QpProblem& p, const VectorXd& d) {
  const double dn = d.lpNorm<Eigen::Infinity>();
  if (!(dn > 0.0) || !std::isfinite(dn)) return false;
  wn_ = d / dn;
  double hscale = 1.0;
  for (int i = 0; i < n_; ++i) hscale = std::max(hscale, std::abs(p.H(i, i)));
  wn2_.noalias() = p.H * wn_;
  if (wn2_.lpNorm<Eigen::Infinity>() > 1e-7 * hscale) return false;
  const double gnorm = std::max(1.0, p.g.lpNorm<Eigen::Infinity>());
  if (!(p.g.dot(wn_) < -1e-7 * gnorm)) return false;
  for (int i = 0; i < n_; ++i) {
    if (wn_(i) > 1e-9 && p.ub(i) < kInf) return false;
    if (wn_(i) < -1e-9 && p.lb(i) > -kInf) return false;
  }
  for (int j = 0; j < m_; ++j) {
    const double ad = p.A.row(j).dot(wn_);
    const double s = 1e-9 / std::max(row_norm_(j), 1e-300);
    if (ad > s && p.ubA(j) < kInf) return false;
    if (ad < -s && p.lbA(j) > -kInf) return false;
  }
  return true;
}

void DenseSolver::FillSolution(const QpProblem& p, QpSolution* s) const {
  s->y_bound.setZero();
  s->y_constraint.setZero();
  if (!x_.allFinite()) {
    s->x.setZero();
    return;
  }
  s->x = x_;
  for (int k = 0; k < q_; ++k) {
    const double l = eq_[k] ? lam_(k) : std::max(0.0, lam_(k));
    const double y = side_[k] * l;
    if (!std::isfinite(y)) continue;
    const int c = act_[k];
    if (c < n_) s->y_bound(c) = y;
    else s->y_constraint(c - n_) = y;
  }
}

// Same measures as ComputeKkt() in qp_types.cc, on preallocated vectors.
KktResiduals DenseSolver::Residuals(const QpProblem& p, const QpSolution& s) {
  const int n = n_, m = m_;
  hx_.noalias() = p.H * s.x;
  if (m > 0) {
    ax_.noalias() = p.A * s.x;
    aty_.noalias() = p.A.transpose() * s.y_constraint;
  } else {
    aty_.setZero();
  }
  res_ = hx_ + p.g + s.y_bound + aty_;
  double viol = 0.0, compl_ = 0.0, sign_err = 0.0, bound_scale = 1.0;
  auto acc = [&](double v, double lo, double hi, double y) {
    if (IsFinite(lo)) {
      viol = std::max(viol, lo - v);
      bound_scale = std::max(bound_scale, std::abs(lo));
    }
    if (IsFinite(hi)) {
      viol = std::max(viol, v - hi);
      bound_scale = std::max(bound_scale, std::abs(hi));
    }
    if (y < 0) {
      if (!IsFinite(lo)) sign_err = std::max(sign_err, -y);
      else compl_ = std::max(compl_, -y * std::abs(v - lo));
    } else if (y > 0) {
      if (!IsFinite(hi)) sign_err = std::max(sign_err, y);
      else compl_ = std::max(compl_, y * std::abs(hi - v));
    }
  };
  for (int i = 0; i < n; ++i) acc(s.x(i), p.lb(i), p.ub(i), s.y_bound(i));
  for (int j = 0; j < m; ++j) acc(ax_(j), p.lbA(j), p.ubA(j), s.y_constraint(j));
  const double ax_scale = m > 0 ? ax_.lpNorm<Eigen::Infinity>() : 0.0;
  const double x_scale = n > 0 ? s.x.lpNorm<Eigen::Infinity>() : 0.0;
  const double primal_scale = std::max({bound_scale, ax_scale, x_scale});
  double dual_scale = 1.0;
  if (n > 0) {
    dual_scale = std::max({1.0, hx_.lpNorm<Eigen::Infinity>(), p.g.lpNorm<Eigen::Infinity>(),
                           aty_.lpNorm<Eigen::Infinity>(), s.y_bound.lpNorm<Eigen::Infinity>()});
  }
  KktResiduals k;
  k.primal = viol / primal_scale;
  k.dual = std::max(n > 0 ? res_.lpNorm<Eigen::Infinity>() : 0.0, sign_err) / dual_scale;
  k.complementarity = compl_ / (primal_scale * dual_scale);
  return k;
}

// d = argmin 1/2 d'(H + eps I) d + c'd subject to the working-set rows (as equalities) being
// zero on d: the proximal step for gradient c, i.e. -P c with P = Z (Z'(H + eps I) Z)^-1 Z'.
// Returns c'P c = ||L' d||^2 (computed in u-space, so never negative).
double DenseSolver::ApplyPrecond(const VectorXd& c, VectorXd* d) {
  cg_vh_ = c;
  ForwardSolve(0, cg_vh_.data());
  const int q = q_;
  if (q > 0) {
    auto w = cg_w_.head(q);
    w.noalias() = N_.leftCols(q).transpose() * cg_vh_;
    auto Cq = C_.topLeftCorner(q, q);
    Cq.triangularView<Eigen::Lower>().solveInPlace(w);
    Cq.triangularView<Eigen::Lower>().transpose().solveInPlace(w);
    d->noalias() = N_.leftCols(q) * w;
    *d -= cg_vh_;
  } else {
    *d = -cg_vh_;
  }
  const double cpc = d->squaredNorm();
  BackwardSolve(d->data());
  return cpc;
}

// Finite termination for semidefinite H. The proximal steps on a fixed working set are a
// Richardson iteration for the equality-constrained QP of W with the original H, preconditioned
// by (Z'(H + eps I) Z)^-1; it converges only linearly when H is nearly singular on the null
// space of W. Here the same preconditioner drives conjugate gradients instead, from x_ (which
// satisfies W) with the original H, stopping at the first inactive constraint the step would
// cross (primal ratio test) or when the proximal step is below the dual tolerance. The result
// is the next proximal center xk_; the inner solve from there checks multipliers and
// feasibility and changes W if needed, so the outcome is verified by the usual criteria.
void DenseSolver::Accelerate(const QpProblem& p, double gscale, double hscale) {
  const int n = n_, m = m_;
  constexpr double kBig = std::numeric_limits<double>::infinity();
  xk_ = x_;
  if (m > 0) cg_ax_ = ax_;
  cg_g_.noalias() = p.H * xk_;
  cg_g_ += p.g;
  double rz = ApplyPrecond(cg_g_, &cg_z_);
  if (!(rz > 0.0) || !std::isfinite(rz)) return;
  cg_p_ = cg_z_;
  const double stop = 0.01 * options_.dual_tolerance * gscale / eps_;
  // The plain proximal step (center x_) would leave a step of ||z0||; keep the iterate whose
  // step is smallest (CG may wander along directions of tiny curvature without gaining).
  double best_z = cg_z_.lpNorm<Eigen::Infinity>();
  cg_best_ = x_;
  int stalled = 0;
  for (int it = 0; it < settings_.max_cg_iterations; ++it) {
    if (cg_z_.lpNorm<Eigen::Infinity>() <= stop) break;
    cg_hp_.noalias() = p.H * cg_p_;
    const double php = cg_p_.dot(cg_hp_);
    const double alpha = php > 1e-13 * hscale * cg_p_.squaredNorm() ? rz / php : kBig;
    double tau = kBig;
    int block = -1, block_side = 0;
    auto ratio = [&](int c, double d, double val, double lo, double hi) {
      if (d > 0.0 && hi < kInf) {
        const double t = (hi + ptol_ - val) / d;
        if (t < tau) { tau = t; block = c; block_side = 1; }
      } else if (d < 0.0 && lo > -kInf) {
        const double t = (lo - ptol_ - val) / d;
        if (t < tau) { tau = t; block = c; block_side = -1; }
      }
    };
    for (int i = 0; i < n; ++i) {
      if (state_[i] == 0) ratio(i, cg_p_(i), xk_(i), p.lb(i), p.ub(i));
    }
    if (m > 0) cg_ap_.noalias() = p.A * cg_p_;
    for (int j = 0; j < m; ++j) {
      if (state_[n + j] == 0) ratio(n + j, cg_ap_(j), cg_ax_(j), p.lbA(j), p.ubA(j));
    }
    tau = std::max(0.0, tau);
    if (tau < alpha) {
      // Stop at the first inactive constraint on the way: the inner solve from there decides.
      if (block >= 0 && tau > 0.0) {
        xk_ += tau * cg_p_;
        cg_g_ += tau * cg_hp_;
        ApplyPrecond(cg_g_, &cg_z_);
        const double zn = cg_z_.lpNorm<Eigen::Infinity>();
        if (zn < best_z) cg_best_ = xk_;
      }
      break;
    }
    xk_ += alpha * cg_p_;
    if (m > 0) cg_ax_ += alpha * cg_ap_;
    cg_g_ += alpha * cg_hp_;
    const double rz_new = ApplyPrecond(cg_g_, &cg_z_);
    const double zn = cg_z_.lpNorm<Eigen::Infinity>();
    if (zn < best_z) {
      best_z = zn;
      cg_best_ = xk_;
      stalled = 0;
    } else if (++stalled >= settings_.cg_stall) {
      break;
    }
    if (!(rz_new > 0.0) || !std::isfinite(rz_new)) break;
    cg_p_ = cg_z_ + (rz_new / rz) * cg_p_;
    rz = rz_new;
  }
  xk_ = cg_best_;
  if (!xk_.allFinite()) xk_ = x_;
}

void DenseSolver::SetWarmStart(const QpSolution& guess) {
  HECTOR_DEMAND(setup_);
  HECTOR_DEMAND(guess.x.size() == n_ && guess.y_bound.size() == n_ &&
                guess.y_constraint.size() == m_);
  // the working set: every bound and row whose multiplier is nonzero, on the side of its sign
  // (an interior-point multiplier of an inactive side is tiny, not zero: below this fraction
  // of the largest it counts as zero); Solve() skips dependent ones and drops wrong ones
  double ymax = 1.0;
  for (int i = 0; i < n_; ++i) {
    if (std::isfinite(guess.y_bound(i))) ymax = std::max(ymax, std::abs(guess.y_bound(i)));
  }
  for (int j = 0; j < m_; ++j) {
    if (std::isfinite(guess.y_constraint(j))) {
      ymax = std::max(ymax, std::abs(guess.y_constraint(j)));
    }
  }
  const double threshold = kWarmMultiplierFraction * ymax;
  const int capacity = static_cast<int>(warm_act_.size());
  warm_count_ = 0;
  for (int c = 0; c < n_ + m_ && warm_count_ < capacity; ++c) {
    const double y = c < n_ ? guess.y_bound(c) : guess.y_constraint(c - n_);
    if (!std::isfinite(y) || !(std::abs(y) > threshold)) continue;
    warm_act_[warm_count_] = c;
    warm_side_[warm_count_] = y > 0.0 ? 1 : -1;
    ++warm_count_;
  }
  // the proximal center of a semidefinite H
  has_warm_x_ = guess.x.allFinite();
  if (has_warm_x_) warm_x_ = guess.x;
}

QpStatus DenseSolver::Solve(const QpProblem& p, bool warm_start, QpSolution* solution) {
  const auto t0 = std::chrono::steady_clock::now();
  SolveInfo& info = solution->info;
  info = SolveInfo{};
  auto finish = [&](QpStatus st) {
    info.status = st;
    info.solver = name();
    info.iterations = iterations_;
    if (st != QpStatus::kSolved) {
      // the warm-start protocol (qp_types.h): a failed solve leaves no warm-start point
      warm_count_ = 0;
      has_warm_x_ = false;
    }
    info.solve_time_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return st;
  };
  iterations_ = 0;
  if (!setup_ || p.dims() != QpDims{n_, m_} || solution->x.size() != n_ ||
      solution->y_bound.size() != n_ || solution->y_constraint.size() != m_) {
    return finish(QpStatus::kNotSetUp);
  }
  const int n = n_, m = m_;
  // Reset the working set.
  for (int k = 0; k < q_; ++k) state_[act_[k]] = 0;
  q_ = 0;
  eps_ = 0.0;
  auto fail = [&](QpStatus st) {
    solution->x.setZero();
    solution->y_bound.setZero();
    solution->y_constraint.setZero();
    info.objective = p.objective_constant;
    return finish(st);
  };
  if (!AllFiniteEntries(p.H.data(), p.H.size()) || !p.g.allFinite() ||
      !AllFiniteEntries(p.A.data(), p.A.size()) || p.lb.hasNaN() ||
      p.ub.hasNaN() || p.lbA.hasNaN() || p.ubA.hasNaN()) {
    return fail(QpStatus::kNumericalError);
  }

  // Scales and trivially inconsistent bounds.
  double bscale = 1.0;
  for (int c = 0; c < n + m; ++c) {
    const double lo = Lower(p, c), hi = Upper(p, c);
    if (lo > -kInf) bscale = std::max(bscale, std::abs(lo));
    if (hi < kInf) bscale = std::max(bscale, std::abs(hi));
  }
  ptol_ = 0.5 * options_.primal_tolerance * bscale;
  for (int c = 0; c < n + m; ++c) {
    const double lo = Lower(p, c), hi = Upper(p, c);
    if (lo > -kInf && hi < kInf && lo - hi > ptol_) return fail(QpStatus::kPrimalInfeasible);
  }
  for (int j = 0; j < m; ++j) {
    const double r = p.A.row(j).norm();
    row_norm_(j) = r > 0.0 ? 1.0 / r : 1.0;  // stored inverted: scales violations
  }
  double hscale = 1.0;
  for (int i = 0; i < n; ++i) hscale = std::max(hscale, std::abs(p.H(i, i)));

  if (!Factorize(p.H, 0.0, settings_.pd_threshold * hscale)) {
    eps_ = settings_.prox_eps * hscale;
    if (!Factorize(p.H, eps_, 0.5 * eps_)) {
      eps_ = 0.0;
      return fail(QpStatus::kNonConvex);
    }
  }
  const int max_iter =
      options_.max_iterations > 0 ? options_.max_iterations : std::max(1000, 10 * (n + m));

  // Proximal center (only used for semidefinite H).
  const bool warm = warm_start;
  if (eps_ > 0.0 && warm && has_warm_x_) xk_ = warm_x_;
  else xk_.setZero();
  gk_ = p.g;
  if (eps_ > 0.0) gk_ -= eps_ * xk_;
  v_ = gk_;
  ForwardSolve(0, v_.data());

  if (warm && warm_count_ > 0) {
    for (int k = 0; k < warm_count_; ++k) {
      const int c = warm_act_[k];
      const int s = warm_side_[k];
      const double lo = Lower(p, c), hi = Upper(p, c);
      if ((s > 0 && !(hi < kInf)) || (s < 0 && !(lo > -kInf))) continue;
      Add(p, c, s, lo == hi, settings_.dependency_tol);  // dependent rows are skipped
    }
  }

  const double gscale = std::max(1.0, p.g.lpNorm<Eigen::Infinity>());
  Inner result = Inner::kOptimal;
  bool unbounded = false, prox_limit = false;
  for (int outer = 0;; ++outer) {
    result = RunActiveSet(p, max_iter);
    if (result != Inner::kOptimal || eps_ == 0.0) break;
    dx_ = x_ - xk_;
    const double step = dx_.lpNorm<Eigen::Infinity>();
    if (eps_ * step <= 0.1 * options_.dual_tolerance * gscale) break;
    // The honest criterion: the residuals of the original problem (O(n^2 + m n)).
    FillSolution(p, solution);
    const KktResiduals kr = Residuals(p, *solution);
    if (kr.primal <= 0.5 * options_.primal_tolerance && kr.dual <= 0.5 * options_.dual_tolerance &&
        kr.complementarity <= 0.5 * options_.complementarity_tolerance) {
      break;
    }
    if (outer >= 2 && UnboundedDirection(p, dx_)) {
      unbounded = true;
      break;
    }
    if (outer + 1 >= settings_.max_prox_iterations) {
      prox_limit = true;
      break;
    }
    if (settings_.max_cg_iterations > 0) Accelerate(p, gscale, hscale);
    else xk_ = x_;
    gk_ = p.g - eps_ * xk_;
    v_ = gk_;
    ForwardSolve(0, v_.data());
    for (int k = 0; k < q_; ++k) beta_(k) = Beta(p, k);
  }

  FillSolution(p, solution);
  const KktResiduals r = Residuals(p, *solution);  // leaves H x in hx_
  info.objective = 0.5 * solution->x.dot(hx_) + p.g.dot(solution->x) + p.objective_constant;
  info.primal_residual = r.primal;
  info.dual_residual = r.dual;
  info.complementarity = r.complementarity;

  QpStatus st = QpStatus::kNumericalError;
  if (unbounded) st = QpStatus::kDualInfeasible;
  else if (prox_limit) st = QpStatus::kMaxIterations;
  else if (result == Inner::kInfeasible) st = QpStatus::kPrimalInfeasible;
  else if (result == Inner::kMaxIter) st = QpStatus::kMaxIterations;
  else if (result == Inner::kOptimal && x_.allFinite() &&
           r.primal <= options_.primal_tolerance && r.dual <= options_.dual_tolerance &&
           r.complementarity <= options_.complementarity_tolerance) {
    st = QpStatus::kSolved;
  }
  if (st == QpStatus::kSolved) {
    warm_count_ = q_;
    for (int k = 0; k < q_; ++k) {
      warm_act_[k] = act_[k];
      warm_side_[k] = side_[k];
    }
    warm_x_ = x_;
    has_warm_x_ = true;
  }
  return finish(st);
}

}  // namespace hector::qp

// Dense dual active-set QP solver for the condensed MPC (SPEC section 6), name "dense".
//
// Algorithm and why. The condensed HECTOR QP is small and dense (n = 50..500, m = 2n) with a
// positive definite Hessian, and the MPC re-solves it every tick with a new H and A but an
// active set that changes little. A dual active-set method (Goldfarb-Idnani 1983, in the form
// of DAQP, Arnstrom, Bemporad and Axehill 2022) fits this best:
//   - it starts from the unconstrained minimum and adds the violated constraints one by one,
//     so a cold start costs about one iteration per active constraint and needs no feasible
//     starting point (no phase 1);
//   - a warm start only needs the previous active set: it is re-factorized with the new H and
//     A (rows that became dependent are skipped, wrong-signed multipliers are dropped by the
//     first dual steps), which is what makes H and A changing every tick cheap;
//   - an iteration costs O(n^2 + m n) (one forward solve for the new normal, one backward
//     solve for x, one product A x) plus O(q^2) for the factor update, q = active rows.
// With H = L L' and u = L' x + L^-1 g the QP becomes  min 1/2 ||u||^2  s.t. bounds on
// (L^-1 a_i)' u, a minimum-norm problem. For the working set W (normals N, signed so that every
// active row reads n_k' u <= beta_k) the dual solution is  (N'N) lambda = -beta,  u = -N lambda.
// N'N is kept as a Cholesky factor C C' that is updated when a row is added (one forward
// solve) and removed (a rank-one update of the trailing block), never refactorized. A row whose
// normal is (numerically) in the span of N is never added: its representation N p = n_j gives
// the dual ray; if no inequality in W can absorb it (p_k <= 0 for all of them) the dual is
// unbounded and the QP is reported primal infeasible, otherwise the blocking row leaves W first.
// Equalities (lb == ub) stay in W once added, and their multipliers are free. Simple bounds are
// rows e_i whose normal L^-1 e_i starts at i (a forward solve of the trailing block only).
// Infinite bounds (|b| >= kInf) are never checked; a violation below the primal tolerance is not
// a violation, so an all-zero row "0 <= -1e-17" is feasible.
//
// Positive semidefinite H: when the Cholesky factorization of H has a pivot below
// pd_threshold * max(1, max H_ii), an outer proximal-point loop solves
//   x_{k+1} = argmin f(x) + eps/2 ||x - x_k||^2
// with one factorization of H + eps I; successive inner solves only change g, so the working
// set and its factor carry over and each outer step is a few iterations. On a fixed working set
// these steps are a Richardson iteration, preconditioned by (Z'(H + eps I) Z)^-1, for the
// equality-constrained QP of W with the original H, which converges only linearly when H is
// nearly singular there. So after each inner solve, conjugate gradients with that
// preconditioner and the original H run from x on W (Accelerate()): each step costs two
// triangular solves, H p and A p; a primal ratio test stops it at the first inactive constraint
// it would cross, and the iterate with the smallest proximal step becomes the next center (CG
// may wander along directions of tiny curvature without gaining). The inner solve from that
// center then checks multiplier signs and feasibility as usual and changes W if needed; this
// gives the finite termination a plain proximal loop lacks. The loop stops when
// eps ||x_{k+1} - x_k|| is below the dual tolerance (that term is the dual residual). If the
// step d = x_{k+1} - x_k keeps satisfying H d ~ 0, g'd < 0 and A d feasible for the infinite
// sides only, that is a certificate of unboundedness: kDualInfeasible. If H + eps I is not
// positive definite either, H has a negative eigenvalue: kNonConvex.
//
// A solve reports kSolved only if the scaled residuals of qp_types.h ComputeKkt() (computed here
// without allocation) meet the tolerances; otherwise kNumericalError with the best iterate.
// Bulk additions: after one primal solve, the most violated constraint enters W and with it
// every other violated constraint whose scaled violation is at least bulk_fraction of the
// largest, most violated first, as long as it is clearly independent of W (squared sine above
// bulk_dependency_tol). Their multipliers start at zero, so the dual stays feasible and the next
// dual steps drop the ones that do not belong. A cold start on problems with hundreds of active
// constraints then needs far fewer primal solves (O(mn) each).
//
// iterations counts working-set changes over all proximal steps: every removal, and every
// round of additions after one primal solve (one constraint or a bulk); the limit is
// options.max_iterations, or max(1000, 10 (n + m)) when it is 0.
//
// Memory: Setup() allocates everything (O(n^2 + m)); Solve() never touches the heap.
#pragma once

#include <Eigen/Core>
#include <string_view>
#include <vector>

#include "hector/qp/qp_types.h"

namespace hector::qp {

/// Tuning of DenseSolver that QpOptions does not cover.
struct DenseSolverSettings {
  double pd_threshold = 1e-10;     // Cholesky pivot (relative) below which H counts as singular
  double prox_eps = 1e-4;          // proximal weight relative to max(1, max H_ii)
  double dependency_tol = 1e-11;   // squared sine below which a new normal is dependent
  int max_prox_iterations = 5000;  // outer proximal-point steps
  double bulk_fraction = 0.3;      // add every violated row within this fraction of the worst
  int bulk_max = 1 << 30;          // at most this many extra additions per primal solve
  double bulk_dependency_tol = 1e-4;  // squared sine a bulk addition needs (well conditioned)
  int max_cg_iterations = 100;     // conjugate-gradient steps per proximal step (0: off)
  int cg_stall = 5;                // stop CG after this many steps without a smaller step
};

/// Dense dual active-set solver (file comment); name() is "dense".
class DenseSolver : public Solver {
 public:
  DenseSolver() = default;
  explicit DenseSolver(const DenseSolverSettings& settings) : settings_(settings) {}

  std::string_view name() const override { return "dense"; }
  /// Allocates for dims (O(n^2 + m)); clears the warm-start point.
  void Setup(const QpDims& dims, const QpOptions& options) override;
  /// Solves p; warm (qp::Solver protocol) from the warm-start point's working set, re-factorized
  /// with this p's H and A, and its x as the first proximal center.
  QpStatus Solve(const QpProblem& p, bool warm_start, QpSolution* solution) override;
  /// Warm-start point from a primal-dual guess: the working set is every bound and row whose
  /// multiplier is nonzero (above 1e-9 of the largest), on the side of its sign; x is the
  /// proximal center.
  void SetWarmStart(const QpSolution& guess) override;
  /// Clears the warm-start point.
  void Reset() override { warm_count_ = 0; has_warm_x_ = false; }

  /// Size of the working set at the end of the last solve (for tests and benchmarks).
  int active_set_size() const { return q_; }
  /// True when the last solve used the proximal-point loop (H only semidefinite).
  bool used_proximal() const { return eps_ > 0.0; }

 private:
  enum class Inner { kOptimal, kInfeasible, kMaxIter, kNumerical };

  bool Factorize(const Eigen::MatrixXd& H, double shift, double min_pivot);
  void ForwardSolve(int start, double* y) const;   // y <- L^-1 y, y zero before start
  void BackwardSolve(double* y) const;             // y <- L'^-1 y
  double Lower(const QpProblem& p, int c) const;
  double Upper(const QpProblem& p, int c) const;
  // Adds constraint c on side sigma to W. Returns false (and fills dep_) if its normal is
  // dependent on W; W is unchanged then.
  bool Add(const QpProblem& p, int c, int sigma, bool equality, double dep_tol);
  void Candidate(int c, int side, double viol, int* count);
  void AddBulk(const QpProblem& p, int best, double best_v, int ncand);
  void Remove(int k);
  double Beta(const QpProblem& p, int k) const;
  void ComputePrimal(const QpProblem& p);
  bool Refine(const QpProblem& p);
  Inner RunActiveSet(const QpProblem& p, int max_iter);
  bool UnboundedDirection(const QpProblem& p, const Eigen::VectorXd& d);
  void FillSolution(const QpProblem& p, QpSolution* s) const;
  KktResiduals Residuals(const QpProblem& p, const QpSolution& s);
  double ApplyPrecond(const Eigen::VectorXd& c, Eigen::VectorXd* d);
  void Accelerate(const QpProblem& p, double gscale, double hscale);

  DenseSolverSettings settings_;
  QpOptions options_;
  int n_ = 0, m_ = 0;
  bool setup_ = false;

  Eigen::MatrixXd L_;        // n x n Cholesky factor of H (+ eps I), lower
  Eigen::MatrixXd N_;        // n x (n+1): signed active normals L^-1 a in u-space
  Eigen::MatrixXd C_;        // (n+1) x (n+1): lower Cholesky factor of N'N
  Eigen::VectorXd v_;        // L^-1 g_k
  Eigen::VectorXd u_, x_, ax_, gk_, xk_, dx_, row_norm_;
  Eigen::VectorXd lam_, lam_star_, beta_, dep_, wq_, wn_, wn2_;
  Eigen::VectorXd hx_, aty_, res_;
  Eigen::VectorXd cg_g_, cg_z_, cg_p_, cg_hp_, cg_vh_, cg_ax_, cg_ap_, cg_w_, cg_best_;
  Eigen::VectorXd cand_;            // scaled violations of the last scan
  std::vector<int> cand_idx_;       // +-(c + 1): constraint and side of cand_
  std::vector<int> order_;
  std::vector<int> act_;            // constraint index (bounds 0..n-1, rows n..n+m-1)
  std::vector<signed char> side_;   // +1 upper side, -1 lower side
  std::vector<char> eq_;            // equality: never removed, free multiplier
  std::vector<signed char> state_;  // per constraint: 0 not in W, else side
  int q_ = 0;
  double eps_ = 0.0;
  double ptol_ = 0.0;        // absolute violation tolerance of the current solve
  int iterations_ = 0;

  std::vector<int> warm_act_;
  std::vector<signed char> warm_side_;
  int warm_count_ = 0;
  Eigen::VectorXd warm_x_;
  bool has_warm_x_ = false;
};

}  // namespace hector::qp

// Structure-exploiting primal-dual interior-point solver for the stage-wise OCP QP (SPEC
// section 6, HPIPM-style; Frison & Diehl 2020 is the reference the method follows, the code is
// our own).
//
// Method: Mehrotra predictor-corrector interior point on the OCP form of ocp_qp.h. Every
// inequality side with a finite bound gets a slack s >= 0 and a multiplier lam >= 0:
//   v - lb - s_l = 0,  ub - v - s_u = 0,  v = x, u (boxes) or C x + D u (general rows).
// Equality rows (lb == ub) get a free multiplier y and the regularized Newton row
// a' dz - dy / sigma_eq = -(a' z - lb) (sigma_eq = 1e6 x Hessian scale; the fixed point is
// exact, two tight slacks would make their multipliers cancel and stall the dual residual);
// infinite sides are masked out. The start is Mehrotra's: a full affine step from s = lam = 1,
// then shifted slacks and multipliers. Each Newton system is the KKT system of an equality-
// constrained LQ problem whose stage Hessians are [R S; S' Q] + G' Sigma G (+ a tiny proximal
// term), solved by a classic backward Riccati recursion: per stage the (nu + nx) block
// M = [R S; S' Q] + G' Sigma G + [B A]' P_{k+1} [B A] is Cholesky-factorized in its nu input
// columns only, and the Schur complement left in the trailing block is the next cost-to-go
// Hessian P_k (no nx x nx factorization except at stage 0 when nx[0] > 0). [B A], G = [D C]
// and the stage Hessian are compressed (exact zeros dropped) once per solve, so the products
// follow the data's sparsity (an MPC's A = I + dt Ac, most of B and D zero); everything runs
// in hand-written loops on memory sized at setup. The stage step of the factorization
// (FactorizeStage) and of the Newton sweeps (BackwardStage / ForwardStage) live in
// riccati_kernels.h as templates on the stage sizes: the solver compiles them for runtime
// sizes, and a caller with known stage shapes compiles them for those (StageKernels below, the
// MPC's in mpc/sparse_qp.cc) and passes them to the constructor, so that their short loops,
// triangular solves and Cholesky panel updates get compile-time trip counts. The per-side
// work (barrier weights Sigma, the right-hand side rho, slack / multiplier steps and the
// fraction-to-the-boundary step, the residuals and the iterate update) runs over compact
// lists of the finite sides, built once per solve (the MPC's stages have 42 row slots but
// about 24 finite sides); sums over them keep the row order, so the iterates are those of
// the plain row-by-row loops. Cost per iteration is
// linear in N. Predictor and corrector reuse the factorization (two cheap vector sweeps).
//
// Multiplier conventions of OcpSolution (same as QpSolution):
//   y > 0 at an upper bound, y < 0 at a lower bound, and the Lagrangian is
//   f + sum_k pi_k' (A_k x_k + B_k u_k + b_k - x_{k+1}) + sum y' (constraint rows),
//   so stationarity in x_k reads Q x + S' u + q + A_k' pi_k - pi_{k-1} + y_x + C' y_g = 0.
// In the equivalent sparse dense QP (dynamics as equality rows A x_k + B u_k - x_{k+1} = -b_k),
// pi_k is exactly that row's multiplier in the QpSolution convention.
//
// Statuses: kSolved only when the scaled residuals (ComputeKkt scaling applied to the sparse
// QP) meet QpOptions and, stricter (ComputeKkt's complementarity scaling is loose with large
// bounds), the relative duality gap |f_primal - f_dual| / max(1, |f|) <= 10 x the
// complementarity tolerance and every side's lam_i dist_i / (max(1, lam_i) max(1, |bound_i|))
// <= max(10 x tolerance, 1e-7); near convergence, when the dual or complementarity tolerance
// is below 1e-7, each Newton step gets one step of iterative refinement (the conditioning near
// mu = 0 otherwise limits the dual residual; looser tolerances, like the MPC's 1e-5, take the
// same iterations without it);
// kNumericalError when the iteration stalls short of those tolerances (no better merit for 10
// iterations at mu below the tolerance, or for 50 iterations) or the steps break down;
// infeasibility certificates are only accepted while the iterate is not primal (resp. dual)
// feasible; kNonConvex when a stage Hessian [R S; S' Q] has negative curvature
// (checked by a regularized Cholesky before iterating); kPrimalInfeasible / kDualInfeasible from
// Farkas-type certificates built from diverging dual / primal directions (heuristic, checked
// when iterations stall or steps blow up); kMaxIterations otherwise. Output never holds NaN.
//
// Warm start (the protocol of qp::Solver, qp_types.h, for Solve() and SolveOcp() alike; the
// dense Solve() runs the single-stage OCP): interior points warm-start poorly, so a warm solve
// that does not reach kSolved is repeated cold. From the warm-start point (the last solved
// call's iterate, or an external point given by SetOcpWarmStart() / SetWarmStart())
// the previous primal iterate (z, pi, equality multipliers) is the starting point, the slacks
// are the new distances to the bounds and the multipliers the previous ones, both floored at
// 1e-2 and scaled up together until lam s >= 0.1 (keeping the previous active set's
// multiplier estimates), skipping Mehrotra's start. It helps when the problem barely changed
// (MPC h = 50 pushed sequences: ~25 % fewer iterations than re-centring at lam s = 1, and
// 2x fewer than cold starts); after a larger change (a stage's contact switch) it can cost
// iterations, so time-critical callers should measure both.
//
// Memory: the constructor copies the stage kernels; SetupOcp()/Setup() allocate every buffer;
// SolveOcp()/Solve() never touch the heap for OCP stage sizes (for very large dense single-stage problems Eigen's GEMM may need blocking
// buffers above its stack limit).
#pragma once

#include <Eigen/Core>
#include <span>
#include <string_view>
#include <vector>

#include "hector/qp/ocp_qp.h"
#include "hector/qp/qp_types.h"

namespace hector::qp {

/// Riccati-based interior-point QP solver; name() is "riccati".
class RiccatiSolver : public OcpSolver {
 public:
  class StageKernels;

  /// A solver with the generic (runtime-size) stage kernels only.
  RiccatiSolver() = default;
  /// A solver that runs fixed_stages (kernels compiled for given stage shapes,
  /// riccati_kernels.h) on every stage of a listed shape (the first that fits; a size of -1
  /// fits any), the generic kernels elsewhere.
  explicit RiccatiSolver(std::span<const StageKernels> fixed_stages);
  RiccatiSolver(const RiccatiSolver&) = delete;
  RiccatiSolver& operator=(const RiccatiSolver&) = delete;

  std::string_view name() const override { return "riccati"; }

  /// Dense QP as a single stage (N = 0, nx = 0, nu = n, ng = m). Allocates everything.
  void Setup(const QpDims& dims, const QpOptions& options) override;
  /// Solves the dense QP p through the OCP path (O(n^3) per iteration), warm or cold (qp::Solver
  /// protocol).
  QpStatus Solve(const QpProblem& p, bool warm_start, QpSolution* solution) override;
  /// Warm-start point for Solve(): guess.x, y_bound, y_constraint as the single stage's u, y_u,
  /// y_g (see SetOcpWarmStart()).
  void SetWarmStart(const QpSolution& guess) override;
  /// Clears the warm-start point.
  void Reset() override { have_previous_ = false; }

  /// Allocates the workspace for OCPs of size dims with options (tolerances, iterations) and
  /// gives every stage its kernels (fixed where the shape is listed). Clears the warm-start
  /// point.
  void SetupOcp(const OcpDims& dims, const QpOptions& options) override;
  /// Solves qp (dims must equal SetupOcp's), fills solution (constructed with the same dims),
  /// warm or cold (qp::Solver protocol).
  QpStatus SolveOcp(const OcpQp& qp, bool warm_start, OcpSolution* solution) override;
  /// Makes guess the warm-start point of the next warm SolveOcp(): x, u, pi and the signed row
  /// multipliers y_x, y_u, y_g (OcpSolution convention: y > 0 upper side, y < 0 lower side),
  /// all with this solver's dims. The warm start then works as after a solved call: slacks
  /// from the new bounds, the multipliers (|y| on the signalled side, 0 on the other) floored
  /// and scaled, and a warm solve that fails is repeated cold. No heap allocation.
  void SetOcpWarmStart(const OcpSolution& guess) override;

  /// Which compiled version of the solvers' hot loops (this iteration and the dense solver's
  /// factorization, hector/common/simd_clones.h) runs on this CPU: "x86-64-v3 (AVX2)" or
  /// "x86-64 baseline" (function multiversioning, picked at load time), or "build flags"
  /// when the build already targets a newer CPU (HECTOR_NATIVE) or the compiler has no clones.
  static std::string_view SimdPath();

  /// Options given at setup.
  const QpOptions& options() const { return options_; }
  const OcpDims& ocp_dims() const { return dims_; }
  /// Number of stages of the current setup that run kernels compiled for their shape.
  int fixed_stage_count() const;

 private:
  // Sparse matrix in compressed columns (or rows) with capacity fixed at setup; filled at the
  // start of every solve from the dense stage data (exact zeros are dropped), so the solve
  // exploits whatever zero pattern the data has (an MPC: A = I + dt Ac, B and D mostly zero).
  struct Compressed {
    std::vector<int> ptr;     // outer + 1
    std::vector<int> idx;     // inner index of each nonzero (ascending per outer index)
    std::vector<double> val;  // value of each nonzero
    int nnz() const { return ptr.empty() ? 0 : ptr.back(); }
  };

  // per-stage sizes and offsets into the global vectors
  struct Stage {
    int nx = 0, nu = 0, ng = 0, nx1 = 0, nv = 0, nc = 0;
    int oz = 0;   // offset of z_k = [u_k; x_k] in z
    int oc = 0;   // offset of the rows [u box; x box; general] in the row vectors
    int op = 0;   // offset of pi_k (nx1) in pi
    int ox = 0;   // offset of p_k (nx) in the cost-to-go gradient
    bool dense_g = false;  // large dense general rows: G' Sigma G by Eigen's rank update
    int any_begin = 0, any_end = 0;  // this stage's range in side_any_
    // Riccati matrix (nv x nv, lower): after Factorize() the top nu columns hold the Cholesky
    // factor [L_uu; L_xu] of the input block and the bottom-right nx x nx block holds the
    // cost-to-go Hessian P_k (full, symmetric; at k = 0 its Cholesky factor instead)
    Eigen::MatrixXd M;
    Eigen::VectorXd inv_l;  // reciprocals of the factor's pivots (first nu, or nv at k = 0)
    Eigen::MatrixXd W;  // ng x nv: sqrt(Sigma_g) G, scratch (dense_g only)
    Compressed ba;      // [B A] (nx1 x nv) by columns
    Compressed g;       // G = [D C] (ng x nv) by rows
    Compressed h;       // H by columns
  };

  QpStatus SolveOcpOnce(const OcpQp& qp, OcpSolution* sol, bool warm);
  void PrepareStages(const OcpQp& qp);
  bool CheckConvexity(const OcpQp& qp);
  void InitIterate(const OcpQp& qp, bool warm);
  void MehrotraStart(const OcpQp& qp);
  void ComputeResiduals(const OcpQp& qp);
  bool Factorize(const OcpQp& qp);
  // homogeneous: residual-free system with gradient ref_e_ (iterative refinement correction);
  // need_pi = false skips the costate step pi_new_ (the predictor's, when a corrector follows)
  void SolveNewton(const OcpQp& qp, const Eigen::VectorXd& rcl, const Eigen::VectorXd& rcu,
                   bool homogeneous = false, bool need_pi = true);
  // one step of iterative refinement of the current Newton step (rounding near mu = 0)
  void RefineNewton(const OcpQp& qp);
  // largest step along the current Newton step that keeps slacks and multipliers
  // nonnegative, recomputed from the step (SolveNewton leaves it in step_max_)
  double StepBound() const;
  // fraction-to-the-boundary step length min(1, tau step_max_)
  double MaxStep(double tau) const { return std::min(1.0, tau * step_max_); }
  bool CheckDualInfeasible(const OcpQp& qp);
  bool IsRecessionDirection(const OcpQp& qp, const Eigen::VectorXd& dir,
                            const Eigen::VectorXd& dir_rows);
  bool CheckPrimalInfeasible(const OcpQp& qp);
  void WriteSolution(QpStatus status, int iterations, OcpSolution* sol);
  // Riccati step of stage k (Factorize's backward loop body); NU, NX, NX1 >= 0 fix the
  // stage sizes at compile time, -1 reads them from the stage; returns the number of
  // regularized pivots (riccati_kernels.h)
  template <int NU, int NX, int NX1>
  int FactorizeStage(const OcpQp& qp, int k);
  // SolveNewton's backward (gradient p_k, input term l_u) and forward (step, pi_k, row steps)
  // sweep bodies of stage k, sized like FactorizeStage; the forward step adds the sum of
  // pi_k's entries to *check (need_pi) or skips pi_k. The backward step's P_{k+1} rd_k term is
  // computed (kPrdCompute), computed and kept in prd_ (kPrdStore), taken from prd_ (kPrdReuse:
  // the corrector of the same factorization and residuals) or zero (kPrdZero: rd = 0)
  enum PrdMode { kPrdCompute, kPrdStore, kPrdReuse, kPrdZero };
  template <int NU, int NX, int NX1>
  void BackwardStage(int k, const double* grad, const double* rdv, PrdMode prd);
  template <int NU, int NX, int NX1>
  void ForwardStage(int k, const double* rdv, double* check, bool need_pi);

  QpOptions options_;
  OcpDims dims_;
  bool is_setup_ = false;
  bool have_previous_ = false;
  std::vector<Stage> st_;
  std::vector<StageKernels> fixed_stages_;  // the constructor's list
  std::vector<StageKernels> stage_kernels_;  // per stage: fixed for its shape, else generic
  int nz_ = 0, nc_ = 0, npi_ = 0, nxs_ = 0;

  // iterate
  Eigen::VectorXd z_, pi_, lam_l_, lam_u_, s_l_, s_u_;
  // bounds (cleaned) and side masks (1 finite, 0 infinite)
  Eigen::VectorXd lb_, ub_, mask_l_, mask_u_, mask_e_;  // mask_e_: equality rows
  // row indices of the finite lower, upper and equality sides (first n_l_, n_u_, n_e_)
  Eigen::VectorXi side_l_, side_u_, side_e_;
  int n_l_ = 0, n_u_ = 0, n_e_ = 0;
  // rows with at least one finite side or an equality, in row order (first n_any_)
  Eigen::VectorXi side_any_;
  int n_any_ = 0;
  Eigen::VectorXd y_eq_, dy_eq_;  // free multipliers of equality rows and their step
  double sigma_eq_ = 0.0;         // barrier-free weight of equality rows
  // residuals and derived quantities
  Eigen::VectorXd v_;        // row values
  Eigen::VectorXd gt_;       // H z + g + G' y (no dynamics term), per stage
  Eigen::VectorXd hz_;       // H z
  Eigen::VectorXd aty_;      // G_general' y_g + dynamics' pi (dense-equivalent A'y)
  Eigen::VectorXd rd_;       // dynamics residual A x + B u + b - x+
  Eigen::VectorXd rl_, ru_;  // v - lb - s_l, ub - v - s_u (0 where masked)
  Eigen::VectorXd sigma_, rho_;
  Eigen::VectorXd inv_sl_, inv_su_;  // 1 / s_l, 1 / s_u of the current factorization
  Eigen::VectorXd inv_bl_, inv_bu_;  // 1 / max(1, |lb|), 1 / max(1, |ub|) (per-side test)
  // Newton step
  Eigen::VectorXd dz_, pi_new_, dv_, ds_l_, ds_u_, dlam_l_, dlam_u_;
  Eigen::VectorXd ds_l_aff_, ds_u_aff_, dlam_l_aff_, dlam_u_aff_, dz_aff_;
  Eigen::VectorXd rcl_, rcu_;
  // iterative refinement: residual gradient, zero vectors and the saved step
  Eigen::VectorXd ref_e_, zero_nc_, zero_pi_;
  Eigen::VectorXd sv_dz_, sv_pi_, sv_dv_, sv_dsl_, sv_dsu_, sv_dll_, sv_dlu_, sv_dye_;
  Eigen::VectorXd pvec_, lu_, hvec_, wvec_, tvec_;  // Riccati vectors
  Eigen::VectorXd prd_;      // P_{k+1} rd_k per stage (kPrdStore / kPrdReuse)
  bool prd_valid_ = false;   // prd_ belongs to the current factorization and residuals
  Eigen::VectorXd diag_;     // scratch for Cholesky
  Eigen::MatrixXd hcheck_;   // scratch for the convexity check (max nv square)
  Eigen::MatrixXd ytmp_;     // scratch [B A]' P_{k+1} (max nv x max nx1)
  Eigen::VectorXd yvec_;     // scratch column of P_{k+1} [B A]
  Eigen::VectorXd y_;        // lam_u - lam_l
  double mu_ = 0.0;
  double step_max_ = 0.0;     // StepBound() of the last Newton step
  bool step_finite_ = true;   // the last Newton step has no NaN or inf
  int n_sides_ = 0;
  double bscale_ = 1.0;      // max(1, |finite bounds|, |b|)
  double dscale_ = 1.0;      // dual residual scale of the current iterate
  double hz_norm_ = 0.0, g_norm_ = 0.0;
  double objective_lin_ = 0.0;
  double reg_ = 0.0;         // proximal regularization on the Riccati diagonal
  // scaled KKT measures of the current iterate
  double res_primal_ = 0.0, res_dual_ = 0.0, res_compl_ = 0.0;
  // stricter own convergence measures: relative duality gap |f_primal - f_dual| /
  // max(1, |f_primal|) and the worst per-side complementarity lam_i dist_i /
  // (max(1, lam_i) max(1, |bound_i|))
  double res_gap_ = 0.0, res_side_ = 0.0;
  bool Converged() const;
  double Merit() const;

  // dense single-stage adapter
  OcpQp dense_qp_;
  OcpSolution dense_sol_;
  QpDims qp_dims_;
};

/// RiccatiSolver's stage steps compiled for one stage shape: nu inputs, nx states, nx1 next
/// states (-1: any, the generic kernels). Made by For<NU, NX, NX1>() (riccati_kernels.h, in a
/// source file compiled as that header says); a plain value (three sizes and three function
/// pointers), cheap to copy.
class RiccatiSolver::StageKernels {
 public:
  /// The kernels compiled for NU inputs, NX states and NX1 next states (each >= 0, or -1 for a
  /// runtime size). Defined in riccati_kernels.h.
  template <int NU, int NX, int NX1>
  static StageKernels For();

  /// The sizes the kernels are compiled for (-1: any).
  int nu() const { return nu_; }
  int nx() const { return nx_; }
  int nx1() const { return nx1_; }

 private:
  friend class RiccatiSolver;
  int nu_ = -1, nx_ = -1, nx1_ = -1;
  int (RiccatiSolver::*factorize_)(const OcpQp&, int) = nullptr;
  void (RiccatiSolver::*backward_)(int, const double*, const double*, PrdMode) = nullptr;
  void (RiccatiSolver::*forward_)(int, const double*, double*, bool) = nullptr;
};

}  // namespace hector::qp

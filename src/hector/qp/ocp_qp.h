// Stage-wise (sparse) optimal-control QP, the form the Riccati solver takes (SPEC section 6,
// HPIPM's OCP QP). Stages k = 0..N; stage k has state x_k (nx[k]) and input u_k (nu[k]).
//
//   min  sum_{k=0}^{N} 1/2 [x_k; u_k]' [Q_k S_k'; S_k R_k] [x_k; u_k] + q_k' x_k + r_k' u_k
//   s.t. x_{k+1} = A_k x_k + B_k u_k + b_k                 k = 0..N-1
//        lbx_k <= x_k <= ubx_k,   lbu_k <= u_k <= ubu_k     (+-kInf where absent)
//        lg_k <= C_k x_k + D_k u_k <= ug_k                 (ng[k] rows)
//
// An MPC with a known initial state uses nx[0] = 0 and folds A_0 x0 into b_0, so stage 0 holds
// only u_0. A general dense QP is the single stage N = 0, nx[0] = 0, nu[0] = n, ng[0] = m.
//
// Dense form (OcpToQp): the same problem as one QpProblem over z = [u_0; x_0; u_1; x_1; ...;
// u_N; x_N] with, per stage k, its ng[k] general rows C_k x_k + D_k u_k and then (k < N) its
// nx[k+1] dynamics rows A_k x_k + B_k u_k - x_{k+1} = -b_k as equalities. Any dense-QP solver
// solves an OcpQp this way (without the stage structure), and the dynamics rows' multipliers
// are the costates pi_k.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "hector/qp/qp_types.h"

namespace hector::qp {

/// Sizes per stage; all vectors have N + 1 entries.
struct OcpDims {
  int N = 0;
  std::vector<int> nx;  // state size of stage k
  std::vector<int> nu;  // input size of stage k (nu[N] is usually 0)
  std::vector<int> ng;  // general constraint rows of stage k
  bool operator==(const OcpDims&) const = default;
  /// Total primal variables sum(nx + nu).
  int num_variables() const;
};

/// Data of one stage. A, B, b are the dynamics to stage k + 1 (empty at k = N).
struct OcpStage {
  Eigen::MatrixXd A;  // nx[k+1] x nx[k]
  Eigen::MatrixXd B;  // nx[k+1] x nu[k]
  Eigen::VectorXd b;  // nx[k+1]
  Eigen::MatrixXd Q;  // nx x nx, symmetric PSD block of the cost
  Eigen::MatrixXd S;  // nu x nx cross term
  Eigen::MatrixXd R;  // nu x nu
  Eigen::VectorXd q;  // nx
  Eigen::VectorXd r;  // nu
  Eigen::VectorXd lbx, ubx;  // nx
  Eigen::VectorXd lbu, ubu;  // nu
  Eigen::MatrixXd C;  // ng x nx
  Eigen::MatrixXd D;  // ng x nu
  Eigen::VectorXd lg, ug;  // ng
};

/// The whole problem; construct with dims to allocate every block (zeros, infinite bounds).
struct OcpQp {
  OcpDims dims;
  std::vector<OcpStage> stages;     // N + 1
  double objective_constant = 0.0;  // added to the reported objective
  OcpQp() = default;
  explicit OcpQp(const OcpDims& dims);
};

/// Primal-dual solution per stage.
struct OcpSolution {
  std::vector<Eigen::VectorXd> x;      // nx[k]
  std::vector<Eigen::VectorXd> u;      // nu[k]
  std::vector<Eigen::VectorXd> pi;     // nx[k+1]: multipliers of the dynamics (k < N)
  std::vector<Eigen::VectorXd> y_x;    // nx[k]: box multipliers on x (sign as QpSolution)
  std::vector<Eigen::VectorXd> y_u;    // nu[k]
  std::vector<Eigen::VectorXd> y_g;    // ng[k]
  SolveInfo info;
  OcpSolution() = default;
  explicit OcpSolution(const OcpDims& dims);
};

/// Interface of the solvers that take the stage-wise form (STYLE.md section 10): a qp::Solver
/// (dense QPs) that also solves OcpQp, with the same warm-start protocol (qp_types.h) for both
/// forms: SetupOcp() allocates and clears the warm-start point, SolveOcp(qp, warm_start, ...)
/// starts from it when warm_start is true (the last solved call's solution or the point given to
/// SetOcpWarmStart(), whichever came last; cold without one), and a cold SolveOcp() depends on
/// qp and the options only. No heap in SolveOcp() or SetOcpWarmStart() after SetupOcp().
class OcpSolver : public Solver {
 public:
  /// Allocates the workspace for OCPs of size dims.
  virtual void SetupOcp(const OcpDims& dims, const QpOptions& options) = 0;
  /// Solves qp (dims must equal SetupOcp's) into solution (constructed with the same dims);
  /// info.solver names the solver. Returns solution->info.status.
  virtual QpStatus SolveOcp(const OcpQp& qp, bool warm_start, OcpSolution* solution) = 0;
  /// Makes guess (x, u, pi and the signed multipliers y_x, y_u, y_g, sized for the dims of
  /// SetupOcp()) the warm-start point of the next warm SolveOcp().
  virtual void SetOcpWarmStart(const OcpSolution& guess) = 0;
};

/// Sizes of the dense form of an OCP of dims: n = sum(nu + nx), m = sum(ng) + sum(nx[k+1]).
QpDims DenseFormDims(const OcpDims& dims);

/// Writes the dense form of ocp (file comment) into *p, which must have DenseFormDims(ocp.dims)
/// (QpProblem(dims)); the objective constant is copied. No heap.
void OcpToQp(const OcpQp& ocp, QpProblem* p);
/// The dense form of ocp (allocates).
QpProblem OcpToQp(const OcpQp& ocp);

/// sol (an OcpSolution of some dims) as the solution of the dense form: x = z, y_bound =
/// [y_u; y_x] per stage, y_constraint = y_g and pi per stage, info copied; *out must be sized
/// for DenseFormDims(dims). No heap.
void OcpSolutionToQp(const OcpSolution& sol, QpSolution* out);
/// The inverse of OcpSolutionToQp into *out (sized OcpSolution(dims) already; info copied).
/// No heap.
void QpSolutionToOcp(const QpSolution& s, OcpSolution* out);

}  // namespace hector::qp

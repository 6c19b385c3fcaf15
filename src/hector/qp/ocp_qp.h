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
  std::vector<OcpStage> stages;  // N + 1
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

}  // namespace hector::qp

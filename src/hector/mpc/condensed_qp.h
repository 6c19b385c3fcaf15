// Condensed (dense) QP of the MPC (SPEC section 6):
//   X = A_qp x0 + B_qp U,  x[k+1] = A_k ... A_0 x0 + sum_j A_k ... A_{j+1} B_j u[j]
//   min 1/2 U' H U + g' U,  H = 2 (B_qp' Q B_qp + R),  g = 2 B_qp' Q (A_qp x0 - x_ref) - 2 R U_nom
// (U_nom = 0 gives the paper's cost; see MpcConfig::input_reference)
// with the contact constraints of every stance foot and step as rows and F_z bounds.
//
// Efficient build (no dense products with A_qp or B_qp): with P_{h} = Q,
// P_k = Q + A_k' P_{k+1} A_k (backward), the blocks are
//   H_ij = 2 B_i' P_{i+1} A_i A_{i-1} ... A_{j+1} B_j (i >= j),  H_ii += 2 R_i,
//   g_j  = 2 B_j' lambda_{j+1},  lambda_k = Q (xhat_k - x_ref_k) + A_k' lambda_{k+1},
// xhat the free response. The SRBD structure splits A_k into a time-invariant translational
// double integrator (per axis 2x2, closed form) and a rotational part [I, dt T_k; 0, I]; B_k
// only has v rows (dt/m on forces) and omega rows (B_omega), so every block pair costs a few
// 3x3 products and one (n_i x 3)(3 x n_j) product.
#pragma once

#include <vector>

#include "hector/mpc/mpc_horizon.h"
#include "hector/qp/qp_types.h"

namespace hector::mpc {

/// Builds the condensed QP of an MpcHorizon in the 5-input layout. Allocate once.
class CondensedQpBuilder {
 public:
  /// Sizes the workspace for horizons up to h_max.
  void Allocate(int h_max);
  /// Writes H, g, objective_constant (||xhat - x_ref||^2_Q + ||u_nom||^2_R, so the QP
  /// objective is the MPC cost) into qp. qp must have dims (hz.num_inputs, hz.num_rows). No heap.
  void BuildCost(const MpcHorizon& hz, qp::QpProblem* qp);
  /// Writes the constraint blocks of A (only the nonzero blocks: the rest of A must be zero
  /// from construction), lbA, ubA, lb, ub. No heap.
  void BuildConstraints(const MpcHorizon& hz, qp::QpProblem* qp) const;

 private:
  int h_max_ = 0;
  std::vector<Eigen::Matrix<double, 6, 6>> P_rot_;  // P_k over (Theta, omega), k = 0..h
  std::vector<Vec3> P_pp_, P_pv_, P_vv_;            // P_k over (p, v) per axis
  std::vector<StateVector> free_;                   // xhat_k, k = 0..h
  std::vector<StateVector> lambda_;                 // lambda_k, k = 0..h
  /// B_omega of all stance slots of step k side by side (3 x n_k), and its transpose.
  std::vector<Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kNumLegs * kFootInputs>> Bw_;
};

/// Explicit prediction matrices (tests and offline tools): A_qp (13 h x 13), block row k the
/// map x0 -> x[k+1]; B_qp (13 h x n), block (k, j) = A_k ... A_{j+1} B_j (product chain per
/// block column). Allocates.
void BuildPredictionMatrices(const MpcHorizon& hz, Eigen::MatrixXd* A_qp, Eigen::MatrixXd* B_qp);

/// Generic condensing for any time-varying dense A_k (nx x nx), B_k (nx x nu_k), diagonal
/// q (nx) per step and r_k (nu_k): H = 2 (B_qp' Q B_qp + R), g = 2 B_qp' Q (A_qp x0 - x_ref),
/// constant = ||A_qp x0 - x_ref||^2_Q. x_ref column k + 1 is the target of x[k+1]. Allocates.
void CondenseGeneric(const std::vector<Eigen::MatrixXd>& A, const std::vector<Eigen::MatrixXd>& B,
                     const Eigen::VectorXd& x0, const Eigen::MatrixXd& x_ref,
                     const Eigen::VectorXd& q, const std::vector<Eigen::VectorXd>& r,
                     Eigen::MatrixXd* H, Eigen::VectorXd* g, double* constant);

}  // namespace hector::mpc

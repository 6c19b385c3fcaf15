// The paper's 12-input condensed QP (P eqs. 16-22) for comparison with the 5-input form:
// u[k] = [F1; F2; M1; M2] (world) at every step; swing-foot inputs bounded to zero; M_f,x = 0
// of each stance foot as an equality row; the other foot constraints as in SPEC section 5
// (the normal force as a row). With isotropic moment weights per foot (the default R) its
// optimum equals the 5-input optimum. Built with generic dense condensing: not for the
// real-time path (it allocates).
#pragma once

#include "hector/mpc/mpc_horizon.h"
#include "hector/qp/qp_types.h"

namespace hector::mpc {

/// Builds the 12-input QP of hz (n = 12 h, m = 12 rows per stance foot and step). Allocates.
/// r_weights: the paper's R diagonal (12).
void BuildPaperQp(const MpcHorizon& hz, const Eigen::Matrix<double, 12, 1>& r_weights,
                  qp::QpProblem* qp);

}  // namespace hector::mpc

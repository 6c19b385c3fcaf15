// Stage-wise (sparse) QP of the MPC for the Riccati solver (SPEC section 6, qp/ocp_qp.h).
// The constant state is eliminated: x_k has nx = 12 (kPx..kWz) and the gravity/payload
// column goes into b_k, so every stage Hessian is positive definite. Stage 0 has nx = 0 and
// holds only u_0 with b_0 = A_0 x0 (12 rows). Stage k = 1..h has x_k = x[k], cost
// (x_k - x_ref,k)' Q (x_k - x_ref,k) + u_k' R u_k written as 1/2 x'(2Q)x - 2 (Q x_ref)' x,
// and the foot constraints of step k as D_k u_k rows (F_z as bounds on flat feet).
#pragma once

#include "hector/mpc/mpc_horizon.h"
#include "hector/qp/ocp_qp.h"

namespace hector::mpc {

/// Sizes of the stage-wise QP of hz: N = h, nx = [0, 12, ..., 12], nu_k = 5 n_stance(k),
/// ng_k = rows_per_foot n_stance(k). dims->nx/nu/ng must already have h + 1 entries (no heap).
void FillOcpDims(const MpcHorizon& hz, qp::OcpDims* dims);

/// Writes every stage of ocp (dims must equal FillOcpDims(hz)). No heap.
void BuildOcpQp(const MpcHorizon& hz, qp::OcpQp* ocp);

}  // namespace hector::mpc

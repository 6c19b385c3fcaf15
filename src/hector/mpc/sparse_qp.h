// Stage-wise (sparse) QP of the MPC for the Riccati solver (SPEC section 6, qp/ocp_qp.h).
// The constant state is eliminated: x_k has nx = 12 (kPx..kWz) and the gravity/payload
// column goes into b_k, so every stage Hessian is positive definite. Stage 0 has nx = 0 and
// holds only u_0 with b_0 = A_0 x0 (12 rows). Stage k = 1..h has x_k = x[k], cost
// (x_k - x_ref,k)' Q (x_k - x_ref,k) + u_k' R u_k written as 1/2 x'(2Q)x - 2 (Q x_ref)' x,
// and the foot constraints of step k as D_k u_k rows (F_z as bounds on flat feet).
//
// Warm start across stance patterns (OcpWarmStart): the stage sizes follow the contact
// schedule, so ForceMpc keeps one solver per pattern; to seed every solve with the previous
// tick's solution whatever pattern solved it, the solution is stored foot-indexed (per step k
// and leg: stance flag, the 5 inputs and the foot's multipliers; states and costates) and mapped
// onto the next tick's layout: a leg in stance at step k in both keeps its inputs and
// multipliers; a leg newly in stance at k takes its own values of step k + 1 (else k - 1) when
// it was in stance there (the stance boundary moved by one step as the phase advanced: on the
// h = 50 walking sequence this halves the iterations of those ticks, where the nominal split
// was no better than the stale iterate), otherwise starts at the nominal split
// (F_z = nominal_fz[k], the other inputs 0) with zero multipliers (the solver's warm-start
// floors apply); a leg leaving stance is dropped; states and costates are copied.
#pragma once

#include <Eigen/Core>
#include <span>
#include <vector>

#include "hector/mpc/mpc_horizon.h"
#include "hector/qp/ocp_qp.h"
#include "hector/qp/riccati_solver.h"

namespace hector::mpc {

/// Sizes of the stage-wise QP of hz: N = h, nx = [0, 12, ..., 12], nu_k = 5 n_stance(k),
/// ng_k = rows_per_foot n_stance(k). dims->nx/nu/ng must already have h + 1 entries (no heap).
void FillOcpDims(const MpcHorizon& hz, qp::OcpDims* dims);

/// Writes every stage of ocp (dims must equal FillOcpDims(hz)). No heap.
void BuildOcpQp(const MpcHorizon& hz, qp::OcpQp* ocp);

/// The Riccati solver's stage kernels compiled for the stage shapes FillOcpDims produces
/// (qp/riccati_kernels.h): nx = kReducedStateSize with nu = 0, 1 or 2 stance feet times
/// kFootInputs, and the first stage (nx = 0) with one or two stance feet. ForceMpc hands them
/// to the solver it makes (qp::SolverEntry::make_ocp); static storage.
std::span<const qp::RiccatiSolver::StageKernels> OcpStageKernels();

/// The constant c for which the objective of BuildOcpQp's ocp plus c equals the condensed QP's
/// objective (CondensedQpBuilder) without its objective_constant at the same inputs, i.e. the
/// objective of the condensed dump (the dense dump format has no constant): both are the horizon
/// cost (HorizonCost) up to a constant, and the condensed one without its constant is 0 at zero
/// inputs, so c is minus the OCP objective of the zero-input rollout. Written into the OCP dump
/// (ForceMpc::DumpQp) so that both dumps of a tick report the same optimum.
double OcpCostOffset(const qp::OcpQp& ocp);

/// Foot-indexed solution of the stage-wise MPC QP (column kNumLegs k + leg for step k).
struct OcpWarmStart {
  bool valid = false;
  int horizon = 0;
  int rows_per_foot = 0;
  std::vector<char> stance;  // kNumLegs h_max
  Eigen::MatrixXd u;         // kFootInputs x kNumLegs h_max
  Eigen::MatrixXd y_u;       // kFootInputs x kNumLegs h_max (input bound multipliers)
  Eigen::MatrixXd y_g;       // kFootRowsSloped x kNumLegs h_max (first rows_per_foot used)
  Eigen::MatrixXd x;         // kReducedStateSize x (h_max + 1): x_k (column 0 unused)
  Eigen::MatrixXd pi;        // kReducedStateSize x h_max: costate of the dynamics k -> k + 1
  /// Sizes every buffer for horizons up to h_max; valid = false.
  void Allocate(int h_max);
};

/// Stores sol (a solution of the QP of hz, dims FillOcpDims(hz)) foot-indexed. No heap.
void StoreWarmStart(const MpcHorizon& hz, const qp::OcpSolution& sol, OcpWarmStart* ws);

/// True when ws is valid and has the stance legs of hz at every step (same layout, so the
/// mapping is the identity on the inputs).
bool SameStanceLayout(const MpcHorizon& hz, const OcpWarmStart& ws);

/// True when ws is valid and has the stance legs of hz at step 0 (no touchdown or liftoff
/// since ws was stored).
bool SameFirstStance(const MpcHorizon& hz, const OcpWarmStart& ws);

/// Maps ws (ws.valid) onto the layout of hz: guess must have dims FillOcpDims(hz). No heap.
void MapWarmStart(const MpcHorizon& hz, const OcpWarmStart& ws, qp::OcpSolution* guess);

}  // namespace hector::mpc

#include "hector/mpc/sparse_qp.h"

#include <array>

#include "hector/common/error.h"
#include "hector/qp/riccati_kernels.h"

// This file instantiates the Riccati stage kernels (qp/riccati_kernels.h) for the MPC's stage
// shapes; its CMakeLists.txt compiles it with -ffp-contract=off, as that header requires.

namespace hector::mpc {

std::span<const qp::RiccatiSolver::StageKernels> OcpStageKernels() {
  using K = qp::RiccatiSolver::StageKernels;
  constexpr int nx = kReducedStateSize, one = kFootInputs, two = 2 * kFootInputs;
  static const std::array<K, 5> kernels = {
      K::For<two, nx, nx>(),  // double stance
      K::For<one, nx, nx>(),  // single stance
      K::For<0, nx, nx>(),    // flight
      K::For<two, 0, nx>(),   // first stage (x0 folded into b_0), double stance
      K::For<one, 0, nx>(),   // first stage, single stance
  };
  return kernels;
}

double OcpCostOffset(const qp::OcpQp& ocp) {
  // objective of u = 0 and the states it rolls out to: x_{k+1} = A_k x_k + b_k
  const qp::OcpDims& d = ocp.dims;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(d.nx[0]);
  double objective = 0.0;
  for (int k = 0; k <= d.N; ++k) {
    const qp::OcpStage& s = ocp.stages[k];
    objective += 0.5 * x.dot(s.Q * x) + s.q.dot(x);
    if (k < d.N) x = (s.A * x + s.b).eval();
  }
  return -objective;
}

void FillOcpDims(const MpcHorizon& hz, qp::OcpDims* dims) {
  const int h = hz.horizon;
  HECTOR_ASSERT(static_cast<int>(dims->nx.size()) == h + 1);
  dims->N = h;
  for (int k = 0; k <= h; ++k) {
    const int stance = k < h ? hz.steps[k].num_stance : 0;
    dims->nx[k] = k == 0 ? 0 : kReducedStateSize;
    dims->nu[k] = kFootInputs * stance;
    dims->ng[k] = hz.rows_per_foot * stance;
  }
}

void BuildOcpQp(const MpcHorizon& hz, qp::OcpQp* ocp) {
  const int h = hz.horizon;
  constexpr int nx = kReducedStateSize;
  HECTOR_ASSERT(ocp->dims.N == h);
  const int rows = hz.rows_per_foot;
  const bool fz_bounds = rows == kFootRowsFlat;
  FootRows C;
  FootRowBounds lo, hi;
  StateMatrix A;
  StepInputMatrix B;
  for (int k = 0; k <= h; ++k) {
    qp::OcpStage& stage = ocp->stages[k];
    // cost on x_k = x[k] (k >= 1)
    if (k >= 1) {
      stage.Q.setZero();
      stage.Q.diagonal() = 2.0 * hz.q.head<nx>();
      stage.q = -2.0 * hz.q.head<nx>().cwiseProduct(hz.x_ref.col(k).head<nx>());
    }
    if (k == h) break;
    const SrbdStep& st = hz.steps[k];
    // dynamics x_{k+1} = A x_k + B u_k + b (constant state folded into b)
    DiscreteA(st, &A);
    DiscreteB(st, &B);
    if (k == 0) {
      stage.b = (A * hz.x0).head<nx>();
    } else {
      stage.A = A.topLeftCorner<nx, nx>();
      stage.b = A.block<nx, 1>(0, kOne);
    }
    stage.B = B.topRows<nx>();
    // input cost and foot constraints
    stage.R.setZero();
    stage.S.setZero();
    stage.r.setZero();
    for (int s = 0; s < st.num_stance; ++s) {
      const int col = kFootInputs * s, row = rows * s;
      stage.R.diagonal().segment<kFootInputs>(col) = 2.0 * hz.r[st.stance_leg[s]];
      stage.r[col + kFz] = -2.0 * hz.r[st.stance_leg[s]][kFz] * hz.nominal_fz[k];
      FootConstraintRows(st.R_WF[s], hz.limits, rows, qp::kInf, &C, &lo, &hi);
      stage.D.block(row, col, rows, kFootInputs) = C.topRows(rows);
      stage.lg.segment(row, rows) = lo.head(rows);
      stage.ug.segment(row, rows) = hi.head(rows);
      stage.lbu.segment<kFootInputs>(col).setConstant(-qp::kInf);
      stage.ubu.segment<kFootInputs>(col).setConstant(qp::kInf);
      if (fz_bounds) {
        stage.lbu[col + kFz] = hz.limits.f_min;
        stage.ubu[col + kFz] = hz.limits.f_max;
      }
    }
  }
}

void OcpWarmStart::Allocate(int h_max) {
  valid = false;
  horizon = 0;
  rows_per_foot = 0;
  stance.assign(static_cast<std::size_t>(kNumLegs) * h_max, 0);
  u.setZero(kFootInputs, kNumLegs * h_max);
  y_u.setZero(kFootInputs, kNumLegs * h_max);
  y_g.setZero(kFootRowsSloped, kNumLegs * h_max);
  x.setZero(kReducedStateSize, h_max + 1);
  pi.setZero(kReducedStateSize, h_max);
}

void StoreWarmStart(const MpcHorizon& hz, const qp::OcpSolution& sol, OcpWarmStart* ws) {
  const int h = hz.horizon;
  const int rows = hz.rows_per_foot;
  HECTOR_ASSERT(static_cast<int>(ws->stance.size()) >= kNumLegs * h);
  HECTOR_ASSERT(static_cast<int>(sol.u.size()) == h + 1);
  for (int k = 0; k < h; ++k) {
    const SrbdStep& st = hz.steps[k];
    for (int leg = 0; leg < kNumLegs; ++leg) ws->stance[kNumLegs * k + leg] = 0;
    for (int s = 0; s < st.num_stance; ++s) {
      const int c = kNumLegs * k + st.stance_leg[s];
      ws->stance[c] = 1;
      ws->u.col(c) = sol.u[k].segment<kFootInputs>(kFootInputs * s);
      ws->y_u.col(c) = sol.y_u[k].segment<kFootInputs>(kFootInputs * s);
      ws->y_g.col(c).head(rows) = sol.y_g[k].segment(rows * s, rows);
    }
    ws->pi.col(k) = sol.pi[k];
  }
  for (int k = 1; k <= h; ++k) ws->x.col(k) = sol.x[k];
  ws->horizon = h;
  ws->rows_per_foot = rows;
  ws->valid = true;
}

namespace {
// column of leg's entry at step k + 1, else k - 1, where ws has it in stance; -1 if neither
int NeighborStance(const OcpWarmStart& ws, int k, int h, int leg) {
  if (k + 1 < h && ws.stance[kNumLegs * (k + 1) + leg]) return kNumLegs * (k + 1) + leg;
  if (k >= 1 && ws.stance[kNumLegs * (k - 1) + leg]) return kNumLegs * (k - 1) + leg;
  return -1;
}
}  // namespace

bool SameFirstStance(const MpcHorizon& hz, const OcpWarmStart& ws) {
  if (!ws.valid || ws.horizon != hz.horizon || hz.horizon == 0) return false;
  const SrbdStep& st = hz.steps[0];
  int n = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) n += ws.stance[leg] ? 1 : 0;
  if (n != st.num_stance) return false;
  for (int s = 0; s < st.num_stance; ++s) {
    if (!ws.stance[st.stance_leg[s]]) return false;
  }
  return true;
}

bool SameStanceLayout(const MpcHorizon& hz, const OcpWarmStart& ws) {
  const int h = hz.horizon;
  if (!ws.valid || ws.horizon != h || ws.rows_per_foot != hz.rows_per_foot) return false;
  for (int k = 0; k < h; ++k) {
    const SrbdStep& st = hz.steps[k];
    int n = 0;
    for (int leg = 0; leg < kNumLegs; ++leg) n += ws.stance[kNumLegs * k + leg] ? 1 : 0;
    if (n != st.num_stance) return false;
    for (int s = 0; s < st.num_stance; ++s) {
      if (!ws.stance[kNumLegs * k + st.stance_leg[s]]) return false;
    }
  }
  return true;
}

void MapWarmStart(const MpcHorizon& hz, const OcpWarmStart& ws, qp::OcpSolution* guess) {
  const int h = hz.horizon;
  const int rows = hz.rows_per_foot;
  HECTOR_ASSERT(ws.valid && ws.horizon == h);
  HECTOR_ASSERT(static_cast<int>(guess->u.size()) == h + 1);
  const bool same_rows = ws.rows_per_foot == rows;
  for (int k = 0; k < h; ++k) {
    const SrbdStep& st = hz.steps[k];
    HECTOR_ASSERT(guess->u[k].size() == kFootInputs * st.num_stance);
    for (int s = 0; s < st.num_stance; ++s) {
      const int c = kNumLegs * k + st.stance_leg[s];
      auto u = guess->u[k].segment<kFootInputs>(kFootInputs * s);
      auto y_u = guess->y_u[k].segment<kFootInputs>(kFootInputs * s);
      auto y_g = guess->y_g[k].segment(rows * s, rows);
      if (ws.stance[c]) {
        u = ws.u.col(c);
        y_u = ws.y_u.col(c);
        if (same_rows) y_g = ws.y_g.col(c).head(rows);
        else y_g.setZero();
      } else if (const int cn = NeighborStance(ws, k, h, st.stance_leg[s]); cn >= 0) {
        // newly in stance at k but in stance at k + 1 or k - 1 before: the stance boundary
        // moved by one step (the phase advanced), the neighbour's values are the better guess
        u = ws.u.col(cn);
        y_u = ws.y_u.col(cn);
        if (same_rows) y_g = ws.y_g.col(cn).head(rows);
        else y_g.setZero();
      } else {
        // newly in stance: the nominal weight split, multipliers of a cold start (the
        // solver's warm-start floors apply)
        u.setZero();
        u[kFz] = hz.nominal_fz[k];
        y_u.setZero();
        y_g.setZero();
      }
    }
    guess->pi[k] = ws.pi.col(k);
  }
  for (int k = 0; k <= h; ++k) guess->y_x[k].setZero();
  for (int k = 1; k <= h; ++k) guess->x[k] = ws.x.col(k);
}

}  // namespace hector::mpc

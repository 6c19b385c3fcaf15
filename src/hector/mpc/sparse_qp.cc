#include "hector/mpc/sparse_qp.h"

#include "hector/common/error.h"

namespace hector::mpc {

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

}  // namespace hector::mpc

#include "hector/mpc/paper_qp.h"

#include <vector>

#include "hector/mpc/condensed_qp.h"

namespace hector::mpc {

void BuildPaperQp(const MpcHorizon& hz, const Eigen::Matrix<double, 12, 1>& r_weights,
                  qp::QpProblem* qp) {
  const int h = hz.horizon;
  std::vector<Eigen::MatrixXd> A(h), B(h);
  std::vector<Eigen::VectorXd> r(h, r_weights);
  StateMatrix Ak;
  Eigen::Matrix<double, kStateSize, kPaperInputs> Bk;
  int m = 0;
  for (int k = 0; k < h; ++k) {
    DiscreteA(hz.steps[k], &Ak);
    DiscreteB12(hz.steps[k], &Bk);
    A[k] = Ak;
    B[k] = Bk;
    m += kPaperFootRows * hz.steps[k].num_stance;
  }
  *qp = qp::QpProblem(qp::QpDims{kPaperInputs * h, m});
  CondenseGeneric(A, B, hz.x0, hz.x_ref, hz.q, r, &qp->H, &qp->g, &qp->objective_constant);
  PaperFootRows C;
  PaperFootBounds lo, hi;
  int row = 0;
  for (int k = 0; k < h; ++k) {
    const SrbdStep& st = hz.steps[k];
    const int col = kPaperInputs * k;
    // swing feet: F = 0, M = 0 as bounds
    for (int leg = 0; leg < kNumLegs; ++leg) {
      bool stance = false;
      for (int s = 0; s < st.num_stance; ++s) stance = stance || st.stance_leg[s] == leg;
      if (stance) continue;
      for (int c : {3 * leg, 3 * leg + 1, 3 * leg + 2, 6 + 3 * leg, 7 + 3 * leg, 8 + 3 * leg}) {
        qp->lb[col + c] = 0.0;
        qp->ub[col + c] = 0.0;
      }
    }
    for (int s = 0; s < st.num_stance; ++s) {
      const int leg = st.stance_leg[s];
      const double r_fz = r_weights[3 * leg + 2], nom = hz.nominal_fz[k];
      qp->g[col + 3 * leg + 2] -= 2.0 * r_fz * nom;
      qp->objective_constant += r_fz * nom * nom;
      PaperFootConstraintRows(st.R_WF[s], hz.limits, qp::kInf, &C, &lo, &hi);
      qp->A.block<kPaperFootRows, 3>(row, col + 3 * leg) = C.leftCols<3>();
      qp->A.block<kPaperFootRows, 3>(row, col + 6 + 3 * leg) = C.rightCols<3>();
      qp->lbA.segment<kPaperFootRows>(row) = lo;
      qp->ubA.segment<kPaperFootRows>(row) = hi;
      row += kPaperFootRows;
    }
  }
}

}  // namespace hector::mpc

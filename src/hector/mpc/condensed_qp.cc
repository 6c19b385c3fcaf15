#include "hector/mpc/condensed_qp.h"

#include "hector/common/error.h"

namespace hector::mpc {

namespace {
using RowBlock = Eigen::Matrix<double, Eigen::Dynamic, 3, 0, kNumLegs * kFootInputs, 3>;
using PairBlock = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0,
                                kNumLegs * kFootInputs, kNumLegs * kFootInputs>;
}  // namespace

void CondensedQpBuilder::Allocate(int h_max) {
  h_max_ = h_max;
  P_rot_.assign(h_max + 1, Eigen::Matrix<double, 6, 6>::Zero());
  P_pp_.assign(h_max + 1, Vec3::Zero());
  P_pv_.assign(h_max + 1, Vec3::Zero());
  P_vv_.assign(h_max + 1, Vec3::Zero());
  free_.assign(h_max + 1, StateVector::Zero());
  lambda_.assign(h_max + 1, StateVector::Zero());
  Bw_.resize(h_max);
  for (auto& b : Bw_) b.resize(3, kNumLegs * kFootInputs);
}

void CondensedQpBuilder::BuildCost(const MpcHorizon& hz, qp::QpProblem* qp) {
  const int h = hz.horizon;
  const double dt = hz.dt;
  HECTOR_ASSERT(h <= h_max_);
  HECTOR_ASSERT(qp->H.rows() == hz.num_inputs && qp->g.size() == hz.num_inputs);
  const Vec3 q_p = hz.q.segment<3>(kPx), q_v = hz.q.segment<3>(kVx);
  Eigen::Matrix<double, 6, 1> q_rot;
  q_rot << hz.q.segment<3>(kRoll), hz.q.segment<3>(kWx);

  // backward cost-to-go P_k, k = h..1 (P_k weighs x[k]); translation per axis in closed form
  P_pp_[h] = q_p;
  P_pv_[h].setZero();
  P_vv_[h] = q_v;
  P_rot_[h] = q_rot.asDiagonal();
  for (int k = h - 1; k >= 1; --k) {
    // A = [1 dt; 0 1]: A' P A = [pp, pp dt + pv; ., pp dt^2 + 2 pv dt + vv]
    const Vec3& pp = P_pp_[k + 1];
    const Vec3& pv = P_pv_[k + 1];
    const Vec3& vv = P_vv_[k + 1];
    P_pp_[k] = pp + q_p;
    P_pv_[k] = pp * dt + pv;
    P_vv_[k] = pp * (dt * dt) + 2.0 * dt * pv + vv + q_v;
    // rotation: A = [I, dt T; 0, I]
    const Eigen::Matrix<double, 6, 6>& P = P_rot_[k + 1];
    const Mat3 dT = dt * hz.steps[k].euler_rate_map;
    Eigen::Matrix<double, 6, 6>& Pk = P_rot_[k];
    const Mat3 P11 = P.topLeftCorner<3, 3>();
    const Mat3 P12 = P.topRightCorner<3, 3>();
    Mat3 X12;
    X12.noalias() = P11 * dT;
    X12 += P12;  // P11 dT + P12
    Pk.topLeftCorner<3, 3>() = P11;
    Pk.topRightCorner<3, 3>() = X12;
    Pk.bottomLeftCorner<3, 3>() = X12.transpose();
    Mat3 X22;
    X22.noalias() = dT.transpose() * X12;
    X22 += P12.transpose() * dT;
    Pk.bottomRightCorner<3, 3>() = X22 + P.bottomRightCorner<3, 3>();
    Pk.diagonal() += q_rot;
  }

  // omega rows of B_k per step, side by side
  for (int k = 0; k < h; ++k) {
    const SrbdStep& st = hz.steps[k];
    Bw_[k].resize(3, st.num_inputs());
    for (int s = 0; s < st.num_stance; ++s)
      Bw_[k].middleCols<kFootInputs>(kFootInputs * s) = st.B_omega[s];
  }

  // Hessian blocks, row block i (input u_i), column blocks j <= i
  Eigen::MatrixXd& H = qp->H;
  RowBlock G;
  PairBlock blk;
  for (int i = 0; i < h; ++i) {
    const SrbdStep& si = hz.steps[i];
    const int ni = si.num_inputs();
    if (ni == 0) continue;
    const int oi = hz.input_offset[i];
    // Y = omega rows of P_{i+1} Phi(i+1, j+1) over (Theta, omega), starting at j = i
    Eigen::Matrix<double, 3, 6> Y = P_rot_[i + 1].bottomRows<3>();
    for (int j = i; j >= 0; --j) {
      if (j < i) {
        // Y <- Y A_{j+1}: omega columns += dt Y_Theta T_{j+1}
        Mat3 add;
        add.noalias() = (dt * Y.leftCols<3>()) * hz.steps[j + 1].euler_rate_map;
        Y.rightCols<3>() += add;
      }
      const SrbdStep& sj = hz.steps[j];
      const int nj = sj.num_inputs();
      if (nj == 0) continue;
      const int oj = hz.input_offset[j];
      // rotational part Bw_i' K Bw_j, K = Y_omega
      G.noalias() = Bw_[i].transpose() * Y.rightCols<3>();
      blk.noalias() = G * Bw_[j];
      // translational part: (dt/m)^2 diag(P_vp (i - j) dt + P_vv) on each force-force pair
      const Vec3 kt = (P_pv_[i + 1] * ((i - j) * dt) + P_vv_[i + 1]) *
                      (si.velocity_gain * sj.velocity_gain);
      for (int s = 0; s < si.num_stance; ++s)
        for (int t = 0; t < sj.num_stance; ++t)
          blk.block<3, 3>(kFootInputs * s, kFootInputs * t).diagonal() += kt;
      blk *= 2.0;
      if (i == j) {
        for (int s = 0; s < si.num_stance; ++s)
          blk.block<kFootInputs, kFootInputs>(kFootInputs * s, kFootInputs * s).diagonal() +=
              2.0 * hz.r[si.stance_leg[s]];
        H.block(oi, oi, ni, ni) = blk;
      } else {
        H.block(oi, oj, ni, nj) = blk;
        H.block(oj, oi, nj, ni) = blk.transpose();
      }
    }
  }

  // free response and costate for the gradient
  free_[0] = hz.x0;
  for (int k = 0; k < h; ++k) {
    const SrbdStep& st = hz.steps[k];
    const StateVector& x = free_[k];
    StateVector& y = free_[k + 1];
    y.segment<3>(kPx) = x.segment<3>(kPx) + dt * x.segment<3>(kVx);
    y.segment<3>(kRoll) = x.segment<3>(kRoll) + dt * st.euler_rate_map * x.segment<3>(kWx);
    y.segment<3>(kVx) = x.segment<3>(kVx) + (dt * x[kOne]) * st.accel_affine;
    y.segment<3>(kWx) = x.segment<3>(kWx) + (dt * x[kOne]) * st.angular_affine;
    y[kOne] = x[kOne];
  }
  double constant = 0.0;
  for (int k = h; k >= 1; --k) {
    const StateVector e = free_[k] - hz.x_ref.col(k);
    constant += e.dot(hz.q.cwiseProduct(e));
    StateVector& l = lambda_[k];
    l = hz.q.cwiseProduct(e);
    if (k < h) {
      // l += A_k' lambda_{k+1} (the constant-state entry is not needed)
      const StateVector& n = lambda_[k + 1];
      const SrbdStep& st = hz.steps[k];
      l.segment<3>(kPx) += n.segment<3>(kPx);
      l.segment<3>(kRoll) += n.segment<3>(kRoll);
      l.segment<3>(kVx) += n.segment<3>(kVx) + dt * n.segment<3>(kPx);
      l.segment<3>(kWx) +=
          n.segment<3>(kWx) + dt * st.euler_rate_map.transpose() * n.segment<3>(kRoll);
    }
  }
  for (int j = 0; j < h; ++j) {
    const SrbdStep& st = hz.steps[j];
    const StateVector& l = lambda_[j + 1];
    for (int s = 0; s < st.num_stance; ++s) {
      auto gs = qp->g.segment<kFootInputs>(hz.input_offset[j] + kFootInputs * s);
      gs.noalias() = 2.0 * st.B_omega[s].transpose() * l.segment<3>(kWx);
      gs.head<3>() += (2.0 * st.velocity_gain) * l.segment<3>(kVx);
      // input reference: ||u - u_nom||^2_R = u'Ru - 2 u_nom' R u + u_nom' R u_nom
      const double r_fz = hz.r[st.stance_leg[s]][kFz], nom = hz.nominal_fz[j];
      gs[kFz] -= 2.0 * r_fz * nom;
      constant += r_fz * nom * nom;
    }
  }
  qp->objective_constant = constant;
}

void CondensedQpBuilder::BuildConstraints(const MpcHorizon& hz, qp::QpProblem* qp) const {
  HECTOR_ASSERT(qp->A.rows() == hz.num_rows && qp->A.cols() == hz.num_inputs);
  const int rows = hz.rows_per_foot;
  const bool fz_bounds = rows == kFootRowsFlat;
  FootRows C;
  FootRowBounds lo, hi;
  for (int k = 0; k < hz.horizon; ++k) {
    const SrbdStep& st = hz.steps[k];
    for (int s = 0; s < st.num_stance; ++s) {
      const int col = hz.input_offset[k] + kFootInputs * s;
      const int row = hz.row_offset[k] + rows * s;
      FootConstraintRows(st.R_WF[s], hz.limits, rows, qp::kInf, &C, &lo, &hi);
      qp->A.block(row, col, rows, kFootInputs) = C.topRows(rows);
      qp->lbA.segment(row, rows) = lo.head(rows);
      qp->ubA.segment(row, rows) = hi.head(rows);
      qp->lb.segment<kFootInputs>(col).setConstant(-qp::kInf);
      qp->ub.segment<kFootInputs>(col).setConstant(qp::kInf);
      if (fz_bounds) {
        qp->lb[col + kFz] = hz.limits.f_min;
        qp->ub[col + kFz] = hz.limits.f_max;
      }
    }
  }
}

void BuildPredictionMatrices(const MpcHorizon& hz, Eigen::MatrixXd* A_qp, Eigen::MatrixXd* B_qp) {
  const int h = hz.horizon, n = hz.num_inputs;
  A_qp->setZero(kStateSize * h, kStateSize);
  B_qp->setZero(kStateSize * h, n);
  std::vector<StateMatrix> A(h);
  for (int k = 0; k < h; ++k) DiscreteA(hz.steps[k], &A[k]);
  // A_qp block k = A_k ... A_0
  StateMatrix Phi = StateMatrix::Identity();
  for (int k = 0; k < h; ++k) {
    Phi = A[k] * Phi;
    A_qp->block<kStateSize, kStateSize>(kStateSize * k, 0) = Phi;
  }
  // B_qp block column j: B_j, A_{j+1} B_j, A_{j+2} A_{j+1} B_j, ...
  StepInputMatrix B;
  for (int j = 0; j < h; ++j) {
    DiscreteB(hz.steps[j], &B);
    const int nj = static_cast<int>(B.cols());
    if (nj == 0) continue;
    Eigen::MatrixXd G = B;
    for (int k = j; k < h; ++k) {
      if (k > j) G = A[k] * G;
      B_qp->block(kStateSize * k, hz.input_offset[j], kStateSize, nj) = G;
    }
  }
}

void CondenseGeneric(const std::vector<Eigen::MatrixXd>& A, const std::vector<Eigen::MatrixXd>& B,
                     const Eigen::VectorXd& x0, const Eigen::MatrixXd& x_ref,
                     const Eigen::VectorXd& q, const std::vector<Eigen::VectorXd>& r,
                     Eigen::MatrixXd* H, Eigen::VectorXd* g, double* constant) {
  const int h = static_cast<int>(A.size());
  const int nx = static_cast<int>(x0.size());
  std::vector<int> off(h + 1, 0);
  for (int k = 0; k < h; ++k) off[k + 1] = off[k] + static_cast<int>(B[k].cols());
  const int n = off[h];
  H->setZero(n, n);
  g->setZero(n);
  // P_k = Q + A_k' P_{k+1} A_k, k = h..1
  std::vector<Eigen::MatrixXd> P(h + 1);
  P[h] = q.asDiagonal();
  for (int k = h - 1; k >= 1; --k) {
    P[k] = A[k].transpose() * P[k + 1] * A[k];
    P[k].diagonal() += q;
  }
  for (int i = 0; i < h; ++i) {
    Eigen::MatrixXd Y = B[i].transpose() * P[i + 1];  // nu_i x nx
    for (int j = i; j >= 0; --j) {
      if (j < i) Y = Y * A[j + 1];
      const Eigen::MatrixXd blk = 2.0 * Y * B[j];
      H->block(off[i], off[j], blk.rows(), blk.cols()) = blk;
      if (j < i) H->block(off[j], off[i], blk.cols(), blk.rows()) = blk.transpose();
    }
    H->block(off[i], off[i], B[i].cols(), B[i].cols()).diagonal() += 2.0 * r[i];
  }
  std::vector<Eigen::VectorXd> xf(h + 1);
  xf[0] = x0;
  for (int k = 0; k < h; ++k) xf[k + 1] = A[k] * xf[k];
  Eigen::VectorXd lambda = Eigen::VectorXd::Zero(nx);
  *constant = 0.0;
  for (int k = h; k >= 1; --k) {
    const Eigen::VectorXd e = xf[k] - x_ref.col(k);
    *constant += e.dot(q.cwiseProduct(e));
    if (k < h) lambda = A[k].transpose() * lambda;
    lambda += q.cwiseProduct(e);
    g->segment(off[k - 1], B[k - 1].cols()) = 2.0 * B[k - 1].transpose() * lambda;
  }
}

}  // namespace hector::mpc

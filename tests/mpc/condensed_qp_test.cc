#include "hector/mpc/condensed_qp.h"

#include <gtest/gtest.h>

#include <random>

#include "hector/common/rotation.h"
#include "hector/mpc/sparse_qp.h"

namespace hector::mpc {
namespace {

// A horizon with random time-varying linearization: stance pattern, yaw, foot positions and
// orientations, payload and inertia change at every step.
MpcHorizon RandomHorizon(int h, std::mt19937* rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  SrbdParams params;
  params.mass = 14.0 + u(*rng);
  const Mat3 Rb = RotationFromEulerZyx(Vec3(0.1 * u(*rng), 0.1 * u(*rng), u(*rng)));
  params.inertia_B = Rb * Vec3(0.5, 0.45, 0.1).asDiagonal() * Rb.transpose();
  MpcHorizon hz;
  hz.Allocate(h);
  hz.horizon = h;
  hz.dt = 0.03;
  for (int k = 0; k < h; ++k) {
    SrbdStepInput in;
    const int pattern = std::uniform_int_distribution<int>(0, 3)(*rng);
    in.stance = {(pattern & 1) != 0, (pattern & 2) != 0};
    in.rpy_lin = Vec3(0.2 * u(*rng), 0.2 * u(*rng), 3.0 * u(*rng));
    for (int leg = 0; leg < kNumLegs; ++leg) {
      in.r_foot[leg] = Vec3(0.2 * u(*rng), 0.2 * u(*rng), -0.46 + 0.05 * u(*rng));
      in.R_WF[leg] = RotationFromEulerZyx(Vec3(0.2 * u(*rng), 0.2 * u(*rng), 3.0 * u(*rng)));
    }
    in.payload_held = u(*rng) > 0.0;
    in.payload_mass = 2.0;
    in.r_payload = Vec3(0.2 * u(*rng), 0.1 * u(*rng), 0.1);
    LinearizeSrbdStep(params, in, hz.dt, &hz.steps[k]);
  }
  for (int i = 0; i < kStateSize; ++i) hz.q[i] = 1.0 + 100.0 * (u(*rng) + 1.0);
  hz.q[kOne] = 0.0;
  for (int leg = 0; leg < kNumLegs; ++leg)
    for (int i = 0; i < kFootInputs; ++i) hz.r[leg][i] = 1e-3 * (2.0 + u(*rng));
  for (int i = 0; i < kStateSize; ++i) hz.x0[i] = u(*rng);
  hz.x0[kOne] = 1.0;
  for (int k = 0; k <= h; ++k)
    for (int i = 0; i < kStateSize; ++i) hz.x_ref(i, k) = u(*rng);
  for (int k = 0; k < h; ++k) hz.nominal_fz[k] = 50.0 * (u(*rng) + 1.0);
  hz.rows_per_foot = kFootRowsSloped;
  hz.UpdateLayout();
  return hz;
}

Eigen::VectorXd RandomInputs(int n, std::mt19937* rng) {
  std::uniform_real_distribution<double> u(-50.0, 50.0);
  Eigen::VectorXd U(n);
  for (int i = 0; i < n; ++i) U[i] = u(*rng);
  return U;
}

// SPEC section 6: x[k] must equal the rollout A_{k-1} ... A_0 x0 + ... (product order).
TEST(CondensedQpTest, PredictionMatchesExplicitRollout) {
  std::mt19937 rng(1);
  for (int h : {1, 2, 7, 20}) {
    const MpcHorizon hz = RandomHorizon(h, &rng);
    Eigen::MatrixXd Aqp, Bqp;
    BuildPredictionMatrices(hz, &Aqp, &Bqp);
    const Eigen::VectorXd U = RandomInputs(hz.num_inputs, &rng);
    const Eigen::VectorXd X = Aqp * hz.x0 + Bqp * U;
    // explicit rollout with the dense discrete matrices
    Eigen::VectorXd x = hz.x0;
    Eigen::MatrixXd Xs(kStateSize, h + 1);
    RolloutHorizon(hz, U, &Xs);
    for (int k = 0; k < h; ++k) {
      StateMatrix A;
      StepInputMatrix B;
      DiscreteA(hz.steps[k], &A);
      DiscreteB(hz.steps[k], &B);
      x = A * x + B * U.segment(hz.input_offset[k], B.cols());
      EXPECT_NEAR((X.segment<kStateSize>(kStateSize * k) - x).norm(), 0.0, 1e-9 * (1 + x.norm()))
          << "h " << h << " k " << k;
      EXPECT_NEAR((Xs.col(k + 1) - x).norm(), 0.0, 1e-9 * (1 + x.norm()));
    }
  }
}

// The block-recursive condensing equals H = 2 (B_qp' Q B_qp + R), g = 2 B_qp' Q (A_qp x0 - x_ref).
TEST(CondensedQpTest, EfficientCondensingMatchesNaiveProducts) {
  std::mt19937 rng(2);
  for (int h : {1, 3, 10, 25}) {
    const MpcHorizon hz = RandomHorizon(h, &rng);
    Eigen::MatrixXd Aqp, Bqp;
    BuildPredictionMatrices(hz, &Aqp, &Bqp);
    const int n = hz.num_inputs;
    Eigen::VectorXd Qbar(kStateSize * h), Rbar(n), Xref(kStateSize * h);
    Eigen::VectorXd Unom = Eigen::VectorXd::Zero(n);
    for (int k = 0; k < h; ++k) {
      Qbar.segment<kStateSize>(kStateSize * k) = hz.q;
      Xref.segment<kStateSize>(kStateSize * k) = hz.x_ref.col(k + 1);
      const SrbdStep& st = hz.steps[k];
      for (int s = 0; s < st.num_stance; ++s)
        Rbar.segment<kFootInputs>(hz.input_offset[k] + kFootInputs * s) = hz.r[st.stance_leg[s]];
      for (int s = 0; s < st.num_stance; ++s)
        Unom[hz.input_offset[k] + kFootInputs * s + kFz] = hz.nominal_fz[k];
    }
    const Eigen::MatrixXd H_naive =
        2.0 * (Bqp.transpose() * Qbar.asDiagonal() * Bqp + Eigen::MatrixXd(Rbar.asDiagonal()));
    const Eigen::VectorXd e = Aqp * hz.x0 - Xref;
    const Eigen::VectorXd g_naive =
        2.0 * Bqp.transpose() * Qbar.asDiagonal() * e - 2.0 * Rbar.cwiseProduct(Unom);
    qp::QpProblem qp(qp::QpDims{n, hz.num_rows});
    CondensedQpBuilder builder;
    builder.Allocate(h);
    builder.BuildCost(hz, &qp);
    const double scale = 1.0 + H_naive.cwiseAbs().maxCoeff();
    EXPECT_NEAR((qp.H - H_naive).cwiseAbs().maxCoeff() / scale, 0.0, 1e-12) << "h " << h;
    EXPECT_NEAR((qp.g - g_naive).cwiseAbs().maxCoeff() / (1.0 + g_naive.cwiseAbs().maxCoeff()),
                0.0, 1e-12);
    const double c_naive = e.dot(Qbar.cwiseProduct(e)) + Unom.dot(Rbar.cwiseProduct(Unom));
    EXPECT_NEAR(qp.objective_constant, c_naive, 1e-9 * (1 + c_naive));
    // the QP objective is the MPC cost
    const Eigen::VectorXd U = RandomInputs(n, &rng);
    const double f = 0.5 * U.dot(qp.H * U) + qp.g.dot(U) + qp.objective_constant;
    const double cost = HorizonCost(hz, U);
    EXPECT_NEAR(f, cost, 1e-9 * (1.0 + std::abs(cost)));
  }
}

// Generic condensing with fully random dense time-varying A_k, B_k (any structure).
TEST(CondensedQpTest, GenericCondensingMatchesRollout) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int h = 8, nx = 13;
  std::vector<Eigen::MatrixXd> A(h), B(h);
  std::vector<Eigen::VectorXd> r(h);
  for (int k = 0; k < h; ++k) {
    A[k] = Eigen::MatrixXd::Identity(nx, nx) + 0.2 * Eigen::MatrixXd::NullaryExpr(nx, nx, [&] { return u(rng); });
    const int nu = 1 + k % 4;
    B[k] = Eigen::MatrixXd::NullaryExpr(nx, nu, [&] { return u(rng); });
    r[k] = Eigen::VectorXd::Constant(nu, 0.1 + 0.05 * k);
  }
  const Eigen::VectorXd x0 = Eigen::VectorXd::NullaryExpr(nx, [&] { return u(rng); });
  const Eigen::MatrixXd xr = Eigen::MatrixXd::NullaryExpr(nx, h + 1, [&] { return u(rng); });
  const Eigen::VectorXd q = Eigen::VectorXd::NullaryExpr(nx, [&] { return 1.5 + u(rng); });
  Eigen::MatrixXd H;
  Eigen::VectorXd g;
  double c = 0.0;
  CondenseGeneric(A, B, x0, xr, q, r, &H, &g, &c);
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::VectorXd U = Eigen::VectorXd::NullaryExpr(H.rows(), [&] { return u(rng); });
    Eigen::VectorXd x = x0;
    double cost = 0.0;
    int off = 0;
    for (int k = 0; k < h; ++k) {
      const Eigen::VectorXd uk = U.segment(off, B[k].cols());
      off += B[k].cols();
      x = A[k] * x + B[k] * uk;
      const Eigen::VectorXd e = x - xr.col(k + 1);
      cost += e.dot(q.cwiseProduct(e)) + uk.dot(r[k].cwiseProduct(uk));
    }
    EXPECT_NEAR(0.5 * U.dot(H * U) + g.dot(U) + c, cost, 1e-8 * (1 + cost));
  }
}

// The stage-wise OcpQp describes the same problem: its dynamics reproduce the rollout and its
// objective equals the condensed one up to the constant sum x_ref' Q x_ref.
TEST(CondensedQpTest, SparseFormMatchesCondensedForm) {
  std::mt19937 rng(6);
  const int h = 12;
  const MpcHorizon hz = RandomHorizon(h, &rng);
  qp::OcpDims dims;
  dims.nx.assign(h + 1, 0);
  dims.nu.assign(h + 1, 0);
  dims.ng.assign(h + 1, 0);
  FillOcpDims(hz, &dims);
  qp::OcpQp ocp(dims);
  BuildOcpQp(hz, &ocp);
  const Eigen::VectorXd U = RandomInputs(hz.num_inputs, &rng);
  Eigen::MatrixXd X(kStateSize, h + 1);
  RolloutHorizon(hz, U, &X);
  double f_sparse = 0.0, ref_const = 0.0;
  Eigen::VectorXd x;  // stage state (empty at stage 0)
  for (int k = 0; k <= h; ++k) {
    const qp::OcpStage& st = ocp.stages[k];
    if (k >= 1) {
      EXPECT_NEAR((x - X.col(k).head<kReducedStateSize>()).norm(), 0.0, 1e-9 * (1 + x.norm()));
      f_sparse += 0.5 * x.dot(st.Q * x) + st.q.dot(x);
      const Eigen::VectorXd xr = hz.x_ref.col(k).head<kReducedStateSize>();
      ref_const += xr.dot(hz.q.head<kReducedStateSize>().cwiseProduct(xr));
    }
    if (k == h) break;
    const Eigen::VectorXd uk = U.segment(hz.input_offset[k], dims.nu[k]);
    f_sparse += 0.5 * uk.dot(st.R * uk) + st.r.dot(uk);
    for (int s = 0; s < hz.steps[k].num_stance; ++s)
      ref_const += hz.r[hz.steps[k].stance_leg[s]][kFz] * hz.nominal_fz[k] * hz.nominal_fz[k];
    x = (k == 0 ? Eigen::VectorXd(st.B * uk + st.b) : Eigen::VectorXd(st.A * x + st.B * uk + st.b));
    // constraint rows equal the condensed rows of the same step
    qp::QpProblem qp(qp::QpDims{hz.num_inputs, hz.num_rows});
    CondensedQpBuilder b;
    b.Allocate(h);
    b.BuildConstraints(hz, &qp);
    const Eigen::MatrixXd Dk = qp.A.block(hz.row_offset[k], hz.input_offset[k], dims.ng[k], dims.nu[k]);
    if (Dk.size() > 0) {
      EXPECT_EQ((Dk - st.D).cwiseAbs().maxCoeff(), 0.0);
    }
  }
  EXPECT_NEAR(f_sparse + ref_const, HorizonCost(hz, U), 1e-8 * (1 + HorizonCost(hz, U)));
}

}  // namespace
}  // namespace hector::mpc

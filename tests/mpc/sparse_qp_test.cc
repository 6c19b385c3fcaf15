// Tests of the stage-wise MPC QP (src/hector/mpc/sparse_qp.cc) solved by the Riccati
// interior-point solver at the MPC's riccati_tolerance (config/mpc.yaml: 1e-6), SPEC sections
// 6 and 11: the h = 50 (dt 0.03 s) standing and walking sequences of bench/mpc_bench.cc, pushed
// (amplitude 10), solve every tick with kSolved and warm starts; the reported status is honest
// (the KKT residuals of the equivalent sparse dense QP, computed here independently of the
// solver, meet the tolerance); and the first wrench agrees with the dense (condensed) solver's
// to the accuracy that tolerance implies.
#include "hector/mpc/sparse_qp.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

#include "hector/gait/contact_schedule.h"
#include "hector/mpc/force_mpc.h"
#include "hector/mpc/mpc_horizon.h"
#include "hector/qp/ocp_qp.h"
#include "hector/qp/qp_types.h"
#include "hector/qp/riccati_solver.h"

namespace hector::mpc {
namespace {

constexpr int kSequence = 120;  // ticks (0.4 s at 300 Hz), as bench/mpc_bench.cc
constexpr int kHorizon = 50;
constexpr double kDt = 0.03;
constexpr double kRiccatiTolerance = 1e-6;  // config/mpc.yaml riccati_tolerance

struct Tick {
  gait::HorizonSchedule schedule;
  FootPlan feet;
  MpcInput input;
};

// Tick i of bench/mpc_bench.cc's sequence (MakeTick there): the state drifts along a circle of
// amplitude amp, the gait phase advances at 300 Hz.
void MakeTick(int i, bool walking, double amp, Tick* t) {
  const double time = i / 300.0;
  gait::GaitConfig g;
  g.standing = !walking;
  const gait::ContactSchedule cs(g, 0.0);
  cs.FillHorizon(time, kDt, kHorizon, &t->schedule);
  const std::array<Vec3, kNumLegs> p{Vec3(0.0, 0.1, 0.0), Vec3(0.0, -0.1, 0.0)};
  const std::array<Mat3, kNumLegs> R{Mat3::Identity(), Mat3::Identity()};
  if (walking) {
    const std::array<Vec3, kNumLegs> next{Vec3(0.12, 0.1, 0.0), Vec3(0.12, -0.1, 0.0)};
    FillFootPlan(cs, time, kDt, kHorizon, p, R, next, {0.0, 0.0}, Vec3(0.24, 0.0, 0.0), 0.0,
                 &t->feet);
    t->input.command.walking = true;
    t->input.command.vx = 0.3;
  } else {
    t->feet.SetFixed(p, R, kHorizon);
  }
  const double s = std::sin(2.0 * M_PI * i / kSequence), c = std::cos(2.0 * M_PI * i / kSequence);
  StateVector& x = t->input.x0;
  x.setZero();
  x[kPx] = 0.01 * amp * s;
  x[kPy] = -0.008 * amp * c;
  x[kPz] = 0.46 - 0.005 * amp * s;
  x[kRoll] = 0.03 * amp * c;
  x[kPitch] = -0.04 * amp * s;
  x[kYaw] = 0.05 * amp * c;
  x[kVx] = 0.05 * amp * c + (walking ? 0.3 : 0.0);
  x[kVy] = -0.04 * amp * s;
  x[kWx] = 0.05 * amp * s;
  x[kWy] = -0.03 * amp * c;
  x[kOne] = 1.0;
  t->input.setpoint.p_W = Vec3(0.0, 0.0, 0.46);
  t->input.schedule = &t->schedule;
  t->input.feet = &t->feet;
}

MpcConfig SequenceConfig(const char* solver) {
  MpcConfig config;
  config.horizon = kHorizon;
  config.dt = kDt;
  config.solver = solver;
  config.riccati_tolerance = kRiccatiTolerance;
  return config;
}

// The OCP as one sparse dense QP: z = [u_0; x_0; u_1; x_1; ...], rows: per stage its general
// rows, then the dynamics rows A x_k + B u_k - x_{k+1} = -b_k (multipliers pi_k).
struct DenseOcp {
  qp::QpProblem p;
  std::vector<int> oz, og, od;
};

DenseOcp ToDense(const qp::OcpQp& ocp) {
  const qp::OcpDims& d = ocp.dims;
  DenseOcp out;
  int n = 0, m = 0;
  for (int k = 0; k <= d.N; ++k) {
    out.oz.push_back(n);
    n += d.nu[k] + d.nx[k];
  }
  for (int k = 0; k <= d.N; ++k) {
    out.og.push_back(m);
    m += d.ng[k];
    out.od.push_back(m);
    if (k < d.N) m += d.nx[k + 1];
  }
  out.p = qp::QpProblem(qp::QpDims{n, m});
  qp::QpProblem& p = out.p;
  for (int k = 0; k <= d.N; ++k) {
    const qp::OcpStage& s = ocp.stages[k];
    const int nu = d.nu[k], nx = d.nx[k], o = out.oz[k];
    p.H.block(o, o, nu, nu) = s.R;
    p.H.block(o, o + nu, nu, nx) = s.S;
    p.H.block(o + nu, o, nx, nu) = s.S.transpose();
    p.H.block(o + nu, o + nu, nx, nx) = s.Q;
    p.g.segment(o, nu) = s.r;
    p.g.segment(o + nu, nx) = s.q;
    p.lb.segment(o, nu) = s.lbu;
    p.ub.segment(o, nu) = s.ubu;
    p.lb.segment(o + nu, nx) = s.lbx;
    p.ub.segment(o + nu, nx) = s.ubx;
    p.A.block(out.og[k], o, d.ng[k], nu) = s.D;
    p.A.block(out.og[k], o + nu, d.ng[k], nx) = s.C;
    p.lbA.segment(out.og[k], d.ng[k]) = s.lg;
    p.ubA.segment(out.og[k], d.ng[k]) = s.ug;
    if (k < d.N) {
      const int nx1 = d.nx[k + 1], r = out.od[k], o1 = out.oz[k + 1] + d.nu[k + 1];
      p.A.block(r, o, nx1, nu) = s.B;
      p.A.block(r, o + nu, nx1, nx) = s.A;
      p.A.block(r, o1, nx1, nx1) = -Eigen::MatrixXd::Identity(nx1, nx1);
      p.lbA.segment(r, nx1) = -s.b;
      p.ubA.segment(r, nx1) = -s.b;
    }
  }
  return out;
}

qp::QpSolution ToDenseSolution(const DenseOcp& dq, const qp::OcpQp& ocp,
                               const qp::OcpSolution& s) {
  const qp::OcpDims& d = ocp.dims;
  qp::QpSolution out(dq.p.dims());
  for (int k = 0; k <= d.N; ++k) {
    const int o = dq.oz[k], nu = d.nu[k], nx = d.nx[k];
    out.x.segment(o, nu) = s.u[k];
    out.x.segment(o + nu, nx) = s.x[k];
    out.y_bound.segment(o, nu) = s.y_u[k];
    out.y_bound.segment(o + nu, nx) = s.y_x[k];
    out.y_constraint.segment(dq.og[k], d.ng[k]) = s.y_g[k];
    if (k < d.N) out.y_constraint.segment(dq.od[k], d.nx[k + 1]) = s.pi[k];
  }
  return out;
}

class PushedSequence : public ::testing::TestWithParam<bool> {};

// Every tick of the pushed h = 50 sequence solves (kSolved, warm-started from the previous
// tick as ForceMpc does) and, every 10th tick, the KKT residuals of the dense equivalent meet
// the tolerance the solver was given.
TEST_P(PushedSequence, RiccatiSolvesEveryTickWithinTolerance) {
  const bool walking = GetParam();
  const MpcConfig config = SequenceConfig("riccati");
  SrbdParams params;
  ResolveSrbdParams(SrbdParams{}, config, &params);
  MpcHorizon hz;
  hz.Allocate(kHorizon);
  qp::OcpDims dims;
  dims.nx.assign(kHorizon + 1, 0);
  dims.nu.assign(kHorizon + 1, 0);
  dims.ng.assign(kHorizon + 1, 0);
  qp::QpOptions options;
  options.primal_tolerance = options.dual_tolerance = options.complementarity_tolerance =
      kRiccatiTolerance;
  options.max_iterations = 0;
  qp::RiccatiSolver solver;
  bool have_solution = false;
  Tick tick;
  for (int i = 0; i < kSequence; ++i) {
    MakeTick(i, walking, 10.0, &tick);
    BuildHorizon(params, config, tick.input, &hz);
    FillOcpDims(hz, &dims);
    if (i == 0 || !(dims == solver.ocp_dims())) {
      solver.SetupOcp(dims, options);
      have_solution = false;
    }
    qp::OcpQp ocp(dims);
    BuildOcpQp(hz, &ocp);
    qp::OcpSolution sol(dims);
    solver.options().warm_start = have_solution;
    const qp::QpStatus status = solver.SolveOcp(ocp, &sol);
    ASSERT_EQ(status, qp::QpStatus::kSolved)
        << "tick " << i << " " << qp::StatusName(status) << " iterations "
        << sol.info.iterations;
    have_solution = true;
    EXPECT_LE(sol.info.primal_residual, kRiccatiTolerance) << "tick " << i;
    EXPECT_LE(sol.info.dual_residual, kRiccatiTolerance) << "tick " << i;
    EXPECT_LE(sol.info.complementarity, kRiccatiTolerance) << "tick " << i;
    if (i % 10 == 0) {
      const DenseOcp dq = ToDense(ocp);
      const qp::KktResiduals kkt = qp::ComputeKkt(dq.p, ToDenseSolution(dq, ocp, sol));
      EXPECT_LE(kkt.primal, kRiccatiTolerance) << "tick " << i;
      EXPECT_LE(kkt.dual, kRiccatiTolerance) << "tick " << i;
      EXPECT_LE(kkt.complementarity, kRiccatiTolerance) << "tick " << i;
    }
  }
}

// ForceMpc with riccati at riccati_tolerance and with the dense solver at qp_tolerance (1e-9)
// give the same first wrench along the pushed sequence (every 10th tick compared, both warm
// started). Observed: 1.2e-4 (standing, tick 70: F_z 140.456 against 140.473 N) and 6.9e-6
// (walking) of the largest entry; the bound is 1e-3 (0.15 N on a 150 N force), the one
// force_mpc_test.cc uses for pushed states: scaled KKT residuals of 1e-6 leave the weakly
// weighted input directions (R ~ 1e-3) free by that much.
TEST_P(PushedSequence, RiccatiFirstWrenchMatchesDense) {
  const bool walking = GetParam();
  ForceMpc dense, riccati;
  dense.Setup(SequenceConfig("dense"), SrbdParams{});
  riccati.Setup(SequenceConfig("riccati"), SrbdParams{});
  Tick tick;
  double worst = 0.0;
  for (int i = 0; i < kSequence; ++i) {
    MakeTick(i, walking, 10.0, &tick);
    ASSERT_EQ(riccati.Update(tick.input), MpcStatus::kSolved)
        << "tick " << i << " " << qp::StatusName(riccati.qp_status());
    if (i % 10 != 0) continue;
    ASSERT_EQ(dense.Update(tick.input), MpcStatus::kSolved)
        << "tick " << i << " " << qp::StatusName(dense.qp_status());
    const WrenchVector d = dense.plan().wrench_W, r = riccati.plan().wrench_W;
    const double scale = std::max(1.0, d.cwiseAbs().maxCoeff());
    const double diff = (d - r).cwiseAbs().maxCoeff() / scale;
    worst = std::max(worst, diff);
    EXPECT_LE(diff, 1e-3) << "tick " << i << "\n" << d.transpose() << "\n" << r.transpose();
  }
  std::printf("%s pushed h50: worst first-wrench difference %.2e (relative)\n",
              walking ? "walking" : "standing", worst);
}

INSTANTIATE_TEST_SUITE_P(StandingWalking, PushedSequence, ::testing::Bool(),
                         [](const ::testing::TestParamInfo<bool>& param_info) {
                           return param_info.param ? "Walking" : "Standing";
                         });

}  // namespace
}  // namespace hector::mpc

// Tests of the stage-wise MPC QP (src/hector/mpc/sparse_qp.cc) solved by the Riccati
// interior-point solver at the MPC's riccati_tolerance (config/mpc.yaml: 1e-5), SPEC sections
// 6 and 11: the h = 50 (dt 0.03 s) standing and walking sequences of bench/mpc_bench.cc, pushed
// (amplitude 10), solve every tick with kSolved and warm starts; the reported status is honest
// (the KKT residuals of the equivalent sparse dense QP, qp::OcpToQp, computed outside the
// solver, meet the tolerance); and the first wrench agrees with the dense (condensed) solver's
// to the accuracy that tolerance implies. The warm start across stance patterns
// (OcpWarmStart): the foot-indexed mapping, and on the walking sequence fewer iterations on
// the ticks where a stance boundary moves than the per-pattern iterate ForceMpc used before.
#include "hector/mpc/sparse_qp.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "common/alloc_counter.h"
#include "hector/gait/contact_schedule.h"
#include "hector/mpc/condensed_qp.h"
#include "hector/mpc/force_mpc.h"
#include "hector/mpc/mpc_horizon.h"
#include "hector/qp/ocp_qp.h"
#include "hector/qp/qp_types.h"
#include "hector/qp/riccati_solver.h"
#include "mpc/mpc_test_util.h"

namespace hector::mpc {
namespace {

constexpr int kSequence = 120;  // ticks (0.4 s at 300 Hz), as bench/mpc_bench.cc
constexpr int kHorizon = 50;
constexpr double kDt = 0.03;
constexpr double kRiccatiTolerance = 1e-5;  // config/mpc.yaml riccati_tolerance

using Tick = test::SequenceTick;

// Tick i of bench/mpc_bench.cc's sequence (test::MakeSequenceTick).
void MakeTick(int i, bool walking, double amp, Tick* t) {
  test::MakeSequenceTick(i, kSequence, kHorizon, kDt, walking, amp, t);
}

MpcConfig SequenceConfig(const char* solver) {
  MpcConfig config;
  config.horizon = kHorizon;
  config.dt = kDt;
  config.solver = *EnumFromName<MpcSolver>(solver);
  config.riccati_tolerance = kRiccatiTolerance;
  return config;
}

// The OCP as one sparse dense QP (qp::OcpToQp): z = [u_0; x_0; u_1; x_1; ...], rows: per stage
// its general rows, then the dynamics rows A x_k + B u_k - x_{k+1} = -b_k (multipliers pi_k).
struct DenseOcp {
  qp::QpProblem p;
};

DenseOcp ToDense(const qp::OcpQp& ocp) { return DenseOcp{qp::OcpToQp(ocp)}; }

qp::QpSolution ToDenseSolution(const DenseOcp& dq, const qp::OcpSolution& s) {
  qp::QpSolution out(dq.p.dims());
  qp::OcpSolutionToQp(s, &out);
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
    const qp::QpStatus status = solver.SolveOcp(ocp, have_solution, &sol);
    ASSERT_EQ(status, qp::QpStatus::kSolved)
        << "tick " << i << " " << qp::StatusName(status) << " iterations "
        << sol.info.iterations;
    have_solution = true;
    EXPECT_LE(sol.info.primal_residual, kRiccatiTolerance) << "tick " << i;
    EXPECT_LE(sol.info.dual_residual, kRiccatiTolerance) << "tick " << i;
    EXPECT_LE(sol.info.complementarity, kRiccatiTolerance) << "tick " << i;
    if (i % 10 == 0) {
      const DenseOcp dq = ToDense(ocp);
      const qp::KktResiduals kkt = qp::ComputeKkt(dq.p, ToDenseSolution(dq, sol));
      EXPECT_LE(kkt.primal, kRiccatiTolerance) << "tick " << i;
      EXPECT_LE(kkt.dual, kRiccatiTolerance) << "tick " << i;
      EXPECT_LE(kkt.complementarity, kRiccatiTolerance) << "tick " << i;
    }
  }
}

// ForceMpc with riccati at riccati_tolerance and with the dense solver at qp_tolerance (1e-9)
// give the same first wrench along the pushed sequence (every 10th tick compared, both warm
// started). Observed at 1e-5: 3.6e-4 standing and 4.7e-4 walking of the largest entry (at
// 1e-6: 1.2e-4, standing tick 70: F_z 140.456 against 140.473 N, and 6.9e-6); the bound is
// 1e-3 (0.15 N on a 150 N force), the one force_mpc_test.cc uses for pushed states: scaled
// KKT residuals of 1e-5 leave the weakly weighted input directions (R ~ 1e-3) free by that
// much.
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

// Walking pushed h = 50 sequence solved twice along the ticks: "own" warm-starts one solver
// from its own last iterate (the sequence is all single stance, so every tick has the same
// stage sizes and one solver: ForceMpc's behaviour before OcpWarmStart, feet swapped at the
// steps whose stance leg changed), "mapped" seeds every solve with the previous tick's solution
// mapped foot by foot (MapWarmStart + SetOcpWarmStart). On the ticks where a stance boundary
// moves (layout changed, step 0 unchanged) the mapped start needs fewer iterations. Observed:
// 38 switch ticks, own 573 iterations (max 23), mapped 364 (max 15).
TEST(SparseWarmStartTest, MappedStartBeatsStaleIterateOnContactSwitches) {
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
  qp::RiccatiSolver own, mapped;
  OcpWarmStart ws;
  ws.Allocate(kHorizon);
  int switches = 0, own_sum = 0, mapped_sum = 0, own_max = 0, mapped_max = 0;
  Tick tick;
  for (int pass = 0; pass < 2; ++pass) {
    for (int i = 0; i < kSequence; ++i) {
      MakeTick(i, true, 10.0, &tick);
      BuildHorizon(params, config, tick.input, &hz);
      FillOcpDims(hz, &dims);
      if (pass == 0 && i == 0) {
        own.SetupOcp(dims, options);
        mapped.SetupOcp(dims, options);
      }
      ASSERT_EQ(dims, own.ocp_dims()) << "the walking sequence changed the stage sizes";
      qp::OcpQp ocp(dims);
      BuildOcpQp(hz, &ocp);
      const bool first = pass == 0 && i == 0;
      const bool changed = !first && !SameStanceLayout(hz, ws);
      const bool touchdown = !first && !SameFirstStance(hz, ws);
      qp::OcpSolution sol_own(dims), sol_mapped(dims);
      ASSERT_EQ(own.SolveOcp(ocp, !first, &sol_own), qp::QpStatus::kSolved) << "own tick " << i;
      if (!first) {
        MapWarmStart(hz, ws, &sol_mapped);
        mapped.SetOcpWarmStart(sol_mapped);
      }
      ASSERT_EQ(mapped.SolveOcp(ocp, !first, &sol_mapped), qp::QpStatus::kSolved)
          << "mapped tick " << i;
      StoreWarmStart(hz, sol_mapped, &ws);
      EXPECT_NEAR(sol_own.info.objective, sol_mapped.info.objective,
                  1e-4 * std::max(1.0, std::abs(sol_own.info.objective)))
          << "tick " << i;
      if (pass == 1 && changed && !touchdown) {
        ++switches;
        own_sum += sol_own.info.iterations;
        mapped_sum += sol_mapped.info.iterations;
        own_max = std::max(own_max, sol_own.info.iterations);
        mapped_max = std::max(mapped_max, sol_mapped.info.iterations);
      }
    }
  }
  std::printf("walking pushed h50: %d switch ticks, iterations own %d (max %d), mapped %d "
              "(max %d)\n",
              switches, own_sum, own_max, mapped_sum, mapped_max);
  EXPECT_GE(switches, kSequence / 4);
  EXPECT_LT(mapped_sum, 0.75 * own_sum);
  EXPECT_LT(mapped_max, own_max);
}

// The mapping onto a new layout: same leg in stance keeps its inputs and multipliers, a leg
// newly in stance takes its own neighbouring step's values (else the nominal split with zero
// multipliers), states and costates are copied; Store + Map on the same layout is the
// identity.
TEST(SparseWarmStartTest, MapsByFoot) {
  constexpr int h = 4;
  MpcHorizon hz;
  hz.Allocate(h);
  hz.horizon = h;
  hz.rows_per_foot = kFootRowsFlat;
  // previous layout: step 0 L, 1 L, 2 R, 3 both
  const std::array<std::array<int, 2>, h> before{{{1, 0}, {1, 0}, {0, 1}, {1, 1}}};
  // new layout: step 0 L (kept), 1 R (new, R in stance at step 2 before), 2 both (R kept, L
  // new: in stance at step 3 before, preferred over step 1), 3 L (kept, R dropped)
  const std::array<std::array<int, 2>, h> after{{{1, 0}, {0, 1}, {1, 1}, {1, 0}}};
  auto set_layout = [&](const std::array<std::array<int, 2>, h>& lay) {
    for (int k = 0; k < h; ++k) {
      SrbdStep& st = hz.steps[k];
      st.num_stance = 0;
      for (int leg = 0; leg < kNumLegs; ++leg)
        if (lay[k][leg]) st.stance_leg[st.num_stance++] = leg;
      hz.nominal_fz[k] = 100.0 * (k + 1);
    }
  };
  auto make_dims = [&]() {
    qp::OcpDims d;
    d.nx.assign(h + 1, 0);
    d.nu.assign(h + 1, 0);
    d.ng.assign(h + 1, 0);
    FillOcpDims(hz, &d);
    return d;
  };
  set_layout(before);
  const qp::OcpDims d0 = make_dims();
  qp::OcpSolution prev(d0);
  // value code: 1000 k + 100 leg + entry (+ 50 for y_u, + 500 for y_g)
  for (int k = 0; k < h; ++k) {
    const SrbdStep& st = hz.steps[k];
    for (int s = 0; s < st.num_stance; ++s) {
      const int leg = st.stance_leg[s];
      for (int j = 0; j < kFootInputs; ++j) {
        prev.u[k][kFootInputs * s + j] = 1000 * k + 100 * leg + j;
        prev.y_u[k][kFootInputs * s + j] = 1000 * k + 100 * leg + j + 50;
      }
      for (int j = 0; j < kFootRowsFlat; ++j)
        prev.y_g[k][kFootRowsFlat * s + j] = -(1000 * k + 100 * leg + j + 500);
    }
    prev.pi[k].setConstant(-k - 0.5);
  }
  for (int k = 1; k <= h; ++k) prev.x[k].setConstant(k + 0.25);
  OcpWarmStart ws;
  ws.Allocate(h);
  EXPECT_FALSE(ws.valid);
  StoreWarmStart(hz, prev, &ws);
  ASSERT_TRUE(ws.valid);
  EXPECT_TRUE(SameStanceLayout(hz, ws));
  EXPECT_TRUE(SameFirstStance(hz, ws));
  // identity on the same layout
  qp::OcpSolution same(d0);
  MapWarmStart(hz, ws, &same);
  for (int k = 0; k <= h; ++k) {
    EXPECT_EQ(same.u[k], prev.u[k]) << k;
    EXPECT_EQ(same.y_u[k], prev.y_u[k]) << k;
    EXPECT_EQ(same.y_g[k], prev.y_g[k]) << k;
    EXPECT_EQ(same.x[k], prev.x[k]) << k;
    if (k < h) {
      EXPECT_EQ(same.pi[k], prev.pi[k]) << k;
    }
  }
  // new layout
  set_layout(after);
  EXPECT_FALSE(SameStanceLayout(hz, ws));
  EXPECT_TRUE(SameFirstStance(hz, ws));
  const qp::OcpDims d1 = make_dims();
  qp::OcpSolution guess(d1);
  MapWarmStart(hz, ws, &guess);
  auto expect_foot = [&](int k, int s, int from_k, int leg) {
    for (int j = 0; j < kFootInputs; ++j) {
      EXPECT_EQ(guess.u[k][kFootInputs * s + j], 1000 * from_k + 100 * leg + j) << k << s;
      EXPECT_EQ(guess.y_u[k][kFootInputs * s + j], 1000 * from_k + 100 * leg + j + 50);
    }
    for (int j = 0; j < kFootRowsFlat; ++j)
      EXPECT_EQ(guess.y_g[k][kFootRowsFlat * s + j], -(1000 * from_k + 100 * leg + j + 500));
  };
  expect_foot(0, 0, 0, 0);  // L stays
  expect_foot(1, 0, 2, 1);  // R newly in stance at 1, in stance at 2 before
  expect_foot(2, 1, 2, 1);  // R stays (slot 1: L is slot 0)
  expect_foot(3, 0, 3, 0);  // L stays, R dropped
  expect_foot(2, 0, 3, 0);  // L newly in stance at 2: the k + 1 neighbour first
  for (int k = 0; k < h; ++k) EXPECT_EQ(guess.pi[k], prev.pi[k]) << k;
  for (int k = 1; k <= h; ++k) EXPECT_EQ(guess.x[k], prev.x[k]) << k;

  // no neighbour in stance: nominal split, zero multipliers
  const std::array<std::array<int, 2>, h> far{{{1, 1}, {1, 0}, {0, 1}, {1, 1}}};
  set_layout(far);
  EXPECT_FALSE(SameFirstStance(hz, ws));
  const qp::OcpDims d2 = make_dims();
  qp::OcpSolution nominal(d2);
  nominal.u[0].setConstant(7.0);
  nominal.y_u[0].setConstant(7.0);
  nominal.y_g[0].setConstant(7.0);
  MapWarmStart(hz, ws, &nominal);
  // step 0: R newly in stance, not in stance at step 1 before -> nominal (slot 1)
  for (int j = 0; j < kFootInputs; ++j) {
    EXPECT_EQ(nominal.u[0][kFootInputs + j], j == kFz ? hz.nominal_fz[0] : 0.0) << j;
    EXPECT_EQ(nominal.y_u[0][kFootInputs + j], 0.0) << j;
  }
  EXPECT_TRUE(nominal.y_g[0].tail(kFootRowsFlat).isZero());
  EXPECT_EQ(nominal.u[0][0], 0.0);  // L at step 0 copied (value 1000 * 0 + 0 + 0)
}

// ForceMpc on the walking pushed h = 50 sequence: every tick kSolved, and once every pattern has
// been seen, no heap allocation although the warm start is mapped across patterns.
TEST(SparseWarmStartTest, ForceMpcWalkingSolvesEveryTickWithoutAllocation) {
  ForceMpc mpc;
  mpc.Setup(SequenceConfig("riccati"), SrbdParams{});
  std::vector<Tick> ticks(kSequence);
  for (int i = 0; i < kSequence; ++i) MakeTick(i, true, 10.0, &ticks[i]);
  for (int i = 0; i < kSequence; ++i)
    ASSERT_EQ(mpc.Update(ticks[i].input), MpcStatus::kSolved) << "tick " << i;
  std::int64_t count = 0;
  int max_iterations = 0;
  {
    hector::test::AllocCounter counter;
    for (int i = 0; i < kSequence; ++i) {
      if (mpc.Update(ticks[i].input) != MpcStatus::kSolved) break;
      max_iterations = std::max(max_iterations, mpc.qp_iterations());
    }
    count = counter.count();
  }
  EXPECT_EQ(mpc.status(), MpcStatus::kSolved) << qp::StatusName(mpc.qp_status());
  EXPECT_EQ(mpc.failures(), 0);
  EXPECT_EQ(count, 0);
  std::printf("ForceMpc walking pushed h50: max iterations per tick %d\n", max_iterations);
  EXPECT_LE(max_iterations, 18);  // observed 15 (cold starts at touchdown); before: 22
}

// OcpStageKernels() covers every stage of the MPC's stage-wise QP but the last (nu = 0,
// nx1 = 0), standing and walking, and the compiled kernels reach the generic ones' solution
// (to rounding: the fixed-size products sum in another order), cold and warm.
TEST_P(PushedSequence, StageKernelsCoverTheMpcAndMatchTheGenericOnes) {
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
  qp::RiccatiSolver fixed(OcpStageKernels()), generic;
  Tick tick;
  for (int i = 0; i < kSequence; i += 17) {
    MakeTick(i, walking, 10.0, &tick);
    BuildHorizon(params, config, tick.input, &hz);
    FillOcpDims(hz, &dims);
    fixed.SetupOcp(dims, options);
    generic.SetupOcp(dims, options);
    EXPECT_EQ(fixed.fixed_stage_count(), kHorizon) << "tick " << i;
    EXPECT_EQ(generic.fixed_stage_count(), 0);
    qp::OcpQp ocp(dims);
    BuildOcpQp(hz, &ocp);
    for (const bool warm : {false, true}) {
      qp::OcpSolution a(dims), b(dims);
      ASSERT_EQ(fixed.SolveOcp(ocp, warm, &a), qp::QpStatus::kSolved) << "tick " << i;
      ASSERT_EQ(generic.SolveOcp(ocp, warm, &b), qp::QpStatus::kSolved) << "tick " << i;
      EXPECT_LE(std::abs(a.info.iterations - b.info.iterations), 1)
          << "tick " << i << " warm " << warm;
      for (int k = 0; k < kHorizon; ++k) {
        if (b.u[k].size() == 0) continue;
        // forces of 10-250 N: agreement to the solver's tolerance (1e-5 relative)
        const double scale = std::max(1.0, b.u[k].lpNorm<Eigen::Infinity>());
        EXPECT_LE((a.u[k] - b.u[k]).lpNorm<Eigen::Infinity>(), 1e-5 * scale)
            << "tick " << i << " stage " << k << " warm " << warm;
      }
    }
  }
}

// OcpCostOffset: the OCP objective plus the offset equals the condensed QP's objective without
// its constant (what the condensed dump holds) at the same inputs (the zero inputs, the OCP's
// optimum and a random point).
TEST_P(PushedSequence, OcpCostOffsetMatchesTheCondensedObjective) {
  const bool walking = GetParam();
  const MpcConfig config = SequenceConfig("riccati");
  SrbdParams params;
  ResolveSrbdParams(SrbdParams{}, config, &params);
  MpcHorizon hz;
  hz.Allocate(kHorizon);
  Tick tick;
  MakeTick(30, walking, 10.0, &tick);
  BuildHorizon(params, config, tick.input, &hz);
  qp::OcpDims dims;
  dims.nx.assign(kHorizon + 1, 0);
  dims.nu.assign(kHorizon + 1, 0);
  dims.ng.assign(kHorizon + 1, 0);
  FillOcpDims(hz, &dims);
  qp::OcpQp ocp(dims);
  BuildOcpQp(hz, &ocp);
  ocp.objective_constant = OcpCostOffset(ocp);
  const qp::QpProblem sparse = qp::OcpToQp(ocp);
  CondensedQpBuilder condenser;
  condenser.Allocate(kHorizon);
  qp::QpProblem condensed(qp::QpDims{hz.num_inputs, hz.num_rows});
  condenser.BuildConstraints(hz, &condensed);
  condenser.BuildCost(hz, &condensed);
  EXPECT_NEAR(condensed.objective_constant, HorizonCost(hz, Eigen::VectorXd::Zero(hz.num_inputs)),
              1e-9 * condensed.objective_constant);
  condensed.objective_constant = 0.0;  // as the dense dump format writes it
  // z of the sparse form from inputs U: the states by rollout
  auto sparse_point = [&](const Eigen::VectorXd& U) {
    Eigen::MatrixXd X;
    X.setZero(kStateSize, kHorizon + 1);
    RolloutHorizon(hz, U, &X);
    Eigen::VectorXd z = Eigen::VectorXd::Zero(sparse.dims().n);
    int o = 0;
    for (int k = 0; k <= kHorizon; ++k) {
      z.segment(o, dims.nu[k]) = U.segment(k < kHorizon ? hz.input_offset[k] : 0, dims.nu[k]);
      o += dims.nu[k];
      z.segment(o, dims.nx[k]) = X.col(k).head(dims.nx[k]);
      o += dims.nx[k];
    }
    return z;
  };
  qp::RiccatiSolver solver(OcpStageKernels());
  solver.SetupOcp(dims, qp::QpOptions{});
  qp::OcpSolution sol(dims);
  ASSERT_EQ(solver.SolveOcp(ocp, false, &sol), qp::QpStatus::kSolved);
  Eigen::VectorXd optimum(hz.num_inputs);
  for (int k = 0; k < kHorizon; ++k) optimum.segment(hz.input_offset[k], dims.nu[k]) = sol.u[k];
  std::mt19937 rng(5);
  std::normal_distribution<double> normal(0.0, 20.0);
  Eigen::VectorXd random(hz.num_inputs);
  for (int i = 0; i < random.size(); ++i) random(i) = normal(rng);
  for (const Eigen::VectorXd& U :
       {Eigen::VectorXd(Eigen::VectorXd::Zero(hz.num_inputs)), optimum, random}) {
    const double f_condensed = qp::Objective(condensed, U);
    const double f_sparse = qp::Objective(sparse, sparse_point(U));
    EXPECT_NEAR(f_sparse, f_condensed, 1e-9 * std::max(1.0, std::abs(HorizonCost(hz, U))));
  }
  EXPECT_NEAR(sol.info.objective, qp::Objective(condensed, optimum),
              1e-9 * std::max(1.0, std::abs(sol.info.objective)));
}

INSTANTIATE_TEST_SUITE_P(StandingWalking, PushedSequence, ::testing::Bool(),
                         [](const ::testing::TestParamInfo<bool>& param_info) {
                           return param_info.param ? "Walking" : "Standing";
                         });

}  // namespace
}  // namespace hector::mpc

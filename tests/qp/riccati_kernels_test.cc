// Tests of the Riccati solver's stage kernels compiled for fixed stage shapes
// (qp/riccati_kernels.h): a solver given kernels for some shapes uses them on exactly the
// stages of those shapes (a size of -1 matching any), and reaches the solution of the generic
// kernels (to rounding: fixed-size products sum in another order), cold and warm, with dense
// and sparse stage data. This file instantiates the kernels, so it is compiled with -ffp-contract=off as
// the header requires (tests/qp/CMakeLists.txt).
#include "hector/qp/riccati_kernels.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

#include "hector/qp/ocp_qp.h"
#include "hector/qp/riccati_solver.h"

namespace hector::qp {
namespace {

using Kernels = RiccatiSolver::StageKernels;

// a feasible random OCP of N stages: nx[0] = 0, then nx states; nu inputs except at N; input
// boxes and ng general rows per stage around a dynamically consistent reference; a fraction
// `zero` of the dynamics and row entries exactly 0
OcpQp RandomOcp(int N, int nx, int nu, int ng, double zero, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  OcpDims d;
  d.N = N;
  for (int k = 0; k <= N; ++k) {
    d.nx.push_back(k == 0 ? 0 : nx);
    d.nu.push_back(k < N ? nu : 0);
    d.ng.push_back(k < N ? ng : 0);
  }
  OcpQp ocp(d);
  auto fill = [&](Eigen::MatrixXd* m, double scale) {
    for (Eigen::Index i = 0; i < m->size(); ++i) {
      m->data()[i] = uni(rng) < zero ? 0.0 : scale * normal(rng);
    }
  };
  Eigen::VectorXd x = Eigen::VectorXd::Zero(0);
  for (int k = 0; k <= N; ++k) {
    OcpStage& s = ocp.stages[k];
    const Eigen::VectorXd u = Eigen::VectorXd::NullaryExpr(d.nu[k], [&] { return 0.3 * normal(rng); });
    if (k > 0) {
      s.Q = Eigen::MatrixXd::Identity(nx, nx) * (1.0 + uni(rng));
      s.q = Eigen::VectorXd::NullaryExpr(nx, [&] { return normal(rng); });
    }
    s.R = Eigen::MatrixXd::Identity(d.nu[k], d.nu[k]) * 0.1;
    s.r = Eigen::VectorXd::NullaryExpr(d.nu[k], [&] { return normal(rng); });
    s.lbu = u.array() - 0.2;
    s.ubu = u.array() + 0.2;
    fill(&s.D, 1.0);
    if (d.nx[k] > 0) fill(&s.C, 1.0);
    const Eigen::VectorXd g = s.C * x + s.D * u;
    s.lg = g.array() - 0.1;
    s.ug = g.array() + 0.5;
    if (k < N) {
      fill(&s.A, 0.3);
      if (d.nx[k] > 0) s.A += Eigen::MatrixXd::Identity(nx, nx);
      fill(&s.B, 0.5);
      s.b = Eigen::VectorXd::NullaryExpr(nx, [&] { return 0.1 * normal(rng); });
      x = s.A * x + s.B * u + s.b;
    }
  }
  return ocp;
}

// the two solvers reach the same solution: both solved, iterations within one, the stage
// solutions to 1e-9 of their scale (fixed-size products sum in another order than the runtime-
// size loops, so the iterates agree to rounding, not bit for bit)
void ExpectSameSolve(const OcpQp& ocp, RiccatiSolver* a, RiccatiSolver* b) {
  for (const bool warm : {false, true, true}) {
    OcpSolution sa(ocp.dims), sb(ocp.dims);
    ASSERT_EQ(a->SolveOcp(ocp, warm, &sa), QpStatus::kSolved);
    ASSERT_EQ(b->SolveOcp(ocp, warm, &sb), QpStatus::kSolved);
    EXPECT_LE(std::abs(sa.info.iterations - sb.info.iterations), 1) << "warm " << warm;
    EXPECT_NEAR(sa.info.objective, sb.info.objective,
                1e-9 * std::max(1.0, std::abs(sa.info.objective)))
        << "warm " << warm;
    for (int k = 0; k <= ocp.dims.N; ++k) {
      const double su = std::max(1.0, sa.u[k].size() > 0 ? sa.u[k].lpNorm<Eigen::Infinity>() : 0.0);
      const double sx = std::max(1.0, sa.x[k].size() > 0 ? sa.x[k].lpNorm<Eigen::Infinity>() : 0.0);
      if (sa.u[k].size() > 0) {
        EXPECT_LE((sa.u[k] - sb.u[k]).lpNorm<Eigen::Infinity>(), 1e-9 * su) << "stage " << k;
      }
      if (sa.x[k].size() > 0) {
        EXPECT_LE((sa.x[k] - sb.x[k]).lpNorm<Eigen::Infinity>(), 1e-9 * sx) << "stage " << k;
      }
    }
  }
}

TEST(RiccatiKernelsTest, ShapesSelectTheirStages) {
  const OcpQp ocp = RandomOcp(8, 4, 3, 2, 0.0, 1);
  const Kernels k = Kernels::For<3, 4, 4>();
  EXPECT_EQ(k.nu(), 3);
  EXPECT_EQ(k.nx(), 4);
  EXPECT_EQ(k.nx1(), 4);
  // middle stages only (k = 1..N-1), then also the first (nx = 0), then any stage with nx1 = 4
  // through a wildcard: every stage but the last
  const std::array<Kernels, 1> middle = {k};
  const std::array<Kernels, 2> middle_first = {k, Kernels::For<3, 0, 4>()};
  const std::array<Kernels, 1> wildcard = {Kernels::For<-1, -1, 4>()};
  RiccatiSolver generic, a(middle), b(middle_first), c(wildcard);
  for (RiccatiSolver* s : {&generic, &a, &b, &c}) s->SetupOcp(ocp.dims, QpOptions{});
  EXPECT_EQ(generic.fixed_stage_count(), 0);
  EXPECT_EQ(a.fixed_stage_count(), 7);
  EXPECT_EQ(b.fixed_stage_count(), 8);
  EXPECT_EQ(c.fixed_stage_count(), 8);
  ExpectSameSolve(ocp, &generic, &a);
  ExpectSameSolve(ocp, &generic, &b);
}

// sparse stage data (the kernels follow the zero pattern) and a stage wide enough for the
// dense G' Sigma G update (nv >= 32)
TEST(RiccatiKernelsTest, FixedEqualsGenericOnSparseAndWideStages) {
  const OcpQp sparse = RandomOcp(10, 6, 4, 5, 0.6, 2);
  const std::array<Kernels, 2> sparse_kernels = {Kernels::For<4, 6, 6>(), Kernels::For<4, 0, 6>()};
  RiccatiSolver generic, fixed(sparse_kernels);
  generic.SetupOcp(sparse.dims, QpOptions{});
  fixed.SetupOcp(sparse.dims, QpOptions{});
  EXPECT_EQ(fixed.fixed_stage_count(), 10);
  ExpectSameSolve(sparse, &generic, &fixed);

  const OcpQp wide = RandomOcp(3, 20, 14, 10, 0.0, 3);
  const std::array<Kernels, 1> wide_kernels = {Kernels::For<14, 20, 20>()};
  RiccatiSolver generic_wide, fixed_wide(wide_kernels);
  generic_wide.SetupOcp(wide.dims, QpOptions{});
  fixed_wide.SetupOcp(wide.dims, QpOptions{});
  EXPECT_EQ(fixed_wide.fixed_stage_count(), 2);
  ExpectSameSolve(wide, &generic_wide, &fixed_wide);
}

}  // namespace
}  // namespace hector::qp

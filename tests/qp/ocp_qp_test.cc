#include "hector/qp/ocp_qp.h"

#include <gtest/gtest.h>

#include "hector/common/error.h"

namespace hector::qp {
namespace {

// an MPC-shaped OCP: no state at stage 0 (x0 folded into b_0), 12 states after, inputs
// 10 / 5 / 10 and none at the end, rows per stage
OcpDims MpcLikeDims() {
  OcpDims d;
  d.N = 3;
  d.nx = {0, 12, 12, 12};
  d.nu = {10, 5, 10, 0};
  d.ng = {20, 10, 20, 0};
  return d;
}

TEST(OcpQpTest, NumVariablesCountsStatesAndInputs) {
  EXPECT_EQ(MpcLikeDims().num_variables(), 0 + 10 + 12 + 5 + 12 + 10 + 12 + 0);
  OcpDims dense;  // a dense QP is the single stage N = 0
  dense.nx = {0};
  dense.nu = {7};
  dense.ng = {3};
  EXPECT_EQ(dense.num_variables(), 7);
}

TEST(OcpQpTest, StagesAreSizedByTheirDimsWithInfiniteBounds) {
  const OcpDims d = MpcLikeDims();
  const OcpQp qp(d);
  ASSERT_EQ(qp.stages.size(), 4u);
  EXPECT_EQ(qp.dims, d);
  for (int k = 0; k <= d.N; ++k) {
    const OcpStage& s = qp.stages[k];
    const int nx1 = k < d.N ? d.nx[k + 1] : 0;  // no dynamics after the last stage
    EXPECT_EQ(s.A.rows(), nx1);
    EXPECT_EQ(s.A.cols(), d.nx[k]);
    EXPECT_EQ(s.B.rows(), nx1);
    EXPECT_EQ(s.B.cols(), d.nu[k]);
    EXPECT_EQ(s.b.size(), nx1);
    EXPECT_EQ(s.Q.rows(), d.nx[k]);
    EXPECT_EQ(s.S.rows(), d.nu[k]);
    EXPECT_EQ(s.S.cols(), d.nx[k]);
    EXPECT_EQ(s.R.rows(), d.nu[k]);
    EXPECT_EQ(s.C.rows(), d.ng[k]);
    EXPECT_EQ(s.C.cols(), d.nx[k]);
    EXPECT_EQ(s.D.cols(), d.nu[k]);
    EXPECT_TRUE(s.A.isZero() && s.B.isZero() && s.Q.isZero() && s.R.isZero());
    if (d.nu[k] > 0) {
      EXPECT_EQ(s.lbu.maxCoeff(), -kInf);
      EXPECT_EQ(s.ubu.minCoeff(), kInf);
    }
    if (d.ng[k] > 0) {
      EXPECT_EQ(s.lg.maxCoeff(), -kInf);
      EXPECT_EQ(s.ug.minCoeff(), kInf);
    }
    EXPECT_EQ(s.lbx.size(), d.nx[k]);
  }
}

TEST(OcpQpTest, SolutionHasOneMultiplierPerDynamicsRowAndBound) {
  const OcpDims d = MpcLikeDims();
  const OcpSolution s(d);
  ASSERT_EQ(s.x.size(), 4u);
  for (int k = 0; k <= d.N; ++k) {
    EXPECT_EQ(s.x[k].size(), d.nx[k]);
    EXPECT_EQ(s.u[k].size(), d.nu[k]);
    EXPECT_EQ(s.pi[k].size(), k < d.N ? d.nx[k + 1] : 0);
    EXPECT_EQ(s.y_x[k].size(), d.nx[k]);
    EXPECT_EQ(s.y_u[k].size(), d.nu[k]);
    EXPECT_EQ(s.y_g[k].size(), d.ng[k]);
  }
}

TEST(OcpQpTest, DimsOfTheWrongLengthAreABug) {
  OcpDims d = MpcLikeDims();
  d.ng.pop_back();
  EXPECT_THROW(OcpQp{d}, InvariantError);
}

}  // namespace
}  // namespace hector::qp

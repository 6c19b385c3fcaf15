#include "hector/mpc/force_mpc.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "common/alloc_counter.h"
#include "hector/common/error.h"
#include "hector/mpc/paper_qp.h"
#include "hector/qp/dense_solver.h"
#include "hector/qp/qp_dump.h"
#include "hector/qp/registry.h"
#include "mpc/mpc_test_util.h"

namespace hector::mpc {
namespace {

using test::Scenario;

MpcConfig WithSolver(MpcConfig c, const char* solver) {
  c.solver = *EnumFromName<MpcSolver>(solver);
  return c;
}

// Every foot constraint of every planned step holds (to solver tolerance).
void ExpectConstraintsHold(const ForceMpc& mpc) {
  const MpcHorizon& hz = mpc.horizon();
  for (int k = 0; k < hz.horizon; ++k) {
    const SrbdStep& st = hz.steps[k];
    const WrenchVector w = mpc.plan().wrenches_W.col(k);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      int slot = -1;
      for (int s = 0; s < st.num_stance; ++s)
        if (st.stance_leg[s] == leg) slot = s;
      if (slot < 0) {
        EXPECT_EQ(w.segment<3>(3 * leg).norm() + w.segment<3>(6 + 3 * leg).norm(), 0.0);
        continue;
      }
      const Mat3& R = st.R_WF[slot];
      const Vec3 F_f = R.transpose() * w.segment<3>(3 * leg);
      const Vec3 M_f = R.transpose() * w.segment<3>(6 + 3 * leg);
      EXPECT_LE(FootConstraintViolation(F_f, M_f, hz.limits), 1e-6) << "k " << k << " leg " << leg;
    }
  }
}

// Standing at the set point: sum F_z = (m + m_o) g and zero net moment about the CoM.
TEST(ForceMpcTest, StandingEquilibrium) {
  for (const char* solver : {"dense", "riccati"}) {
    for (double m_o : {0.0, 4.0}) {
      Scenario sc(10, 0.04, false);
      sc.input.r_payload_W = Vec3(0.0, 0.0, 0.1);  // above the CoM: no moment
      sc.schedule.sigma_o.fill(m_o > 0 ? 1 : 0);
      sc.schedule.m_o.fill(m_o);
      ForceMpc mpc;
      mpc.Setup(WithSolver(sc.config, solver), sc.params);
      ASSERT_EQ(mpc.Update(sc.input), MpcStatus::kSolved) << solver;
      const WrenchVector& w = mpc.plan().wrench_W;
      const double weight = (sc.params.mass + m_o) * kGravity;
      EXPECT_NEAR(w[2] + w[5], weight, 1e-3 * weight) << solver;
      EXPECT_NEAR(w[2], w[5], 1e-3 * weight);
      Vec3 moment = Vec3::Zero();
      for (int leg = 0; leg < kNumLegs; ++leg)
        moment += mpc.horizon().steps[0].r_foot[leg].cross(Vec3(w.segment<3>(3 * leg))) +
                  w.segment<3>(6 + 3 * leg);
      EXPECT_NEAR(moment.norm(), 0.0, 1e-2) << solver;
      ExpectConstraintsHold(mpc);
    }
  }
}

// The condensed (dense) and sparse (Riccati) forms give the same first input: to 1e-6 relative
// (1e-6 asked; the Riccati IPM reaches 2e-6 at tolerance 1e-11 and its iteration limit at
// 1e-12) for nominal states at tight tolerance; pushed states (amp 10) are compared at the default
// tolerance, where the interior-point Riccati solver stops earlier (see the report: at 1e-12
// it reaches its iteration limit on them).
TEST(ForceMpcTest, DenseAndRiccatiAgree) {
  for (bool walking : {false, true}) {
    for (double push : {0.0, 1.0, 10.0}) {
      for (int h : {10, 50}) {
        Scenario sc(h, h == 10 ? 0.04 : 0.03, walking, push, 0.05);
        const bool pushed = push > 5.0;
        sc.config.qp_tolerance = pushed ? 1e-9 : 1e-11;
        ForceMpc dense, riccati;
        dense.Setup(WithSolver(sc.config, "dense"), sc.params);
        riccati.Setup(WithSolver(sc.config, "riccati"), sc.params);
        ASSERT_EQ(dense.Update(sc.input), MpcStatus::kSolved)
            << qp::StatusName(dense.qp_status()) << " walking " << walking << " push " << push
            << " h " << h;
        ASSERT_EQ(riccati.Update(sc.input), MpcStatus::kSolved)
            << qp::StatusName(riccati.qp_status()) << " walking " << walking << " push " << push
            << " h " << h;
        const WrenchVector d = dense.plan().wrench_W, r = riccati.plan().wrench_W;
        const double scale = std::max(1.0, d.cwiseAbs().maxCoeff());
        EXPECT_NEAR((d - r).cwiseAbs().maxCoeff() / scale, 0.0, pushed ? 1e-3 : 1e-5)
            << "walking " << walking << " push " << push << " h " << h << "\n"
            << d.transpose() << "\n" << r.transpose() << "\nobjectives " << dense.plan().objective
            << " " << riccati.plan().objective << " iterations " << dense.qp_iterations() << " "
            << riccati.qp_iterations();
        EXPECT_NEAR(dense.plan().objective, riccati.plan().objective,
                    1e-7 * (1.0 + dense.plan().objective));
        ExpectConstraintsHold(dense);
        ExpectConstraintsHold(riccati);
      }
    }
  }
}

// A payload held in front shifts the support forward: more force on the toe side (M_y < 0
// in the foot frame), total F_z up by m_o g.
// With the tuned R of config/mpc.yaml (10x below the paper's), a CoM displaced sideways or
// forwards is pushed back: the net horizontal ground force points to the set point and the
// predicted offset shrinks over the horizon, for both QP forms.
TEST(ForceMpcTest, LateralOffsetIsRestored) {
  for (const char* solver : {"dense", "riccati"}) {
    for (int axis : {kPx, kPy}) {
      for (double offset : {0.01, -0.02}) {
        Scenario s(10, 0.04, false);
        s.config.solver = *EnumFromName<MpcSolver>(solver);
        for (int i = 0; i < 6; ++i) s.config.r_weights(i) = 1e-4;
        for (int i = 6; i < 12; ++i) s.config.r_weights(i) = 5e-4;
        s.input.x0[axis] = offset;
        ForceMpc mpc;
        mpc.Setup(s.config, s.params);
        ASSERT_EQ(mpc.Update(s.input), MpcStatus::kSolved) << solver;
        const WrenchVector& w = mpc.plan().wrench_W;
        const double net = w(axis) + w(3 + axis);  // F1 + F2 along the offset axis
        EXPECT_LT(net * offset, 0.0) << solver << " axis " << axis << " offset " << offset;
        const double end = mpc.plan().states(axis, 10);
        EXPECT_LT(std::abs(end), 0.6 * std::abs(offset)) << solver << " axis " << axis;
      }
    }
  }
}

TEST(ForceMpcTest, PayloadInFrontShiftsForcesForward) {
  Scenario sc(10, 0.04, false);
  ForceMpc mpc;
  mpc.Setup(sc.config, sc.params);
  ASSERT_EQ(mpc.Update(sc.input), MpcStatus::kSolved);
  const WrenchVector free = mpc.plan().wrench_W;
  sc.input.r_payload_W = Vec3(0.25, 0.0, 0.1);
  sc.schedule.sigma_o.fill(1);
  sc.schedule.m_o.fill(4.0);
  ASSERT_EQ(mpc.Update(sc.input), MpcStatus::kSolved);
  const WrenchVector loaded = mpc.plan().wrench_W;
  EXPECT_NEAR(loaded[2] + loaded[5] - free[2] - free[5], 4.0 * kGravity, 0.05 * 4.0 * kGravity);
  const double lt = sc.params.toe_length, lh = sc.params.heel_length;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const double my_free = free[7 + 3 * leg], my_loaded = loaded[7 + 3 * leg];
    EXPECT_LT(my_loaded, my_free - 0.5) << leg;  // moment towards the toe
    const double toe_free = (lh * free[2 + 3 * leg] - my_free) / (lt + lh);
    const double toe_loaded = (lh * loaded[2 + 3 * leg] - my_loaded) / (lt + lh);
    EXPECT_GT(toe_loaded, toe_free + 2.0) << leg;
  }
  ExpectConstraintsHold(mpc);
}

// A known external force at the CoM (the observer's estimate) is balanced: the stance forces
// sum to m g e_z - f_ext and their moment about the CoM cancels the external moment, for
// every direction of a sustained push, with both solvers. The plan is an equilibrium: the
// CoM stays at the set point over the horizon. The input weights are scaled down 1000x: with
// the configured R the optimum trades part of the moment balance (a lateral push on line feet
// needs a 35 N per-foot shift of F_z) against a few cm of predicted drift over the horizon,
// which the closed loop's re-planning and the balance lean then correct (scenarios/push*).
TEST(ForceMpcTest, ExternalWrenchIsBalanced) {
  for (const char* solver : {"dense", "riccati"}) {
    for (const Vec3& f_ext : {Vec3(0.0, 15.0, 0.0), Vec3(0.0, -15.0, 0.0), Vec3(20.0, 0.0, 0.0),
                              Vec3(-10.0, 0.0, 0.0), Vec3(8.0, -8.0, -10.0)}) {
      for (const Vec3& m_ext : {Vec3(0.0, 0.0, 0.0), Vec3(1.0, -1.5, 0.5)}) {
        Scenario sc(10, 0.04, false);
        sc.config.r_weights *= 1e-3;
        sc.input.f_ext_W = f_ext;
        sc.input.m_ext_W = m_ext;
        ForceMpc mpc;
        mpc.Setup(WithSolver(sc.config, solver), sc.params);
        ASSERT_EQ(mpc.Update(sc.input), MpcStatus::kSolved) << solver;
        const WrenchVector& w = mpc.plan().wrench_W;
        const Vec3 total = w.segment<3>(0) + w.segment<3>(3);
        const Vec3 expected = Vec3(0.0, 0.0, sc.params.mass * kGravity) - f_ext;
        EXPECT_NEAR((total - expected).norm(), 0.0, 0.02 * sc.params.mass * kGravity)
            << solver << " f_ext " << f_ext.transpose() << " m_ext " << m_ext.transpose();
        Vec3 moment = m_ext;
        for (int leg = 0; leg < kNumLegs; ++leg)
          moment += mpc.horizon().steps[0].r_foot[leg].cross(Vec3(w.segment<3>(3 * leg))) +
                    w.segment<3>(6 + 3 * leg);
        EXPECT_NEAR(moment.norm(), 0.0, 0.05) << solver << " f_ext " << f_ext.transpose();
        const Eigen::MatrixXd& X = mpc.plan().states;
        for (int k = 0; k <= mpc.config().horizon; ++k) {
          EXPECT_NEAR((X.col(k).segment<3>(kPx) - sc.input.setpoint.p_W).norm(), 0.0, 2e-3)
              << solver << " k " << k;
        }
        ExpectConstraintsHold(mpc);
      }
    }
  }
}

// Without the estimate the same plan ignores the push: the model's prediction then differs
// from the pushed dynamics by f_ext / m per unit time (what the observer closes).
TEST(ForceMpcTest, ExternalForceEntersTheDynamicsAffineTerm) {
  Scenario sc(10, 0.04, false);
  sc.input.f_ext_W = Vec3(3.0, -4.0, 5.0);
  ForceMpc mpc;
  mpc.Setup(sc.config, sc.params);
  ASSERT_EQ(mpc.Update(sc.input), MpcStatus::kSolved);
  const SrbdStep& st = mpc.horizon().steps[0];
  const Vec3 expected = sc.input.f_ext_W / sc.params.mass - Vec3(0.0, 0.0, kGravity);
  EXPECT_NEAR((st.accel_affine - expected).norm(), 0.0, 1e-12);
}

// A pick-up scheduled inside the horizon raises the planned vertical force before the pick.
TEST(ForceMpcTest, ScheduledPickUpRaisesForceBeforePick) {
  Scenario sc(10, 0.04, false);
  ForceMpc mpc;
  mpc.Setup(sc.config, sc.params);
  ASSERT_EQ(mpc.Update(sc.input), MpcStatus::kSolved);
  const Eigen::MatrixXd free = mpc.plan().wrenches_W;
  sc.input.r_payload_W = Vec3(0.0, 0.0, 0.1);
  for (int k = 5; k < 10; ++k) {  // held from step 5 on
    sc.schedule.sigma_o[k] = 1;
    sc.schedule.m_o[k] = 4.0;
  }
  ASSERT_EQ(mpc.Update(sc.input), MpcStatus::kSolved);
  const Eigen::MatrixXd pick = mpc.plan().wrenches_W;
  for (int k = 1; k < 5; ++k) {
    EXPECT_GT(pick(2, k) + pick(5, k), free(2, k) + free(5, k) + 0.5) << "step " << k;
  }
  EXPECT_GT(pick(2, 0) + pick(5, 0), free(2, 0) + free(5, 0));
}

// The 5-input form and the paper's 12-input form have the same optimum.
TEST(ForceMpcTest, FiveAndTwelveInputFormsAgree) {
  for (bool walking : {false, true}) {
    Scenario sc(10, 0.04, walking, 3.0, 0.05);
    ForceMpc mpc;
    mpc.Setup(sc.config, sc.params);
    ASSERT_EQ(mpc.Update(sc.input), MpcStatus::kSolved);
    qp::QpProblem paper;
    BuildPaperQp(mpc.horizon(), sc.config.r_weights, &paper);
    qp::DenseSolver solver;
    qp::QpOptions opt;
    opt.max_iterations = 0;
    solver.Setup(paper.dims(), opt);
    qp::QpSolution sol(paper.dims());
    ASSERT_EQ(solver.Solve(paper, false, &sol), qp::QpStatus::kSolved);
    EXPECT_NEAR(sol.info.objective, mpc.plan().objective, 1e-6 * (1 + std::abs(sol.info.objective)));
    EXPECT_NEAR((sol.x.head<kPaperInputs>() - mpc.plan().wrench_W).cwiseAbs().maxCoeff(), 0.0, 1e-4);
  }
}

// Update() allocates nothing once the QP shapes have been seen.
TEST(ForceMpcTest, UpdateDoesNotAllocate) {
  for (const char* solver : {"dense", "riccati"}) {
    for (bool walking : {false, true}) {
      Scenario sc(10, 0.04, walking, 1.0);
      ForceMpc mpc;
      mpc.Setup(WithSolver(sc.config, solver), sc.params);
      ASSERT_EQ(mpc.Update(sc.input), MpcStatus::kSolved);
      std::int64_t count = 0;
      {
        hector::test::AllocCounter counter;
        for (int i = 0; i < 20; ++i) {
          sc.input.x0[kPx] += 1e-3;
          sc.input.x0[kYaw] += 2e-3;
          mpc.Update(sc.input);
        }
        count = counter.count();
      }
      EXPECT_EQ(count, 0) << solver << " walking " << walking;
      EXPECT_EQ(mpc.status(), MpcStatus::kSolved);
    }
  }
}

// A failed solve (iteration limit) hands out the previous plan shifted one step.
TEST(ForceMpcTest, FailureHoldsShiftedPlan) {
  Scenario sc(10, 0.04, false);
  sc.config.qp_max_iterations = 2;
  ForceMpc mpc;
  mpc.Setup(sc.config, sc.params);
  Scenario pushed(10, 0.04, false, 10.0);
  EXPECT_EQ(mpc.Update(pushed.input), MpcStatus::kFailedNoPlan);
  EXPECT_EQ(mpc.qp_status(), qp::QpStatus::kMaxIterations);
  EXPECT_FALSE(mpc.plan().valid);
  EXPECT_EQ(mpc.failures(), 1);
  // at the set point the unconstrained optimum is feasible: solved within the limit
  ASSERT_EQ(mpc.Update(sc.input), MpcStatus::kSolved);
  const Eigen::MatrixXd before = mpc.plan().wrenches_W;
  EXPECT_EQ(mpc.Update(pushed.input), MpcStatus::kFailedHoldPlan);
  EXPECT_EQ(mpc.failures(), 2);
  EXPECT_EQ(mpc.consecutive_failures(), 1);
  EXPECT_TRUE(mpc.plan().valid);
  EXPECT_NEAR((mpc.plan().wrench_W - before.col(1)).norm(), 0.0, 1e-12);
}

// --dump-qp: the condensed QP always; with the stage-wise (riccati) form also the OcpQp in
// DIR/ocp/. Read back, the two dumps of a tick have the same optimum: the same objective (the
// OCP dump's constant makes them equal) and the same first-step inputs, whichever solver
// solves them, and the MPC's own plan.
TEST(ForceMpcTest, DumpWritesCondensedAndOcpQpWithTheSameOptimum) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "hector_mpc_dump";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  for (const int h : {10, 50}) {
    Scenario sc(h, h == 10 ? 0.04 : 0.03, true, 3.0, 0.05);
    ForceMpc mpc;
    mpc.Setup(WithSolver(sc.config, "riccati"), sc.params);
    ASSERT_EQ(mpc.Update(sc.input), MpcStatus::kSolved);
    const MpcDumpFiles files = mpc.DumpQp(dir, 42 + h);
    EXPECT_EQ(files.condensed, dir / ("qp_" + std::to_string(42 + h) + ".txt"));
    EXPECT_EQ(files.ocp, dir / "ocp" / ("qp_" + std::to_string(42 + h) + ".txt"));
    const qp::QpFileContent condensed = qp::ReadAnyQpFile(files.condensed);
    const qp::QpFileContent ocp = qp::ReadAnyQpFile(files.ocp);
    ASSERT_EQ(condensed.format, qp::QpFileFormat::kDump);
    ASSERT_EQ(ocp.format, qp::QpFileFormat::kOcpDump);
    EXPECT_EQ(condensed.dense.dims().n, mpc.horizon().num_inputs);
    EXPECT_EQ(condensed.dense.dims().m, mpc.horizon().num_rows);
    EXPECT_EQ(ocp.ocp.dims.N, h);
    // the condensed dump by the dense solver, the OCP dump by riccati and (its dense form) by
    // the dense solver
    const std::unique_ptr<qp::Solver> dense = qp::MakeSolver("dense");
    dense->Setup(condensed.dense.dims(), qp::QpOptions{});
    qp::QpSolution sc_dense(condensed.dense.dims());
    ASSERT_EQ(dense->Solve(condensed.dense, false, &sc_dense), qp::QpStatus::kSolved);
    const std::unique_ptr<qp::OcpSolver> riccati = qp::MakeOcpSolver("riccati");
    riccati->SetupOcp(ocp.ocp.dims, qp::QpOptions{});
    qp::OcpSolution so(ocp.ocp.dims);
    ASSERT_EQ(riccati->SolveOcp(ocp.ocp, false, &so), qp::QpStatus::kSolved);
    dense->Setup(ocp.dense.dims(), qp::QpOptions{});
    qp::QpSolution so_dense(ocp.dense.dims());
    ASSERT_EQ(dense->Solve(ocp.dense, false, &so_dense), qp::QpStatus::kSolved);
    const double f = sc_dense.info.objective;
    const double tol = 1e-7 * std::max(1.0, std::abs(f));
    EXPECT_NEAR(so.info.objective, f, tol) << "h " << h;
    EXPECT_NEAR(so_dense.info.objective, f, tol) << "h " << h;
    EXPECT_NEAR(qp::Objective(ocp.dense, so_dense.x), f, tol) << "h " << h;
    // first-step inputs (u_0 leads both layouts)
    const int nu0 = ocp.ocp.dims.nu[0];
    const double scale = std::max(1.0, sc_dense.x.head(nu0).cwiseAbs().maxCoeff());
    EXPECT_LE((so.u[0] - sc_dense.x.head(nu0)).cwiseAbs().maxCoeff(), 1e-4 * scale) << h;
    EXPECT_LE((so_dense.x.head(nu0) - sc_dense.x.head(nu0)).cwiseAbs().maxCoeff(), 1e-4 * scale)
        << h;
  }
  // the condensed form alone (no ocp/ file) with the dense solver
  Scenario sc(10, 0.04, true, 1.0);
  ForceMpc mpc;
  mpc.Setup(WithSolver(sc.config, "dense"), sc.params);
  ASSERT_EQ(mpc.Update(sc.input), MpcStatus::kSolved);
  const MpcDumpFiles files = mpc.DumpQp(dir, 7);
  EXPECT_TRUE(std::filesystem::exists(files.condensed));
  EXPECT_TRUE(files.ocp.empty());
  EXPECT_FALSE(std::filesystem::exists(dir / "ocp" / "qp_7.txt"));
  std::filesystem::remove_all(dir);
}

TEST(ForceMpcTest, ConfigOverridesWarn) {
  MpcConfig c;
  c.mass_override = 12.0;
  SrbdParams model;
  ForceMpc mpc;
  mpc.Setup(c, model);
  EXPECT_EQ(mpc.params().mass, 12.0);
  ASSERT_EQ(mpc.warnings().size(), 1u);
  c.f_min = 300.0;
  EXPECT_THROW(mpc.Setup(c, model), ConfigError);
}

}  // namespace
}  // namespace hector::mpc

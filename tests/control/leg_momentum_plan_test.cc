// The legs' planned joint-motion momentum (src/hector/control/leg_momentum_plan.h): zero for
// a robot at rest, the momentum of the planned swing computed independently (inverse
// kinematics at neighbouring times and finite differences of the links' poses), no net
// momentum over a swing that starts and ends at rest, no heap.
#include "hector/control/leg_momentum_plan.h"

#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Geometry>

#include "common/alloc_counter.h"
#include "control/control_test_util.h"
#include "hector/common/rotation.h"
#include "hector/control/swing_leg.h"
#include "hector/model/kinematics.h"

namespace hector::control {
namespace {

constexpr int kSteps = 10;
constexpr double kDt = 0.02;      // s
constexpr double kPeriod = 0.5;   // s, step_in_place
constexpr double kDuty = 0.6;
constexpr double kTurn = 0.4;     // rad, the swing foot's yaw change (hip yaw range 0.52)

// the robot standing at its nominal pose, trunk level at yaw 0.3, CoM at rest
struct Fixture {
  const model::RobotModel& model = test::Humanoid();
  gait::ContactSchedule schedule;
  Eigen::MatrixXd x_ref = Eigen::MatrixXd::Zero(mpc::kStateSize, kSteps + 1);
  LegMomentumPlanInput in;
  mpc::LegMomentumPlan plan;
  Mat3 R_WB = RotZ(0.3);
  Vec3 p_WB = Vec3(0.2, -0.1, 0.55);

  explicit Fixture(bool stepping) {
    gait::GaitConfig g;
    g.standing = !stepping;
    g.period = kPeriod;
    g.duty = kDuty;
    g.phase_offset = Vec2(0.0, 0.5);
    schedule.SetGait(g, 0.0);
    const Vec3 p_WC = p_WB + R_WB * model.p_BC_nominal;
    mpc::StateVector x = mpc::StateVector::Zero();
    x.segment<3>(mpc::kPx) = p_WC;
    x[mpc::kYaw] = 0.3;
    x[mpc::kOne] = 1.0;
    for (int k = 0; k <= kSteps; ++k) x_ref.col(k) = x;
    in.schedule = &schedule;
    in.dt = kDt;
    in.steps = kSteps;
    in.x_ref = &x_ref;
    in.x0 = x;
    in.p_BC = model.p_BC_nominal;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      in.q[leg] = model::LegJointsOf(model.q_nominal, leg);
      model::LegKinematics kin;
      model::ComputeLegKinematics(model, leg, in.q[leg], p_WB, R_WB, &kin);
      in.p_WF[leg] = kin.p_WE;
      in.R_WF[leg] = kin.R_WE;
      in.liftoff_W[leg] = kin.p_WE;
      in.liftoff_yaw[leg] = YawOf(kin.R_WE);
      in.next_foothold_W[leg] = kin.p_WE;
      in.touchdown_yaw[leg] = YawOf(kin.R_WE);
    }
  }
};

TEST(LegMomentumPlanTest, ARobotAtRestHasNoJointMotionMomentum) {
  Fixture f(false);
  f.in.t = 1.0;
  PlanLegMomentum(f.model, f.in, &f.plan);
  EXPECT_EQ(f.plan.steps, kSteps);
  for (int k = 0; k <= kSteps; ++k) EXPECT_LT(f.plan.L_W[k].norm(), 1e-9) << k;
}

// the left leg's momentum from its links' poses at t - h and t + h (inverse kinematics of
// the foot yawing in place, trunk at rest), about the CoM
Vec3 FiniteDifferenceMomentum(const Fixture& f, double t) {
  const double h = 1e-4;
  const double yaw0 = f.in.liftoff_yaw[kLeft];
  auto links_at = [&](double time, model::LegKinematics* kin) {
    const double s = std::clamp((std::fmod(time, kPeriod) / kPeriod - kDuty) / (1.0 - kDuty),
                                0.0, 1.0);
    const Mat3 R_WF = RotZ(yaw0 + kTurn * SwingBlend(s));
    const Vec3 p_BF = f.R_WB.transpose() * (f.in.p_WF[kLeft] - f.p_WB);
    model::LegIkOptions exact;
    exact.tolerance = 1e-12;
    exact.max_iterations = 50;
    const model::LegIkResult r = model::SolveLegIk(f.model, kLeft, p_BF,
                                                   f.R_WB.transpose() * R_WF, f.in.q[kLeft], exact);
    EXPECT_TRUE(r.converged);
    model::ComputeLegKinematics(f.model, kLeft, r.q, kin);
  };
  model::LegKinematics minus, plus, mid;
  links_at(t - h, &minus);
  links_at(t + h, &plus);
  links_at(t, &mid);
  const Vec3 p_WC = f.p_WB + f.R_WB * f.model.p_BC_nominal;
  Vec3 L = Vec3::Zero();
  for (int i = 0; i < kLegJoints; ++i) {
    const model::LinkInertia& link = f.model.legs[kLeft].links[i].inertia;
    auto com = [&](const model::LegKinematics& k) {
      return Vec3(f.p_WB + f.R_WB * (k.p_BL[i] + k.R_BL[i] * link.p_LC));
    };
    const Vec3 v = (com(plus) - com(minus)) / (2 * h);
    const Mat3 R_minus = f.R_WB * minus.R_BL[i], R_plus = f.R_WB * plus.R_BL[i];
    const Eigen::AngleAxisd d(R_plus * R_minus.transpose());
    const Vec3 w = d.angle() * d.axis() / (2 * h);
    const Mat3 R = f.R_WB * mid.R_BL[i];
    L += (com(mid) - p_WC).cross(link.mass * v) + R * link.inertia_C * R.transpose() * w;
  }
  return L;
}

TEST(LegMomentumPlanTest, ASwingIsTheMomentumOfItsLinksPlannedMotion) {
  Fixture f(true);
  // t = 0.3 s: the left leg lifts off now (phase 0.6) and lands at 0.5 s; the right stands
  f.in.t = 0.3;
  f.in.stance = {false, true};
  f.in.touchdown_yaw[kLeft] = f.in.liftoff_yaw[kLeft] + kTurn;
  f.in.apex_height = 0.0;  // the foot turns in place, on the ground's height
  PlanLegMomentum(f.model, f.in, &f.plan);
  double peak = 0.0;
  for (int k = 0; k < kSteps; ++k) {  // k = kSteps is the touchdown (checked below)
    const Vec3 expected = FiniteDifferenceMomentum(f, f.in.t + k * kDt);
    EXPECT_LT((f.plan.L_W[k] - expected).norm(), 2e-3 * (1.0 + expected.norm()))
        << "step " << k << ": planned " << f.plan.L_W[k].transpose() << ", expected "
        << expected.transpose();
    peak = std::max(peak, std::abs(f.plan.L_W[k].z()));
  }
  // the foot turns 0.4 rad in 0.2 s (peak 3.75 rad/s): a yaw momentum of the leg's order
  EXPECT_GT(peak, 0.01);
  EXPECT_GT(f.plan.L_W[kSteps / 2].z(), 0.0) << "turning left gives positive momentum";
  // at rest at liftoff and touchdown: over the whole swing the known moment integrates to 0
  EXPECT_LT(f.plan.L_W[0].norm(), 1e-6);
  EXPECT_LT(f.plan.L_W[kSteps].norm(), 1e-6);
  // the first input's own interval: L at t + first_dt
  f.in.first_dt = 0.005;
  PlanLegMomentum(f.model, f.in, &f.plan);
  const Vec3 expected_first = FiniteDifferenceMomentum(f, f.in.t + 0.005);
  EXPECT_LT((f.plan.L_first_W - expected_first).norm(), 2e-3 * (1.0 + expected_first.norm()));
  EXPECT_EQ(f.plan.first_dt, 0.005);
}

TEST(LegMomentumPlanTest, NoHeapAllocation) {
  Fixture f(true);
  f.in.t = 0.3;
  f.in.stance = {false, true};
  f.in.touchdown_yaw[kLeft] += kTurn;
  f.in.first_dt = 0.005;
  PlanLegMomentum(f.model, f.in, &f.plan);
  hector::test::AllocCounter counter;
  for (int i = 0; i < 20; ++i) {
    f.in.t = 0.3 + 0.001 * i;
    PlanLegMomentum(f.model, f.in, &f.plan);
  }
  EXPECT_EQ(counter.count(), 0);
}

}  // namespace
}  // namespace hector::control

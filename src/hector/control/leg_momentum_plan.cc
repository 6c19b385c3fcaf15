#include "hector/control/leg_momentum_plan.h"

#include <algorithm>
#include <cmath>

#include "hector/common/error.h"
#include "hector/common/rotation.h"
#include "hector/control/swing_leg.h"

namespace hector::control {
namespace {

// planned pose and velocity of one foot at one step time
struct FootState {
  Vec3 p_W = Vec3::Zero();
  Mat3 R_W = Mat3::Identity();
  Vec3 v_W = Vec3::Zero();
  Vec3 w_W = Vec3::Zero();
};

}  // namespace

void PlanLegMomentum(const model::RobotModel& model, const LegMomentumPlanInput& in,
                     mpc::LegMomentumPlan* plan) {
  HECTOR_ASSERT(plan != nullptr && in.schedule != nullptr && in.x_ref != nullptr);
  HECTOR_ASSERT(in.steps >= 0 && in.steps <= gait::kMaxHorizon &&
                in.x_ref->cols() >= in.steps + 1);
  const gait::ContactSchedule& cs = *in.schedule;
  const Eigen::MatrixXd& xr = *in.x_ref;
  const double duty = cs.gait().duty;
  const double swing_time = cs.SwingDuration();
  // the MPC's linearization: the reference shifted to start at the measured state
  const Vec3 p_shift = in.x0.segment<3>(mpc::kPx) - xr.col(0).segment<3>(mpc::kPx);
  const double yaw_shift = in.x0[mpc::kYaw] - xr(mpc::kYaw, 0);
  for (int k = 0; k <= in.steps; ++k) plan->L_W[k].setZero();

  model::LegIkOptions ik;
  ik.max_iterations = 8;
  ik.tolerance = 1e-5;
  plan->L_first_W.setZero();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    Vec5 q = in.q[leg];
    // the stance the foot plan is at: 0 = the current foot, n = n-th future touchdown
    int touchdowns = 0;
    bool prev_contact = in.stance[leg];
    // where the current or next swing starts
    Vec3 lift_p = in.stance[leg] ? in.p_WF[leg] : in.liftoff_W[leg];
    double lift_yaw = in.stance[leg] ? YawOf(in.R_WF[leg]) : in.liftoff_yaw[leg];
    // the foot at time t_s, in stance (contact) or in the swing towards the next touchdown
    auto foot_at = [&](double t_s, bool contact, bool scheduled) {
      FootState foot;
      if (contact) {
        if (touchdowns == 0) {
          foot.p_W = in.p_WF[leg];
          foot.R_W = in.R_WF[leg];
        } else {
          const double n = touchdowns - 1;
          foot.p_W = in.next_foothold_W[leg] + n * in.step_W;
          foot.R_W = mpc::PlannedFootRotation(in.touchdown_yaw[leg] + n * in.step_yaw,
                                              in.R_WF[leg]);
        }
        return foot;
      }
      // swing towards the touchdown that ends it (touchdown number touchdowns + 1)
      const double n = touchdowns;
      const Vec3 pf = in.next_foothold_W[leg] + n * in.step_W;
      const double yaw_f = in.touchdown_yaw[leg] + n * in.step_yaw;
      double s = 1.0;  // a late foot (scheduled stance, not down) is at its touchdown
      if (!scheduled && swing_time > 1e-6) {
        s = std::clamp((cs.Phase(leg, t_s) - duty) / (1.0 - duty), 0.0, 1.0);
      }
      EvaluateSwingTrajectory(lift_p, pf, in.apex_height, s, swing_time, &foot.p_W, &foot.v_W);
      const double dyaw = WrapAngle(yaw_f - lift_yaw);
      foot.R_W = RotZ(lift_yaw + dyaw * SwingBlend(s));
      const double yaw_rate =
          swing_time > 1e-6 && s < 1.0 ? dyaw * SwingBlendRate(s) / swing_time : 0.0;
      foot.w_W = Vec3(0.0, 0.0, yaw_rate);
      return foot;
    };
    // the leg's momentum about the predicted CoM for a foot state, with the trunk at
    // reference column `col` + `frac` of the way to the next one (shifted reference)
    auto momentum = [&](const FootState& foot, int col, double frac) {
      const int c0 = std::min(col, static_cast<int>(xr.cols()) - 1);
      const int c1 = std::min(col + 1, static_cast<int>(xr.cols()) - 1);
      const mpc::StateVector x = (1.0 - frac) * xr.col(c0) + frac * xr.col(c1);
      const Vec3 p_WC = x.segment<3>(mpc::kPx) + p_shift;
      const Vec3 v_WC = x.segment<3>(mpc::kVx);
      model::TrunkMotion trunk;
      trunk.R_WB = RotationFromEulerZyx(
          Vec3(in.x0[mpc::kRoll], in.x0[mpc::kPitch], x[mpc::kYaw] + yaw_shift));
      trunk.w_W = x.segment<3>(mpc::kWx);
      const Vec3 r_BC_W = trunk.R_WB * in.p_BC;
      trunk.p_WB = p_WC - r_BC_W;
      trunk.v_WB = v_WC - trunk.w_W.cross(r_BC_W);
      // leg joints and rates for that foot motion relative to the trunk
      const Mat3 R_BW = trunk.R_WB.transpose();
      const Vec3 p_BF = R_BW * (foot.p_W - trunk.p_WB);
      q = model::SolveLegIk(model, leg, p_BF, R_BW * foot.R_W, q, ik).q;
      const Vec3 v_BF =
          R_BW * (foot.v_W - trunk.v_WB - trunk.w_W.cross(foot.p_W - trunk.p_WB));
      const Vec3 w_BF = R_BW * (foot.w_W - trunk.w_W);
      const Vec5 qd = model::LegJointRates(model, leg, q, v_BF, w_BF);
      // the joint-rate part alone: the momentum is linear in the trunk's velocity and the
      // joint rates, and the trunk's share is the composite inertia's (trunk and point at rest)
      model::TrunkMotion still = trunk;
      still.v_WB.setZero();
      still.w_W.setZero();
      return model::ComputeLegMomentum(model, leg, q, qd, still, p_WC, Vec3::Zero()).angular_W;
    };
    for (int k = 0; k <= in.steps; ++k) {
      const double t_k = in.t + k * in.dt;
      // contact at t_k: the actual one now, the schedule later (a late foot is at touchdown)
      const bool scheduled = cs.InContact(leg, t_k + 1e-9);
      const bool contact = k == 0 ? in.stance[leg] : scheduled;
      if (contact && !prev_contact) ++touchdowns;
      prev_contact = contact;
      const FootState foot = foot_at(t_k, contact, scheduled);
      plan->L_W[k] += momentum(foot, k, 0.0);
      if (k == 0 && in.first_dt > 0.0) {
        // the first input's own interval (same contact as now)
        const double t_f = in.t + in.first_dt;
        const Vec5 q_now = q;
        plan->L_first_W += momentum(foot_at(t_f, contact, cs.InContact(leg, t_f + 1e-9)), 0,
                                    std::min(in.first_dt / in.dt, 1.0));
        q = q_now;
      }
      if (contact) {
        lift_p = foot.p_W;
        lift_yaw = YawOf(foot.R_W);
      }
    }
  }
  plan->first_dt = in.first_dt;
  plan->steps = in.steps;
}

}  // namespace hector::control

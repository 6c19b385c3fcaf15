// The legs' planned angular momentum over the MPC horizon (issue #12).
//
// HECTOR's legs below the hip yaw joints weigh about 4.1 kg each (half the robot). The SRBD
// treats them as welded to the trunk, which is wrong exactly where turning needs it: a stance
// leg stays with its foot on the ground while the trunk yaws over it, and a swing leg swings
// ahead to the next touchdown yaw (at 2 rad/s the feet turn about 1 rad per gait period, in
// a 0.2 s swing). The robot's centroidal angular momentum is
//   L = I_C(q) omega + L_q,   L_q = sum over leg links of m_i r_i x v_i,q + I_i w_i,q,
// with I_C the composite inertia about the CoM at the current pose (the legs welded, as the
// MPC's SRBD has it), r_i from the CoM, and v_i,q, w_i,q the links' velocities due to the
// joint rates alone (trunk at rest). dL/dt = the ground's moment, so the SRBD sees the known
// moment m_legs = -dL_q/dt (mpc_horizon.h; I_C's own rate of change is neglected).
// This unit predicts L_q along the horizon from the plan the controller already has:
// - stance: the foot stays where the foot plan puts it (current foot, or the planned
//   foothold of a later stance), at rest;
// - swing: the swing trajectory of swing_leg.h (EvaluateSwingTrajectory and the yaw blend),
//   from the liftoff point (the current swing's, or the previous stance's foot) to the next
//   touchdown point and yaw of the foot plan, with its velocity;
// - trunk: the MPC reference (CoM, yaw, their rates; current roll and pitch), shifted to
//   start at the measured state as the MPC's linearization does; p_WB = p_WC - R_WB p_BC.
// The joint angles follow from the leg's inverse kinematics (model/leg_motion.h, warm-started
// step to step), the joint rates from the foot velocity relative to the trunk (so a stance
// leg under a turning trunk counter-rotates in its hip yaw joint), and L_q from every link
// of the leg (model::ComputeLegMomentum with the trunk at rest). The swing controller feeds
// the plan's acceleration forward through the leg's inertia, so the legs follow the plan.
// No heap.
#pragma once

#include <array>

#include "hector/common/types.h"
#include "hector/gait/contact_schedule.h"
#include "hector/model/leg_motion.h"
#include "hector/model/robot_model.h"
#include "hector/mpc/mpc_horizon.h"
#include "hector/mpc/reference.h"

namespace hector::control {

/// What the prediction needs, all in W unless said otherwise.
struct LegMomentumPlanInput {
  const gait::ContactSchedule* schedule = nullptr;  // the gait of the MPC's horizon
  double t = 0.0;                  // s, now
  double dt = 0.04;                // s, MPC step
  int steps = 0;                   // horizon steps h
  const Eigen::MatrixXd* x_ref = nullptr;  // 13 x (h + 1), the MPC reference
  mpc::StateVector x0 = mpc::StateVector::Unit(mpc::kOne);  // measured SRBD state
  Vec3 p_BC = Vec3::Zero();        // m, whole-robot CoM in B (current pose)
  std::array<bool, kNumLegs> stance{true, true};  // contact used by the MPC's first step
  std::array<Vec5, kNumLegs> q{};  // rad, current leg joints (IK start)
  std::array<Vec3, kNumLegs> p_WF{};   // m, current foot points
  std::array<Mat3, kNumLegs> R_WF{Mat3::Identity(), Mat3::Identity()};  // current feet
  // the swing in progress (legs not in stance): where and how it started
  std::array<Vec3, kNumLegs> liftoff_W{};      // m
  std::array<double, kNumLegs> liftoff_yaw{};  // rad
  // the foot plan: next touchdown and the step of each later one (reference.h FillFootPlan)
  std::array<Vec3, kNumLegs> next_foothold_W{};  // m
  std::array<double, kNumLegs> touchdown_yaw{};  // rad
  Vec3 step_W = Vec3::Zero();      // m, displacement of each later foothold
  double step_yaw = 0.0;           // rad
  double apex_height = 0.08;       // m, swing apex above the higher end
  double first_dt = 0.0;           // s, the first input's interval (MPC update period); 0: dt
};

/// Fills plan->L_W[0..steps] (the legs' joint-motion angular momentum L_q about the predicted
/// CoM, W), L_first_W (at t + first_dt), first_dt and steps; plan->axes is left to the caller.
/// No heap.
void PlanLegMomentum(const model::RobotModel& model, const LegMomentumPlanInput& in,
                     mpc::LegMomentumPlan* plan);

}  // namespace hector::control

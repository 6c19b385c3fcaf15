// Reference trajectory and foot plan over the MPC horizon (SPEC sections 2, 6).
//
// In stance the reference holds the stance set point (it is not dragged along by the
// measured state, or push recovery cannot work). While walking it is integrated from the
// command (v_x, v_y in the yaw frame Y, yaw rate), starting from the current state in the
// velocity-commanded directions (x, y and, when turning, yaw); height, roll and pitch hold
// the set point.
#pragma once

#include <array>

#include "hector/common/types.h"
#include "hector/gait/contact_schedule.h"
#include "hector/mpc/srbd_dynamics.h"

namespace hector::mpc {

/// Operator command (SPEC section 2).
struct MpcCommand {
  double vx = 0.0;        // m/s, forward velocity in the yaw frame Y
  double vy = 0.0;        // m/s, lateral velocity in Y
  double yaw_rate = 0.0;  // rad/s
  bool walking = false;   // false: hold the stance set point
};

/// Stance set point: where the CoM and trunk should be when standing.
struct StanceSetpoint {
  Vec3 p_W = Vec3(0.0, 0.0, 0.46);  // CoM position in W [m] (z = commanded height)
  Vec3 rpy = Vec3::Zero();          // roll, pitch, yaw [rad]
  // ground gradient (dz/dx, dz/dy in W): walking, the height reference rises with the ground
  // along the commanded path, z_k = p_W.z + g . (p_xy,k - p_xy,0), and v_z = g . v_xy
  Vec2 ground_gradient = Vec2::Zero();
};

/// Foot positions and orientations per leg and horizon step (fixed capacity, no heap).
/// For the current stance phase: the foot where it is; for future stance phases: the planned
/// foothold and R_WF = Rz(planned touchdown yaw) * current stance foot roll/pitch.
struct FootPlan {
  std::array<std::array<Vec3, gait::kMaxHorizon>, kNumLegs> p_WF{};  // contact point in W [m]
  std::array<std::array<Mat3, gait::kMaxHorizon>, kNumLegs> R_WF{};  // foot orientation
  /// Both feet fixed at p_WF with orientation R_WF for `steps` steps.
  void SetFixed(const std::array<Vec3, kNumLegs>& p_WF_now,
                const std::array<Mat3, kNumLegs>& R_WF_now, int steps);
};

/// R_WF of a future stance: Rz(touchdown yaw) times the roll and pitch of R_WF_current
/// (the ground's slope under the current stance foot), SPEC section 5.
Mat3 PlannedFootRotation(double touchdown_yaw, const Mat3& R_WF_current);

/// Fills a FootPlan from a contact schedule: a leg in stance at step k keeps its current
/// position until its liftoff; after the n-th future touchdown (n = 1, 2, ...) it sits at
/// next_foothold + (n - 1) * step_displacement_W, yaw touchdown_yaw + (n - 1) * step_yaw.
void FillFootPlan(const gait::ContactSchedule& schedule, double t, double dt, int steps,
                  const std::array<Vec3, kNumLegs>& p_WF_now,
                  const std::array<Mat3, kNumLegs>& R_WF_now,
                  const std::array<Vec3, kNumLegs>& next_foothold_W,
                  const std::array<double, kNumLegs>& touchdown_yaw,
                  const Vec3& step_displacement_W, double step_yaw, FootPlan* plan);

/// x_ref (13 x (steps + 1)), column k the reference at t + k dt (column 0 is the current time).
/// hold_yaw: while walking with |yaw rate| < 1e-6 the yaw reference holds setpoint yaw.
/// Yaw references are unwrapped to within pi of x0's yaw.
void BuildReference(const StateVector& x0, const MpcCommand& command,
                    const StanceSetpoint& setpoint, double dt, int steps, bool hold_yaw,
                    Eigen::Ref<Eigen::MatrixXd> x_ref);

}  // namespace hector::mpc

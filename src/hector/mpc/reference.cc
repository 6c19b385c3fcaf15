#include "hector/mpc/reference.h"

#include <cmath>

#include "hector/common/error.h"
#include "hector/common/rotation.h"

namespace hector::mpc {

void FootPlan::SetFixed(const std::array<Vec3, kNumLegs>& p_WF_now,
                        const std::array<Mat3, kNumLegs>& R_WF_now, int steps) {
  HECTOR_DEMAND(steps >= 0 && steps <= gait::kMaxHorizon);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    for (int k = 0; k < steps; ++k) {
      p_WF[leg][k] = p_WF_now[leg];
      R_WF[leg][k] = R_WF_now[leg];
    }
  }
}

Mat3 PlannedFootRotation(double touchdown_yaw, const Mat3& R_WF_current) {
  const Vec3 rpy = EulerZyxFromRotation(R_WF_current);
  return RotationFromEulerZyx(Vec3(rpy.x(), rpy.y(), touchdown_yaw));
}

void FillFootPlan(const gait::ContactSchedule& schedule, double t, double dt, int steps,
                  const std::array<Vec3, kNumLegs>& p_WF_now,
                  const std::array<Mat3, kNumLegs>& R_WF_now,
                  const std::array<Vec3, kNumLegs>& next_foothold_W,
                  const std::array<double, kNumLegs>& touchdown_yaw,
                  const Vec3& step_displacement_W, double step_yaw, FootPlan* plan) {
  HECTOR_DEMAND(steps >= 0 && steps <= gait::kMaxHorizon);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    bool prev_contact = schedule.InContact(leg, t + 1e-9);
    int touchdowns = 0;  // future touchdowns seen so far
    for (int k = 0; k < steps; ++k) {
      const bool contact = schedule.InContact(leg, t + k * dt + 1e-9);
      if (contact && !prev_contact) ++touchdowns;
      prev_contact = contact;
      if (touchdowns == 0) {
        plan->p_WF[leg][k] = p_WF_now[leg];
        plan->R_WF[leg][k] = R_WF_now[leg];
      } else {
        const double n = touchdowns - 1;
        plan->p_WF[leg][k] = next_foothold_W[leg] + n * step_displacement_W;
        plan->R_WF[leg][k] = PlannedFootRotation(touchdown_yaw[leg] + n * step_yaw, R_WF_now[leg]);
      }
    }
  }
}

void BuildReference(const StateVector& x0, const MpcCommand& command,
                    const StanceSetpoint& setpoint, double dt, int steps, bool hold_yaw,
                    Eigen::Ref<Eigen::MatrixXd> x_ref) {
  HECTOR_ASSERT(x_ref.rows() == kStateSize && x_ref.cols() >= steps + 1);
  // yaw set point unwrapped next to the measured yaw
  const double yaw_sp = x0[kYaw] + WrapAngle(setpoint.rpy.z() - x0[kYaw]);
  if (!command.walking) {
    // stance: hold the set point over the whole horizon
    for (int k = 0; k <= steps; ++k) {
      auto x = x_ref.col(k);
      x.setZero();
      x.segment<3>(kPx) = setpoint.p_W;
      x.segment<3>(kRoll) = Vec3(setpoint.rpy.x(), setpoint.rpy.y(), yaw_sp);
      x[kOne] = 1.0;
    }
    return;
  }
  // walking: integrate the command from the current state in the velocity-commanded directions
  const bool turning = std::abs(command.yaw_rate) > 1e-6;
  double yaw = (hold_yaw && !turning) ? yaw_sp : x0[kYaw];
  Vec2 p_xy = x0.segment<2>(kPx);
  const Vec2 p_xy0 = p_xy;
  const Vec2& g = setpoint.ground_gradient;
  for (int k = 0; k <= steps; ++k) {
    auto x = x_ref.col(k);
    const double c = std::cos(yaw), s = std::sin(yaw);
    const Vec2 v_xy(c * command.vx - s * command.vy, s * command.vx + c * command.vy);
    x.setZero();
    x.segment<2>(kPx) = p_xy;
    x[kPz] = setpoint.p_W.z() + g.dot(p_xy - p_xy0);
    x[kRoll] = setpoint.rpy.x();
    x[kPitch] = setpoint.rpy.y();
    x[kYaw] = yaw;
    x.segment<2>(kVx) = v_xy;
    x[kVz] = g.dot(v_xy);
    x[kWz] = command.yaw_rate;
    x[kOne] = 1.0;
    p_xy += dt * v_xy;
    yaw += dt * command.yaw_rate;
  }
}

}  // namespace hector::mpc

#include "hector/control/swing_leg.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "hector/common/error.h"
#include "hector/common/rotation.h"
#include "hector/common/types.h"
#include "hector/control/chain_gravity.h"
#include "hector/control/yaw_frame.h"
#include "hector/model/leg_motion.h"

namespace hector::control {
namespace {

}  // namespace

double SwingBlend(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * s * (10.0 + s * (-15.0 + 6.0 * s));
}

double SwingBlendRate(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return 30.0 * s * s * (1.0 - s) * (1.0 - s);
}

double SwingBlendAccel(double s) {
  if (s <= 0.0 || s >= 1.0) return 0.0;
  return 60.0 * s * (1.0 - s) * (1.0 - 2.0 * s);
}

Vec3 EvaluateSwingAcceleration(const Vec3& p0, const Vec3& pf, double apex_height, double s,
                               double duration) {
  if (duration <= 1e-6 || s <= 0.0 || s >= 1.0) return Vec3::Zero();
  const double rate2 = 1.0 / (duration * duration);  // (ds/dt)^2
  Vec3 a;
  a.head<2>() = (pf.head<2>() - p0.head<2>()) * SwingBlendAccel(s) * rate2;
  const double z_apex = std::max(p0.z(), pf.z()) + apex_height;
  // each half runs at twice the rate: d2/dt2 b(2s) = 4 b''(2s) (ds/dt)^2
  if (s < 0.5) {
    a.z() = (z_apex - p0.z()) * SwingBlendAccel(2.0 * s) * 4.0 * rate2;
  } else {
    a.z() = (pf.z() - z_apex) * SwingBlendAccel(2.0 * s - 1.0) * 4.0 * rate2;
  }
  return a;
}

void EvaluateSwingTrajectory(const Vec3& p0, const Vec3& pf, double apex_height, double s,
                             double duration, Vec3* p, Vec3* v) {
  HECTOR_ASSERT(p != nullptr && v != nullptr);
  s = std::clamp(s, 0.0, 1.0);
  const double rate = duration > 1e-6 ? 1.0 / duration : 0.0;  // ds/dt
  // horizontal: one blend from liftoff to touchdown
  const double b = SwingBlend(s);
  const double db = SwingBlendRate(s) * rate;
  p->head<2>() = p0.head<2>() + (pf.head<2>() - p0.head<2>()) * b;
  v->head<2>() = (pf.head<2>() - p0.head<2>()) * db;
  // vertical: up to the apex in the first half, down to touchdown in the second
  const double z_apex = std::max(p0.z(), pf.z()) + apex_height;
  if (s < 0.5) {
    const double u = 2.0 * s;
    (*p)(2) = p0.z() + (z_apex - p0.z()) * SwingBlend(u);
    (*v)(2) = (z_apex - p0.z()) * SwingBlendRate(u) * 2.0 * rate;
  } else {
    const double u = 2.0 * s - 1.0;
    (*p)(2) = z_apex + (pf.z() - z_apex) * SwingBlend(u);
    (*v)(2) = (pf.z() - z_apex) * SwingBlendRate(u) * 2.0 * rate;
  }
}

double TouchdownYaw(double yaw, double yaw_rate_cmd, double time_to_touchdown,
                    double stance_duration) {
  // SPEC section 7: aim at the body's yaw at mid-stance of the coming stance
  return yaw + yaw_rate_cmd * (time_to_touchdown + 0.5 * stance_duration);
}

Vec3 RaibertFoothold(const SwingConfig& config, int leg, const Vec2& hip_offset_Y,
                     const FootholdInput& in) {
  const double t_td = std::max(in.time_to_touchdown, 0.0);
  // trunk at touchdown, moved with the commanded velocity and yaw rate (midpoint heading)
  const double yaw_td = in.yaw + in.yaw_rate_cmd * t_td;
  const double yaw_mid = in.yaw + 0.5 * in.yaw_rate_cmd * t_td;
  const Vec2 p_WB_td = in.p_WB.head<2>() + YawFrame(yaw_mid).ToWorld(in.v_cmd_Y) * t_td;
  const YawFrame td_frame(yaw_td);
  // Raibert offset in W: v_c T_stance / 2 + k_c (v_c - v_cmd), v_cmd in W at the current yaw
  const Vec2 v_c = in.v_W.head<2>();
  const Vec2 v_cmd_W = YawFrame(in.yaw).ToWorld(in.v_cmd_Y);
  const Vec2 offset_W = 0.5 * in.stance_duration * v_c + config.k_c * (v_c - v_cmd_W);
  // clamp in the touchdown yaw frame (reachable step)
  Vec2 offset_Y = td_frame.ToYaw(offset_W);
  offset_Y.x() = std::clamp(offset_Y.x(), -config.max_step_x, config.max_step_x);
  offset_Y.y() = std::clamp(offset_Y.y(), -config.max_step_y, config.max_step_y);
  // keep the foot on its own side of the trunk's centre line
  Vec2 rel_Y = hip_offset_Y + offset_Y;  // foothold relative to the trunk at touchdown, in Y
  const double side = leg == kLeft ? 1.0 : -1.0;
  if (side * rel_Y.y() < config.min_foot_width) rel_Y.y() = side * config.min_foot_width;
  const Vec2 p_xy = p_WB_td + td_frame.ToWorld(rel_Y);
  return Vec3(p_xy.x(), p_xy.y(), in.ground_height);
}

Vec3 CaptureFoothold(const SwingConfig& config, int leg, const Vec2& hip_offset_Y,
                     const FootholdInput& in) {
  const double t_td = std::max(in.time_to_touchdown, 0.0);
  const double h = std::max(in.p_WC.z() - in.p_WS.z(), 0.2);
  const double omega = std::sqrt(kGravity / h);
  // CoM at touchdown in the current yaw frame, relative to the stance foot: LIP laterally,
  // constant velocity forward (the MPC tracks the forward speed)
  const YawFrame now_frame(in.yaw);
  const Vec2 rel_Y = now_frame.ToYaw(in.p_WC - in.p_WS);
  const Vec2 v_Y = now_frame.ToYaw(in.v_W);
  const double ch = std::cosh(omega * t_td);
  const double sh = std::sinh(omega * t_td);
  const Vec2 rel_td(rel_Y.x() + v_Y.x() * t_td, rel_Y.y() * ch + v_Y.y() / omega * sh);
  const Vec2 v_td_Y(v_Y.x(), rel_Y.y() * omega * sh + v_Y.y() * ch);
  const Vec2 c_td = in.p_WS.head<2>() + now_frame.ToWorld(rel_td);
  // everything else in the touchdown yaw frame
  const double yaw_td = in.yaw + in.yaw_rate_cmd * t_td;
  const YawFrame td_frame(yaw_td);
  const Vec2 v = td_frame.ToYaw(now_frame.ToWorld(v_td_Y));
  const Vec2& v_cmd = in.v_cmd_Y;
  const double side = leg == kLeft ? 1.0 : -1.0;
  const double T = std::max(in.step_duration, 0.05);
  const double w = 0.5 * config.step_width;
  const double v_star = w * omega * std::tanh(0.5 * omega * T);
  const double K = config.lip_velocity_gain > 0.0 ? config.lip_velocity_gain
                                                  : 1.0 / (omega * std::tanh(omega * T));
  Vec2 offset;
  offset.x() = std::clamp(0.5 * in.stance_duration * v.x() + config.k_c * (v.x() - v_cmd.x()),
                          -config.max_step_x, config.max_step_x) +
               hip_offset_Y.x();
  offset.y() = side * (w - K * v_star) + K * (v.y() - v_cmd.y()) + 0.5 * T * v_cmd.y();
  Vec2 p_xy = c_td + td_frame.ToWorld(offset);
  // lateral limits in the touchdown yaw frame: from the stance foot, and the centre line
  const Vec2 c_now = in.p_WC.head<2>();
  Vec2 from_stance = td_frame.ToYaw(p_xy - in.p_WS.head<2>());
  double max_width = in.max_step_width >= 0.0 ? in.max_step_width : config.max_step_width;
  if (in.max_step_length > 0.0) {
    const double dx = from_stance.x();
    const double rest = in.max_step_length * in.max_step_length - dx * dx;
    max_width = std::min(max_width, std::sqrt(std::max(rest, 0.0)));
  }
  max_width = std::max(max_width, config.min_step_width);
  from_stance.y() = side * std::clamp(side * from_stance.y(), config.min_step_width, max_width);
  p_xy = in.p_WS.head<2>() + td_frame.ToWorld(from_stance);
  Vec2 from_trunk = td_frame.ToYaw(p_xy - c_now);
  if (side * from_trunk.y() < config.min_foot_width) {
    from_trunk.y() = side * config.min_foot_width;
    p_xy = c_now + td_frame.ToWorld(from_trunk);
  }
  return Vec3(p_xy.x(), p_xy.y(), in.ground_height);
}

SwingLeg::SwingLeg(const model::RobotModel& model, int leg, const SwingConfig& config)
    : model_(&model), leg_(leg), config_(config) {
  HECTOR_DEMAND(leg == kLeft || leg == kRight);
  // hip: the hip yaw joint origin in B, plus the configured offsets (outward for the width)
  const Vec3& p_BH = model.legs[leg].links[model::kHipYaw].p_PL;
  const double side = leg == kLeft ? 1.0 : -1.0;
  hip_offset_Y_ = Vec2(p_BH.x() + config.hip_offset_x, p_BH.y() + side * config.hip_extra_width);
}

void SwingLeg::Compute(const SwingInput& in, SwingOutput* out) {
  HECTOR_ASSERT(out != nullptr);
  const estimation::BaseState& base = in.base;
  model::ComputeLegKinematics(*model_, leg_, in.q, base.p_WB, base.R_WB, &kin_);
  const Vec3& p_WF = kin_.p_WE;
  const Mat3& R_WF = kin_.R_WE;
  const Vec3 v_WF = base.v_WB + base.w_W.cross(p_WF - base.p_WB) +
                    kin_.J_W.topRows<3>() * in.qd;
  const Vec3 w_WF = base.w_W + kin_.J_W.bottomRows<3>() * in.qd;
  out->p_WF = p_WF;
  out->v_WF = v_WF;

  // a new swing starts from the foot's pose (also when picked up mid-swing)
  const double s_raw = std::clamp(in.swing_phase, 0.0, 1.0);
  if (!active_ || s_raw + 1e-9 < last_phase_) {
    active_ = true;
    start_phase_ = std::min(s_raw, 0.95);
    p0_W_ = p_WF;
    yaw0_ = YawOf(R_WF);
  }
  last_phase_ = s_raw;
  // phase and duration of the part of the swing this controller plans
  const double s = (s_raw - start_phase_) / (1.0 - start_phase_);
  const double duration = (1.0 - start_phase_) * in.swing_duration;

  // foothold and touchdown yaw, re-planned every tick
  const double yaw = YawOf(base.R_WB);
  FootholdInput fh;
  fh.p_WB = base.p_WB;
  fh.yaw = yaw;
  fh.v_W = in.v_com_W;
  fh.v_cmd_Y = in.v_cmd_Y;
  fh.yaw_rate_cmd = in.yaw_rate_cmd;
  fh.time_to_touchdown = in.time_to_touchdown;
  fh.stance_duration = in.stance_duration;
  fh.ground_height = in.ground_height;
  fh.p_WC = in.p_WC;
  fh.p_WS = in.p_WS;
  fh.step_duration = in.step_duration;
  fh.max_step_width = in.max_step_width;
  fh.max_step_length = in.max_step_length;
  out->foothold_W = config_.lip_foothold ? CaptureFoothold(config_, leg_, hip_offset_Y_, fh)
                                         : RaibertFoothold(config_, leg_, hip_offset_Y_, fh);
  if (in.ground != nullptr) {
    out->foothold_W.z() = in.ground->HeightAt(out->foothold_W.x(), out->foothold_W.y());
  }
  const double apex = in.apex_height >= 0.0 ? in.apex_height : config_.apex_height;
  out->touchdown_yaw =
      TouchdownYaw(yaw, in.yaw_rate_cmd, in.time_to_touchdown, in.stance_duration);

  // trajectory point
  EvaluateSwingTrajectory(p0_W_, out->foothold_W, apex, s, duration, &out->p_des_W,
                          &out->v_des_W);
  // missed touchdown: keep reaching down for the ground
  if (in.late_s > 0.0) {
    out->p_des_W.z() -= config_.late_descent_speed * in.late_s;
    out->v_des_W.z() = -config_.late_descent_speed;
  }
  const double dyaw = WrapAngle(out->touchdown_yaw - yaw0_);
  out->yaw_des = yaw0_ + dyaw * SwingBlend(s);
  const double yaw_rate_des = duration > 1e-6 ? dyaw * SwingBlendRate(s) / duration : 0.0;

  // Cartesian PD in the yaw frame axes, expressed in W
  const Mat3 R_WY = RotZ(yaw);
  const Vec3 e_p_Y = R_WY.transpose() * (out->p_des_W - p_WF);
  const Vec3 e_v_Y = R_WY.transpose() * (out->v_des_W - v_WF);
  out->F_W = R_WY * (config_.kp.cwiseProduct(e_p_Y) + config_.kd.cwiseProduct(e_v_Y));

  // foot on the ground plane aimed at yaw_des: pitch (y) and yaw (z) rows only, foot frame
  const Mat3 R_des = PlaneFrame(out->yaw_des, in.ground_normal_W);
  const Eigen::AngleAxisd err(R_WF.transpose() * R_des);
  const Vec3 e_R_F = err.angle() * err.axis();
  const Vec3 e_w_F = R_WF.transpose() * (Vec3(0.0, 0.0, yaw_rate_des) - w_WF);
  out->M_F = Vec3(0.0, config_.kp_orientation * e_R_F.y() + config_.kd_orientation * e_w_F.y(),
                  config_.kp_orientation * e_R_F.z() + config_.kd_orientation * e_w_F.z());
  const Vec3 M_W = R_WF * out->M_F;

  // tau = J_v^T F + J_w^T M (no minus), plus the leg links' weight
  out->tau.noalias() = kin_.J_W.topRows<3>().transpose() * out->F_W;
  out->tau.noalias() += kin_.J_W.bottomRows<3>().transpose() * M_W;
  if (config_.gravity_compensation) {
    out->tau += ChainGravityTorque(model_->legs[leg_], kin_, base.R_WB);
  }
  // the trajectory's acceleration through the leg's inertia (trunk held; its own
  // acceleration and the velocity products are left to the PD)
  if (config_.inertia_feedforward && in.late_s <= 0.0) {
    const Mat3 R_BW = base.R_WB.transpose();
    const Vec3 a_W = EvaluateSwingAcceleration(p0_W_, out->foothold_W, apex, s, duration);
    const double yaw_accel =
        duration > 1e-6 ? dyaw * SwingBlendAccel(s) / (duration * duration) : 0.0;
    const Vec5 qdd = model::LegJointAccelerations(*model_, leg_, in.q, R_BW * a_W,
                                                  R_BW * Vec3(0.0, 0.0, yaw_accel));
    // the links' inertia plus each joint's reflected rotor inertia (armature: 0.01 kg m^2 on
    // the 9.1 joints, more than the leg's own yaw inertia about its hip axis)
    Eigen::Matrix<double, kLegJoints, kLegJoints> M = model::LegMassMatrix(*model_, leg_, in.q);
    for (int j = 0; j < kLegJoints; ++j) M(j, j) += model_->legs[leg_].links[j].limits.armature;
    out->tau.noalias() += M * qdd;
  }
}

}  // namespace hector::control

#include "hector/estimation/attitude_filter.h"

#include <algorithm>
#include <cmath>

#include "hector/common/error.h"
#include "hector/common/rotation.h"

namespace hector::estimation {
namespace {

// q * exp(theta / 2) for a rotation vector theta [rad] in the body frame
Quat IntegrateBody(const Quat& q, const Vec3& theta) {
  const double angle = theta.norm();
  Quat dq = Quat::Identity();
  if (angle > 1e-12) {
    const double half = 0.5 * angle;
    const Vec3 axis = theta / angle;
    dq = Quat(std::cos(half), std::sin(half) * axis.x(), std::sin(half) * axis.y(),
              std::sin(half) * axis.z());
  }
  return (q * dq).normalized();
}

}  // namespace

void AttitudeFilter::Setup(const AttitudeConfig& config, double dt) {
  HECTOR_DEMAND(dt > 0.0);
  config_ = config;
  dt_ = dt;
  const int n = std::max(2, static_cast<int>(std::ceil(config_.history_s / dt_)) + 1);
  history_.assign(static_cast<std::size_t>(n), YawEntry{});
  head_ = -1;
  count_ = 0;
}

void AttitudeFilter::Reset(double time, const Mat3& R_WB, const Vec3& gyro_bias_B) {
  HECTOR_DEMAND(!history_.empty());
  q_WB_ = Quat(R_WB).normalized();
  R_WB_ = q_WB_.toRotationMatrix();
  gyro_bias_B_ = gyro_bias_B;
  w_B_.setZero();
  gravity_weight_ = 0.0;
  last_yaw_error_ = 0.0;
  yaw_correction_ = 0.0;
  head_ = 0;
  count_ = 1;
  history_[0] = YawEntry{time, YawOf(R_WB_), 0.0};
}

void AttitudeFilter::Update(double time, const Vec3& gyro_B, const Vec3& gravity_ref_B,
                            bool stationary) {
  // tilt error: measured up direction versus the estimate's, both in B
  const Vec3 up_est_B = R_WB_.row(2).transpose();  // R_WB^T e_z
  const double f = gravity_ref_B.norm();
  gravity_weight_ = 0.0;
  Vec3 e_B = Vec3::Zero();
  if (f > 1e-6) {
    gravity_weight_ = std::max(0.0, 1.0 - std::abs(f - kGravity) / config_.accel_gate);
    e_B = gravity_weight_ * (gravity_ref_B / f).cross(up_est_B);
  }
  // gyro bias: integral of the tilt error, and the zero-rate update while still
  gyro_bias_B_ -= config_.tilt_bias_gain * dt_ * e_B;
  if (stationary) {
    const double k = std::min(1.0, config_.zaru_gain * dt_);
    gyro_bias_B_ += k * (gyro_B - gyro_bias_B_);
  }
  // integrate the corrected rate
  w_B_ = gyro_B - gyro_bias_B_;
  q_WB_ = IntegrateBody(q_WB_, (w_B_ + config_.tilt_gain * e_B) * dt_);
  R_WB_ = q_WB_.toRotationMatrix();
  // yaw history
  head_ = (head_ + 1) % static_cast<int>(history_.size());
  count_ = std::min(count_ + 1, static_cast<int>(history_.size()));
  history_[static_cast<std::size_t>(head_)] = YawEntry{time, YawOf(R_WB_), yaw_correction_};
}

bool AttitudeFilter::FuseYaw(double stamp, const Mat3& R_WB_vio) {
  if (count_ == 0) return false;
  const int n = static_cast<int>(history_.size());
  const double now = history_[static_cast<std::size_t>(head_)].time;
  const int back = static_cast<int>(std::lround((now - stamp) / dt_));
  if (back < 0 || back >= count_) return false;
  const YawEntry& entry = history_[static_cast<std::size_t>((head_ - back + n) % n)];
  // the filter's yaw at the stamp, with the corrections applied since then
  const double yaw_then = entry.yaw + (yaw_correction_ - entry.correction);
  const double error = WrapAngle(YawOf(R_WB_vio) - yaw_then);
  last_yaw_error_ = error;
  // rotate the current attitude about W z by a fraction of the error
  const double delta = config_.vio_yaw_gain * error;
  q_WB_ = (Quat(Eigen::AngleAxisd(delta, Vec3::UnitZ())) * q_WB_).normalized();
  R_WB_ = q_WB_.toRotationMatrix();
  yaw_correction_ += delta;
  // the gyro bias along the body's image of W z
  gyro_bias_B_ -= config_.vio_yaw_bias_gain * error * R_WB_.row(2).transpose();
  return true;
}

}  // namespace hector::estimation

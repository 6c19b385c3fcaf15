#include "hector/estimation/state_estimator.h"

#include <algorithm>
#include <cmath>

#include "hector/common/error.h"

namespace hector::estimation {
namespace {

constexpr double kStillTrust = 0.9;   // both feet at least this trusted to count as still
constexpr double kStillLowPassS = 0.05;  // s, low-pass of the standing-still signals

const Vec3 kGravityW(0.0, 0.0, -kGravity);

int FootIndex(int leg) { return leg == kLeft ? kFootLeft : kFootRight; }

template <typename Matrix>
void Symmetrize(Matrix* P) {
  *P = 0.5 * (*P + P->transpose()).eval();
}

}  // namespace

void StateEstimator::Setup(const EstimatorConfig& config, double dt) {
  HECTOR_DEMAND(dt > 0.0);
  config_ = config;
  imu_gate_ = ImuGate(config.imu_gate);
  dt_ = dt;
  AttitudeConfig attitude = config_.attitude;
  attitude.history_s = std::max(attitude.history_s, config_.vio.history_s);
  attitude_.Setup(attitude, dt_);
  const int n = std::max(2, static_cast<int>(std::ceil(config_.vio.history_s / dt_)) + 1);
  history_.assign(static_cast<std::size_t>(n), Tick{});
  head_ = -1;
  count_ = 0;
}

const StateEstimator::StateMatrix& StateEstimator::covariance() const {
  HECTOR_DEMAND(head_ >= 0);
  return history_[static_cast<std::size_t>(head_)].P;
}

void StateEstimator::Reset(double time, const Vec3& p_WB, const Mat3& R_WB,
                           const std::array<Vec3, kNumLegs>& p_BF) {
  HECTOR_DEMAND(!history_.empty());
  const KalmanConfig& kc = config_.kalman;
  attitude_.Reset(time, R_WB);
  imu_gate_.Reset();
  Tick& tick = history_[0];
  tick = Tick{};
  tick.time = time;
  tick.R_WB = attitude_.R_WB();
  tick.accel_B = tick.R_WB.transpose() * -kGravityW;
  tick.x.setZero();
  tick.x.segment<3>(kPos) = p_WB;
  tick.P.setZero();
  const double var_p = kc.initial_position_std * kc.initial_position_std;
  tick.P.block<3, 3>(kPos, kPos) = var_p * Mat3::Identity();
  tick.P.block<3, 3>(kVel, kVel) =
      kc.initial_velocity_std * kc.initial_velocity_std * Mat3::Identity();
  tick.P.block<3, 3>(kAccelBias, kAccelBias) =
      kc.accel_bias_init * kc.accel_bias_init * Mat3::Identity();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    // the feet are known relative to the trunk: their absolute error is the trunk's
    const int f = FootIndex(leg);
    tick.x.segment<3>(f) = p_WB + tick.R_WB * p_BF[static_cast<std::size_t>(leg)];
    tick.P.block<3, 3>(f, kPos) = var_p * Mat3::Identity();
    tick.P.block<3, 3>(kPos, f) = var_p * Mat3::Identity();
    tick.P.block<3, 3>(f, f) =
        (var_p + kc.leg_position_noise * kc.leg_position_noise) * Mat3::Identity();
    tick.legs[static_cast<std::size_t>(leg)].free = false;
  }
  tick.P.block<3, 3>(kFootLeft, kFootRight) = var_p * Mat3::Identity();
  tick.P.block<3, 3>(kFootRight, kFootLeft) = var_p * Mat3::Identity();
  head_ = 0;
  count_ = 1;
  still_since_ = -1.0;
  still_ = false;
  for (Vec3& v : v_BF_lp_) v.setZero();
  slip_latched_ = {false, false};
  w_B_lp_.setZero();
  v_prev_W_.setZero();
  a_lin_W_.setZero();
  last_vio_stamp_ = -std::numeric_limits<double>::infinity();
  estimate_ = Estimate{};
  estimate_.time = time;
  estimate_.p_WB = p_WB;
  estimate_.R_WB = tick.R_WB;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    estimate_.p_WF[static_cast<std::size_t>(leg)] = tick.x.segment<3>(FootIndex(leg));
  }
}

void StateEstimator::Predict(const Tick& tick, StateVector* x, StateMatrix* P) const {
  const KalmanConfig& kc = config_.kalman;
  const double dt = dt_;
  const Mat3& R = tick.R_WB;
  // a_W = R_WB (accel_B - b_B) + g_W
  const Vec3 a_W = R * (tick.accel_B - x->segment<3>(kAccelBias)) + kGravityW;
  x->segment<3>(kPos) += dt * x->segment<3>(kVel) + 0.5 * dt * dt * a_W;
  x->segment<3>(kVel) += dt * a_W;
  // P <- F P F^T with F = I + E; E is nonzero in rows p, v only:
  // E(p, v) = dt I, E(p, b) = -dt^2/2 R, E(v, b) = -dt R
  Eigen::Matrix<double, 6, kNumStates> G;  // E P
  G.topRows<3>().noalias() = dt * P->middleRows<3>(kVel);
  G.topRows<3>().noalias() -= (0.5 * dt * dt) * R * P->middleRows<3>(kAccelBias);
  G.bottomRows<3>().noalias() = -dt * R * P->middleRows<3>(kAccelBias);
  Mat6 EGt;  // E P E^T = E G^T
  EGt.topRows<3>().noalias() = dt * G.middleCols<3>(kVel).transpose();
  EGt.topRows<3>().noalias() -= (0.5 * dt * dt) * R * G.middleCols<3>(kAccelBias).transpose();
  EGt.bottomRows<3>().noalias() = -dt * R * G.middleCols<3>(kAccelBias).transpose();
  P->topRows<6>() += G;
  P->leftCols<6>() += G.transpose();
  P->topLeftCorner<6, 6>() += EGt;
  // process noise
  const double qa = kc.accel_noise * kc.accel_noise;
  const double qp = kc.position_noise * kc.position_noise * dt + qa * dt * dt * dt / 3.0;
  for (int i = 0; i < 3; ++i) {
    (*P)(kPos + i, kPos + i) += qp;
    (*P)(kVel + i, kVel + i) += qa * dt;
    (*P)(kAccelBias + i, kAccelBias + i) += kc.accel_bias_walk * kc.accel_bias_walk * dt;
  }
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const double qf = kc.foot_noise * kc.foot_noise * dt *
                      tick.legs[static_cast<std::size_t>(leg)].noise_scale;
    const int f = FootIndex(leg);
    for (int i = 0; i < 3; ++i) (*P)(f + i, f + i) += qf;
  }
}

void StateEstimator::UpdateLegs(const Tick& tick, StateVector* x, StateMatrix* P) const {
  const KalmanConfig& kc = config_.kalman;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const LegMeasurement& m = tick.legs[static_cast<std::size_t>(leg)];
    const int f = FootIndex(leg);
    if (m.free) {
      // swing: the foot follows the kinematics, with an infinite prior (tells nothing)
      const double r = kc.leg_position_noise * kc.leg_position_noise * (1.0 + kc.swing_inflation);
      x->segment<3>(f) = x->segment<3>(kPos) + m.z_p_W;
      P->middleRows<3>(f) = P->middleRows<3>(kPos);
      P->middleCols<3>(f) = P->middleCols<3>(kPos);
      P->block<3, 3>(f, f) += r * Mat3::Identity();
      continue;
    }
    // rows: p_WF - p_WB = z_p (3), v_WB = z_v (3)
    Eigen::Matrix<double, kNumStates, 6> PHt;
    PHt.leftCols<3>() = P->middleCols<3>(f) - P->middleCols<3>(kPos);
    PHt.rightCols<3>() = P->middleCols<3>(kVel);
    Mat6 S;
    S.topRows<3>() = PHt.middleRows<3>(f) - PHt.middleRows<3>(kPos);
    S.bottomRows<3>() = PHt.middleRows<3>(kVel);
    const double rp = kc.leg_position_noise * kc.leg_position_noise * m.noise_scale;
    const double rv = kc.leg_velocity_noise * kc.leg_velocity_noise * m.noise_scale;
    for (int i = 0; i < 3; ++i) {
      S(i, i) += rp;
      S(3 + i, 3 + i) += rv;
    }
    Vec6 nu;
    nu.head<3>() = m.z_p_W - (x->segment<3>(f) - x->segment<3>(kPos));
    nu.tail<3>() = m.z_v_W - x->segment<3>(kVel);
    const Eigen::LLT<Mat6> llt(S);
    const Eigen::Matrix<double, 6, kNumStates> Kt = llt.solve(PHt.transpose());
    x->noalias() += Kt.transpose() * nu;
    P->noalias() -= PHt * Kt;
  }
  Symmetrize(P);
}

void StateEstimator::FuseVio(const robot::VioReading& vio, double now) {
  const VioFusionConfig& vc = config_.vio;
  const int n = static_cast<int>(history_.size());
  const int back = std::max(0, static_cast<int>(std::lround((now - vio.stamp) / dt_)));
  if (back >= count_ || vio.stamp <= last_vio_stamp_) {
    ++estimate_.vio_rejected;
    return;
  }
  const int k = (head_ - back + n) % n;
  Tick& at = history_[static_cast<std::size_t>(k)];
  StateVector& x = at.x;
  StateMatrix& P = at.P;
  // velocity at the stamp
  {
    Mat3 S = P.block<3, 3>(kVel, kVel);
    S.diagonal().array() += vc.velocity_noise * vc.velocity_noise;
    const Eigen::LLT<Mat3> llt(S);
    const Eigen::Matrix<double, 3, kNumStates> Kt = llt.solve(P.middleRows<3>(kVel));
    const Vec3 nu = vio.v_WB - x.segment<3>(kVel);
    x.noalias() += Kt.transpose() * nu;
    P.noalias() -= Kt.transpose() * P.middleRows<3>(kVel).eval();
  }
  // position at the stamp: white noise plus the drift over the horizon; bounded step
  {
    const double drift = vc.drift_per_distance * x.segment<2>(kVel).norm() * vc.drift_horizon_s;
    Mat3 S = P.block<3, 3>(kPos, kPos);
    S.diagonal().array() += vc.position_noise * vc.position_noise + drift * drift;
    const Eigen::LLT<Mat3> llt(S);
    const Eigen::Matrix<double, 3, kNumStates> Kt = llt.solve(P.middleRows<3>(kPos));
    Vec3 nu = vio.p_WB - x.segment<3>(kPos);
    const double step = (Kt.transpose().topRows<3>() * nu).norm();
    if (step > vc.max_position_step) nu *= vc.max_position_step / step;
    x.noalias() += Kt.transpose() * nu;
    P.noalias() -= Kt.transpose() * P.middleRows<3>(kPos).eval();
  }
  Symmetrize(&P);
  // re-propagate the ticks since the stamp with their own inputs
  for (int i = back - 1; i >= 0; --i) {
    const Tick& prev = history_[static_cast<std::size_t>((head_ - i - 1 + n) % n)];
    Tick& cur = history_[static_cast<std::size_t>((head_ - i + n) % n)];
    cur.x = prev.x;
    cur.P = prev.P;
    Predict(cur, &cur.x, &cur.P);
    UpdateLegs(cur, &cur.x, &cur.P);
  }
  last_vio_stamp_ = vio.stamp;
  ++estimate_.vio_fused;
}

void StateEstimator::Update(const EstimatorInput& in, Estimate* out) {
  HECTOR_DEMAND(head_ >= 0);
  const KalmanConfig& kc = config_.kalman;
  // standing still: both feet trusted, slow legs and a slow trunk (low-passed)
  const double lp = std::min(1.0, dt_ / kStillLowPassS);
  bool still_now = true;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const LegInput& li = in.legs[static_cast<std::size_t>(leg)];
    Vec3& v_lp = v_BF_lp_[static_cast<std::size_t>(leg)];
    v_lp += lp * (li.v_BF - v_lp);
    still_now = still_now && li.trust >= kStillTrust && v_lp.norm() < config_.still_speed;
  }
  // IMU spikes replaced by the last plausible sample (imu_gate.h)
  Vec3 gyro_B = in.gyro_B, accel_B = in.accel_B;
  imu_gate_.Filter(dt_, &gyro_B, &accel_B);
  w_B_lp_ += lp * ((gyro_B - attitude_.gyro_bias_B()) - w_B_lp_);
  still_now = still_now && w_B_lp_.norm() < config_.still_rate;
  if (!still_now) {
    still_since_ = -1.0;
  } else if (still_since_ < 0.0) {
    still_since_ = in.time;
  }
  still_ = still_now && in.time - still_since_ >= config_.still_time;

  // attitude: gravity reference with the trunk's own acceleration removed
  Vec3 gravity_ref_B = accel_B;
  if (config_.compensate_linear_acceleration) {
    gravity_ref_B -= attitude_.R_WB().transpose() * a_lin_W_;
  }
  attitude_.Update(in.time, gyro_B, gravity_ref_B, still_);

  // this tick's inputs
  const int n = static_cast<int>(history_.size());
  const Tick& prev = history_[static_cast<std::size_t>(head_)];
  const int next = (head_ + 1) % n;
  Tick& tick = history_[static_cast<std::size_t>(next)];
  tick.time = in.time;
  tick.R_WB = attitude_.R_WB();
  tick.accel_B = accel_B;
  const Vec3& w_B = attitude_.w_B();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const LegInput& li = in.legs[static_cast<std::size_t>(leg)];
    LegMeasurement& m = tick.legs[static_cast<std::size_t>(leg)];
    m.z_p_W = tick.R_WB * li.p_BF;
    m.z_v_W = -(tick.R_WB * (li.v_BF + w_B.cross(li.p_BF)));
    m.free = li.trust < kc.min_trust;
    m.noise_scale = 1.0 + (1.0 - std::clamp(li.trust, 0.0, 1.0)) * kc.swing_inflation;
  }
  tick.x = prev.x;
  tick.P = prev.P;
  Predict(tick, &tick.x, &tick.P);

  // slip: the leg-odometry velocity against this tick's prior
  for (int leg = 0; leg < kNumLegs; ++leg) {
    LegMeasurement& m = tick.legs[static_cast<std::size_t>(leg)];
    bool slipping = false;
    const double before = m.noise_scale;
    if (!m.free) {
      Mat3 S = tick.P.block<3, 3>(kVel, kVel);
      S.diagonal().array() += kc.leg_velocity_noise * kc.leg_velocity_noise * m.noise_scale;
      const Vec3 nu = m.z_v_W - tick.x.segment<3>(kVel);
      const double d2 = nu.dot(S.llt().solve(nu));
      // hysteresis: a flagged foot stays flagged until its innovation is plausible again
      slipping = d2 > (slip_latched_[static_cast<std::size_t>(leg)] ? kc.slip_release
                                                                    : kc.slip_gate);
      if (slipping) {
        m.noise_scale *= kc.slip_inflation;
        // release the foot state now (the replay's Predict adds the same from noise_scale)
        const double qf = kc.foot_noise * kc.foot_noise * dt_ * (m.noise_scale - before);
        tick.P.block<3, 3>(FootIndex(leg), FootIndex(leg)).diagonal().array() += qf;
      }
    }
    slip_latched_[static_cast<std::size_t>(leg)] = slipping;
    estimate_.slipping[static_cast<std::size_t>(leg)] = slipping;
  }
  UpdateLegs(tick, &tick.x, &tick.P);
  head_ = next;
  count_ = std::min(count_ + 1, n);

  // VIO at its stamp
  if (in.vio.fresh && config_.vio.enabled) {
    FuseVio(in.vio, in.time);
    if (config_.vio.fuse_yaw) {
      const Vec4& q = in.vio.quat_WB;
      attitude_.FuseYaw(in.vio.stamp, Quat(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix());
    }
  }
  WriteEstimate(in, out);
}

void StateEstimator::WriteEstimate(const EstimatorInput& in, Estimate* out) {
  const Tick& tick = history_[static_cast<std::size_t>(head_)];
  const Vec3 v_W = tick.x.segment<3>(kVel);
  // the filter's acceleration, low-passed, for the next tilt reference
  const double alpha = std::min(1.0, dt_ / config_.linear_acceleration_tau);
  a_lin_W_ += alpha * ((v_W - v_prev_W_) / dt_ - a_lin_W_);
  v_prev_W_ = v_W;
  Estimate& e = estimate_;
  e.time = in.time;
  e.p_WB = tick.x.segment<3>(kPos);
  e.v_WB = v_W;
  e.R_WB = attitude_.R_WB();
  e.w_B = attitude_.w_B();
  e.gyro_bias_B = attitude_.gyro_bias_B();
  e.accel_bias_B = tick.x.segment<3>(kAccelBias);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    e.p_WF[static_cast<std::size_t>(leg)] = tick.x.segment<3>(FootIndex(leg));
  }
  if (std::isfinite(last_vio_stamp_)) e.vio_age_s = in.time - last_vio_stamp_;
  for (int i = 0; i < 3; ++i) {
    e.position_std[i] = std::sqrt(std::max(0.0, tick.P(kPos + i, kPos + i)));
    e.velocity_std[i] = std::sqrt(std::max(0.0, tick.P(kVel + i, kVel + i)));
  }
  if (out != nullptr) *out = e;
}

}  // namespace hector::estimation

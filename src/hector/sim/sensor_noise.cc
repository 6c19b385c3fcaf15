#include "hector/sim/sensor_noise.h"

#include <cmath>
#include <numbers>

#include "hector/common/error.h"

namespace hector::sim {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

bool IsKnee(int j) {
  return j == robot::LegJointIndex(kLeft, 3) || j == robot::LegJointIndex(kRight, 3);
}

Vec3 Normal3(std::normal_distribution<double>* normal, std::mt19937_64* rng) {
  const double x = (*normal)(*rng);
  const double y = (*normal)(*rng);
  const double z = (*normal)(*rng);
  return Vec3(x, y, z);
}

}  // namespace

std::uint64_t StreamSeed(int seed, int stream) {
  // splitmix64 of (seed, stream): well-separated streams for nearby seeds
  std::uint64_t z = static_cast<std::uint64_t>(seed) * 0x9E3779B97F4A7C15ULL +
                    static_cast<std::uint64_t>(stream + 1) * 0xD1B54A32D192ED03ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

Vec4 PerturbQuat(const Vec4& quat_WB, double sigma, std::mt19937_64* rng) {
  if (sigma <= 0.0) return quat_WB;
  std::normal_distribution<double> normal(0.0, sigma);
  const Vec3 delta(normal(*rng), normal(*rng), normal(*rng));
  const double angle = delta.norm();
  const Quat q(quat_WB[0], quat_WB[1], quat_WB[2], quat_WB[3]);
  Quat dq = Quat::Identity();
  if (angle > 0.0) dq = Quat(Eigen::AngleAxisd(angle, delta / angle));
  const Quat r = (q * dq).normalized();
  return Vec4(r.w(), r.x(), r.y(), r.z());
}

// ---------------------------------------------------------------- IMU

void ImuNoise::Reset(const ImuNoiseConfig& config, std::uint64_t seed) {
  config_ = config;
  rng_.seed(seed);
  orientation_rng_.seed(seed ^ 0x9e3779b97f4a7c15ULL);
  normal_.reset();
  gyro_bias_B_ = config_.gyro_bias_init * Normal3(&normal_, &rng_);
  accel_bias_B_ = config_.accel_bias_init * Normal3(&normal_, &rng_);
}

void ImuNoise::Apply(double dt, robot::ImuReading* reading) {
  if (!config_.enabled) return;
  // bias random walk: std grows with sqrt(t)
  const double sqrt_dt = std::sqrt(dt);
  gyro_bias_B_ += config_.gyro_bias_walk * sqrt_dt * Normal3(&normal_, &rng_);
  accel_bias_B_ += config_.accel_bias_walk * sqrt_dt * Normal3(&normal_, &rng_);
  // white noise on top of the bias
  reading->gyro_B += gyro_bias_B_ + config_.gyro_noise * Normal3(&normal_, &rng_);
  reading->accel_B += accel_bias_B_ + config_.accel_noise * Normal3(&normal_, &rng_);
}

void ImuNoise::MeasureOrientation(const Vec4& quat_WB, robot::OrientationReading* reading) {
  reading->valid = config_.orientation_sensor;
  if (!reading->valid) return;
  reading->quat_WB = config_.enabled ? PerturbQuat(quat_WB, config_.orientation_noise_deg *
                                                                kDegToRad, &orientation_rng_)
                                     : quat_WB;
}

// ---------------------------------------------------------------- encoders

void EncoderModel::Reset(const EncoderConfig& config, const JointVector& q0,
                         std::uint64_t seed) {
  config_ = config;
  rng_.seed(seed);
  normal_.reset();
  q_prev_ = config_.enabled ? Quantize(q0) : q0;
}

double EncoderModel::Resolution(int j) const {
  const double gear = IsKnee(j) ? config_.knee_gear : config_.gear;
  return 2.0 * std::numbers::pi / (std::ldexp(1.0, config_.bits) * gear);
}

JointVector EncoderModel::Quantize(const JointVector& q) const {
  JointVector out;
  for (int j = 0; j < kMaxJoints; ++j) {
    const double res = Resolution(j);
    out[j] = std::round(q[j] / res) * res;
  }
  return out;
}

void EncoderModel::Measure(const JointVector& q_true, const JointVector& qd_true, double dt,
                           JointVector* q, JointVector* qd) {
  if (!config_.enabled) {
    *q = q_true;
    *qd = qd_true;
    q_prev_ = q_true;
    return;
  }
  const JointVector q_meas = Quantize(q_true);
  // velocity from the quantized positions, as a motor board does
  *qd = (q_meas - q_prev_) / dt;
  if (config_.velocity_noise > 0.0) {
    for (int j = 0; j < kMaxJoints; ++j) (*qd)[j] += config_.velocity_noise * normal_(rng_);
  }
  *q = q_meas;
  q_prev_ = q_meas;
}

// ---------------------------------------------------------------- VIO

void VioModel::Setup(const VioConfig& config, double control_period) {
  HECTOR_DEMAND(control_period > 0.0);
  config_ = config;
  control_period_ = control_period;
  delay_ticks_ = static_cast<int>(std::lround(config_.latency / control_period));
  period_ticks_ = std::max(1, static_cast<int>(std::lround(1.0 / (config_.rate_hz *
                                                                   control_period))));
  history_.assign(static_cast<std::size_t>(delay_ticks_ + 1), Sample{});
}

void VioModel::Reset(std::uint64_t seed) {
  rng_.seed(seed);
  normal_.reset();
  uniform_.reset();
  for (Sample& s : history_) s = Sample{};
  // drift direction: random, mostly horizontal (visual odometry drifts least in height)
  Vec3 dir(normal_(rng_), normal_(rng_), 0.3 * normal_(rng_));
  if (dir.norm() < 1e-9) dir = Vec3::UnitX();
  drift_direction_W_ = dir.normalized();
  drift_W_.setZero();
  have_last_sample_ = false;
  outage_until_ = -1.0;
}

bool VioModel::InOutage(double t) const {
  if (t < outage_until_) return true;
  for (const VioDropout& d : config_.dropouts) {
    if (t >= d.t && t < d.t + d.duration) return true;
  }
  return false;
}

void VioModel::Update(std::int64_t tick, const Vec3& p_WB, const Vec4& quat_WB,
                      const Vec3& v_WB, robot::VioReading* reading) {
  const auto n = static_cast<std::int64_t>(history_.size());
  Sample& slot = history_[static_cast<std::size_t>(tick % n)];
  slot.p_WB = p_WB;
  slot.quat_WB = quat_WB;
  slot.v_WB = v_WB;
  reading->fresh = false;
  if (!config_.enabled) return;
  const std::int64_t sample_tick = tick - delay_ticks_;
  if (sample_tick < 0 || sample_tick % period_ticks_ != 0) return;
  // the sample measured delay_ticks_ ago is the oldest entry of the ring
  const Sample& s = history_[static_cast<std::size_t>(sample_tick % n)];
  // drift grows with the distance travelled between samples
  if (have_last_sample_) {
    drift_W_ += config_.drift_per_distance * (s.p_WB - last_sample_p_WB_).norm() *
                drift_direction_W_;
  }
  last_sample_p_WB_ = s.p_WB;
  have_last_sample_ = true;
  // always draw the same numbers, so a dropout does not shift the noise sequence
  const Vec3 p_noise = config_.position_noise * Normal3(&normal_, &rng_);
  const Vec3 v_noise = config_.velocity_noise * Normal3(&normal_, &rng_);
  const Vec4 q_noisy = PerturbQuat(s.quat_WB, config_.orientation_noise_deg * kDegToRad, &rng_);
  const bool dropped = uniform_(rng_) < config_.dropout_probability;
  const double t_sample = static_cast<double>(sample_tick) * control_period_;
  if (uniform_(rng_) < config_.outage_rate_hz / config_.rate_hz && !InOutage(t_sample)) {
    outage_until_ = t_sample + config_.outage_duration;
  }
  if (dropped || InOutage(t_sample)) return;
  reading->fresh = true;
  reading->stamp = t_sample;
  reading->p_WB = s.p_WB + drift_W_ + p_noise;
  reading->v_WB = s.v_WB + v_noise;
  reading->quat_WB = q_noisy;
}

}  // namespace hector::sim

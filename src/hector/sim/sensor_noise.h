// Sensor models of the MuJoCo plant (SPEC section 14): IMU noise and bias, joint encoders
// (quantization through the gear, finite-difference velocity) and VIO (rate, latency, noise,
// drift, dropouts). Pure C++: they corrupt true values handed in by the plant. Each model owns
// its RNG (std::mt19937_64), so runs are deterministic per seed and enabling one model does
// not change the noise of another. Nothing allocates after Setup()/Reset().
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "hector/common/types.h"
#include "hector/robot/robot_interface.h"
#include "hector/sim/sim_config.h"

namespace hector::sim {

/// Derives an independent 64-bit seed for stream `stream` of a run seeded with `seed`.
std::uint64_t StreamSeed(int seed, int stream);

/// Rotates a (w, x, y, z) quaternion by a small random rotation with per-axis std `sigma`
/// [rad] drawn from `rng` (applied in the body frame: q * exp(delta / 2)).
Vec4 PerturbQuat(const Vec4& quat_WB, double sigma, std::mt19937_64* rng);

/// IMU noise: white noise plus a bias that starts random and random-walks.
class ImuNoise {
 public:
  /// Draws the initial biases.
  void Reset(const ImuNoiseConfig& config, std::uint64_t seed);
  /// Corrupts a true reading in place; `dt` is the sample period [s].
  void Apply(double dt, robot::ImuReading* reading);
  /// The opt-in orientation sensor (ImuNoiseConfig::orientation_sensor): the true orientation
  /// with noise, or an invalid reading when the sensor is off.
  void MeasureOrientation(const Vec4& quat_WB, robot::OrientationReading* reading);
  const Vec3& gyro_bias_B() const { return gyro_bias_B_; }
  const Vec3& accel_bias_B() const { return accel_bias_B_; }

 private:
  ImuNoiseConfig config_;
  std::mt19937_64 rng_;
  std::mt19937_64 orientation_rng_;  // its own stream: the sensor does not change the others
  std::normal_distribution<double> normal_{0.0, 1.0};
  Vec3 gyro_bias_B_ = Vec3::Zero();
  Vec3 accel_bias_B_ = Vec3::Zero();
};

/// Motor-side encoders seen through the gear: position quantized to 2 pi / (2^bits gear),
/// velocity by finite difference of the quantized position over one sample period.
class EncoderModel {
 public:
  /// `q0` initializes the finite-difference memory (velocity 0 on the first sample).
  void Reset(const EncoderConfig& config, const JointVector& q0, std::uint64_t seed);
  /// Joint resolution [rad] of joint index j (knees use the knee gear).
  double Resolution(int j) const;
  /// Measures q [rad] and qd [rad/s] from the true values; `dt` is the sample period [s].
  void Measure(const JointVector& q_true, const JointVector& qd_true, double dt, JointVector* q,
               JointVector* qd);

 private:
  JointVector Quantize(const JointVector& q) const;

  EncoderConfig config_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  JointVector q_prev_ = JointVector::Zero();
};

/// VIO of the trunk pose: samples the true pose every 1/rate_hz, delivers it `latency` later
/// with white noise and a drift growing with the distance travelled; drops a sample with
/// `dropout_probability`. Works in whole control ticks.
class VioModel {
 public:
  /// Sizes the delay line for `control_period` [s] (allocates).
  void Setup(const VioConfig& config, double control_period);
  /// Clears the history and draws the drift direction.
  void Reset(std::uint64_t seed);
  /// Records the true trunk pose at control tick `tick` (time tick * control_period) and
  /// writes the reading delivered at that tick (`fresh` only when a sample arrives).
  void Update(std::int64_t tick, const Vec3& p_WB, const Vec4& quat_WB, const Vec3& v_WB,
              robot::VioReading* reading);
  int delay_ticks() const { return delay_ticks_; }
  int period_ticks() const { return period_ticks_; }
  /// Accumulated drift [m] added to the position.
  const Vec3& drift_W() const { return drift_W_; }
  /// Whether the VIO delivers no sample measured at time t [s] (a scheduled or random
  /// outage).
  bool InOutage(double t) const;

 private:
  struct Sample {
    Vec3 p_WB = Vec3::Zero();
    Vec4 quat_WB = Vec4(1, 0, 0, 0);
    Vec3 v_WB = Vec3::Zero();
  };
  VioConfig config_;
  double control_period_ = 1e-3;
  int delay_ticks_ = 0;
  int period_ticks_ = 1;
  std::vector<Sample> history_;  // ring buffer of delay_ticks_ + 1 poses, sized in Setup()
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
  Vec3 drift_direction_W_ = Vec3::UnitX();
  Vec3 drift_W_ = Vec3::Zero();
  Vec3 last_sample_p_WB_ = Vec3::Zero();
  bool have_last_sample_ = false;
  double outage_until_ = -1.0;  // s, end of the random outage under way
};

}  // namespace hector::sim

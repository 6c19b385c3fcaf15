// Synthetic sensor streams for the estimator tests: a known trunk and foot trajectory (stand,
// then walk along W x with sway, bob, roll/pitch and a slowly oscillating yaw, feet planted
// and alternating), and what a robot's sensors would report of it (6-axis IMU with white noise
// and a random-walking bias, leg kinematics with noise, VIO at 200 Hz with latency, noise, 1 %
// drift and dropouts). Derivatives of the analytic trajectory are central differences (step
// 1e-4 s: errors ~1e-7). Fixed seeds: runs are deterministic.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "hector/common/rotation.h"
#include "hector/common/types.h"
#include "hector/estimation/state_estimator.h"

namespace hector::estimation::test {

/// The trajectory: timing, speed and an optional slip of one stance foot.
struct WalkOptions {
  double stand_s = 1.0;        // s, standing still at the start
  double ramp_s = 1.0;         // s, speed ramp
  double speed = 0.5;          // m/s along W x
  double duration = 22.0;      // s, total
  double gait_period = 0.6;    // s, swing 40 %, double support 10 % twice
  double trunk_height = 0.55;  // m
  double yaw_amplitude = 0.3;  // rad, yaw oscillation while walking (period 10 s)
  int slip_leg = -1;           // leg that slides during [slip_start, slip_end] (-1: none)
  double slip_start = 0.0;     // s (must lie in one stance phase of slip_leg)
  double slip_end = 0.0;       // s
  double slip_speed = 0.3;     // m/s along W x
};

/// True state at one instant.
struct Truth {
  Vec3 p_WB, v_WB, a_WB;  // trunk origin, m, m/s, m/s^2
  Mat3 R_WB;
  Vec3 w_B;               // rad/s
  std::array<Vec3, kNumLegs> p_WF, v_WF;
  std::array<bool, kNumLegs> stance;
  std::array<Vec3, kNumLegs> p_BF, v_BF;  // kinematics as the legs see them
};

/// The known trajectory (see the file comment).
class SyntheticWalk {
 public:
  explicit SyntheticWalk(const WalkOptions& o) : o_(o) {}
  const WalkOptions& options() const { return o_; }

  /// Walking weight: 0 while standing, smoothly 1 after the ramp.
  double Weight(double t) const {
    const double u = std::clamp((t - o_.stand_s) / o_.ramp_s, 0.0, 1.0);
    return u * u * (3.0 - 2.0 * u);
  }
  /// Distance along x walked by time t.
  double Forward(double t) const {
    const double u = std::clamp((t - o_.stand_s) / o_.ramp_s, 0.0, 1.0);
    const double in_ramp = o_.speed * o_.ramp_s * (u * u * u - 0.5 * u * u * u * u);
    const double after = std::max(0.0, t - o_.stand_s - o_.ramp_s);
    return in_ramp + o_.speed * after;
  }
  Vec3 TrunkPosition(double t) const {
    const double w = Weight(t);
    const double ph = 2.0 * std::numbers::pi * (t - o_.stand_s) / o_.gait_period;
    return Vec3(Forward(t), 0.02 * w * std::sin(ph),
                o_.trunk_height + 0.01 * w * std::sin(2.0 * ph));
  }
  Vec3 TrunkRpy(double t) const {
    const double w = Weight(t);
    const double ph = 2.0 * std::numbers::pi * (t - o_.stand_s) / o_.gait_period;
    return Vec3(0.01 + 0.03 * w * std::sin(ph), 0.02 + 0.02 * w * std::sin(2.0 * ph + 0.3),
                0.1 + o_.yaw_amplitude * w * std::sin(2.0 * std::numbers::pi * (t - o_.stand_s) /
                                                      10.0));
  }
  /// Whether leg is in stance at t, and the index of its last swing (-1: none yet).
  bool Stance(int leg, double t, int* swing_index, double* swing_phase) const {
    *swing_index = -1;
    *swing_phase = 0.0;
    const double t0 = o_.stand_s + 0.5 * o_.ramp_s;  // stepping starts mid-ramp
    if (t < t0) return true;
    const double offset = leg == kLeft ? 0.0 : 0.5;
    const double c = (t - t0) / o_.gait_period - offset;
    if (c < 0.0) return true;
    const double k = std::floor(c);
    const double f = c - k;
    if (f < 0.4) {
      *swing_index = static_cast<int>(k);
      *swing_phase = f / 0.4;
      return false;
    }
    *swing_index = static_cast<int>(k);
    return true;
  }
  /// Foothold after swing k (k = -1: the initial one).
  Vec3 Foothold(int leg, int k) const {
    const double y = leg == kLeft ? 0.1 : -0.1;
    if (k < 0) return Vec3(TrunkPosition(0.0).x(), y, 0.0);
    const double t0 = o_.stand_s + 0.5 * o_.ramp_s;
    const double offset = leg == kLeft ? 0.0 : 0.5;
    const double t_td = t0 + (k + offset + 0.4) * o_.gait_period;
    return Vec3(Forward(t_td) + 0.05 * Weight(t_td), y, 0.0) + SlipOffset(leg, k, 1e9);
  }
  /// Displacement of the stance after swing k by the slip, at time t.
  Vec3 SlipOffset(int leg, int k, double t) const {
    if (leg != o_.slip_leg) return Vec3::Zero();
    int idx = 0;
    double phase = 0.0;
    Stance(leg, 0.5 * (o_.slip_start + o_.slip_end), &idx, &phase);
    if (idx != k) return Vec3::Zero();
    const double d = std::clamp(t, o_.slip_start, o_.slip_end) - o_.slip_start;
    return Vec3(o_.slip_speed * d, 0.0, 0.0);
  }
  Vec3 FootPosition(int leg, double t) const {
    int k = 0;
    double s = 0.0;
    if (Stance(leg, t, &k, &s)) {
      // the foothold itself without the slip offset, plus the slip so far
      return Foothold(leg, k) - SlipOffset(leg, k, 1e9) + SlipOffset(leg, k, t);
    }
    const Vec3 from = Foothold(leg, k - 1);
    const Vec3 to = Foothold(leg, k) - SlipOffset(leg, k, 1e9);
    const double u = s * s * (3.0 - 2.0 * s);
    Vec3 p = from + u * (to - from);
    p.z() += 0.06 * std::sin(std::numbers::pi * s);
    return p;
  }
  bool InStance(int leg, double t) const {
    int k = 0;
    double s = 0.0;
    return Stance(leg, t, &k, &s);
  }

  Truth At(double t) const {
    constexpr double h = 1e-4;
    Truth x;
    x.p_WB = TrunkPosition(t);
    x.v_WB = (TrunkPosition(t + h) - TrunkPosition(t - h)) / (2.0 * h);
    x.a_WB = (TrunkPosition(t + h) - 2.0 * x.p_WB + TrunkPosition(t - h)) / (h * h);
    const Vec3 rpy = TrunkRpy(t);
    x.R_WB = RotationFromEulerZyx(rpy);
    const Vec3 rpy_dot = (TrunkRpy(t + h) - TrunkRpy(t - h)) / (2.0 * h);
    x.w_B = x.R_WB.transpose() * (EulerRateToWorldOmega(rpy) * rpy_dot);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const auto i = static_cast<std::size_t>(leg);
      x.p_WF[i] = FootPosition(leg, t);
      x.v_WF[i] = (FootPosition(leg, t + h) - FootPosition(leg, t - h)) / (2.0 * h);
      x.stance[i] = InStance(leg, t);
      x.p_BF[i] = x.R_WB.transpose() * (x.p_WF[i] - x.p_WB);
      // d/dt R^T (p_F - p_B) = R^T (v_F - v_B) - w_B x p_BF
      x.v_BF[i] = x.R_WB.transpose() * (x.v_WF[i] - x.v_WB) - x.w_B.cross(x.p_BF[i]);
    }
    return x;
  }

 private:
  WalkOptions o_;
};

/// Sensor corruption and VIO timing of a run.
struct SensorOptions {
  std::uint64_t seed = 1;
  Vec3 gyro_bias_B = Vec3(0.004, -0.003, 0.003);   // rad/s, initial
  Vec3 accel_bias_B = Vec3(0.08, -0.05, 0.15);     // m/s^2, initial
  double gyro_noise = 0.005;
  double gyro_bias_walk = 1e-4;
  double accel_noise = 0.05;
  double accel_bias_walk = 1e-3;
  double leg_position_noise = 0.002;  // m
  double leg_velocity_noise = 0.03;   // m/s
  bool vio = true;
  double vio_period = 0.005;   // s
  double vio_latency = 0.02;   // s
  double vio_position_noise = 0.005;
  double vio_velocity_noise = 0.02;
  double vio_orientation_noise = 0.2 * std::numbers::pi / 180.0;
  double vio_drift = 0.01;     // per metre
  double dropout_start = 1e9;  // s, no VIO sample delivered in [start, end)
  double dropout_end = 1e9;
  bool vio_stamp_as_arrival = false;  // hand the sample in as if it were current (wrong)
};

/// One run's record, per tick.
struct RunRecord {
  std::vector<double> t;
  std::vector<Vec3> p_err, v_err;  // estimate - truth
  std::vector<Vec3> rpy_err;       // rad (yaw wrapped)
  std::vector<Vec3> vio_drift;     // VIO's drift at the tick
  std::vector<std::array<bool, kNumLegs>> slipping;
  std::vector<double> vio_v_err;   // |VIO velocity - truth at stamp| per delivered sample
  Estimate final_estimate;
  Vec3 final_gyro_bias, final_accel_bias;  // the truth at the end
  double distance = 0.0;           // m, horizontal path length
};

/// Runs the estimator on a synthetic walk. Reset pose errors: `p_offset` [m] added to the
/// position, `rpy_offset` [rad] to the orientation (Z-Y-X on top of the truth).
inline RunRecord RunSynthetic(const WalkOptions& walk_options, const SensorOptions& so,
                              const EstimatorConfig& config,
                              const Vec3& p_offset = Vec3::Zero(),
                              const Vec3& rpy_offset = Vec3::Zero()) {
  constexpr double dt = 1e-3;
  const SyntheticWalk walk(walk_options);
  std::mt19937_64 rng(so.seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  auto noise3 = [&](double s) { return Vec3(s * normal(rng), s * normal(rng), s * normal(rng)); };
  // a random, mostly horizontal drift direction
  Vec3 drift_dir(normal(rng), normal(rng), 0.3 * normal(rng));
  drift_dir.normalize();

  StateEstimator estimator;
  estimator.Setup(config, dt);
  const Truth t0 = walk.At(0.0);
  std::array<Vec3, kNumLegs> p_BF0 = t0.p_BF;
  estimator.Reset(0.0, t0.p_WB + p_offset, t0.R_WB * RotationFromEulerZyx(rpy_offset), p_BF0);

  const int ticks = static_cast<int>(std::lround(walk_options.duration / dt));
  const int vio_period = static_cast<int>(std::lround(so.vio_period / dt));
  const int vio_delay = static_cast<int>(std::lround(so.vio_latency / dt));
  // VIO samples taken but not yet delivered (a small queue of the sample ticks)
  struct VioSample {
    int tick;
    Vec3 p, v;
    Vec4 q;
  };
  std::vector<VioSample> pending;
  Vec3 drift = Vec3::Zero();
  Vec3 last_vio_p = t0.p_WB;
  Vec3 gyro_bias = so.gyro_bias_B;
  Vec3 accel_bias = so.accel_bias_B;
  RunRecord rec;
  rec.t.reserve(static_cast<std::size_t>(ticks));
  Vec3 last_p = t0.p_WB;
  EstimatorInput in;
  Estimate est;
  for (int k = 1; k <= ticks; ++k) {
    const double t = k * dt;
    const Truth x = walk.At(t);
    rec.distance += (x.p_WB - last_p).head<2>().norm();
    last_p = x.p_WB;
    // IMU
    gyro_bias += so.gyro_bias_walk * std::sqrt(dt) * noise3(1.0);
    accel_bias += so.accel_bias_walk * std::sqrt(dt) * noise3(1.0);
    in.time = t;
    in.gyro_B = x.w_B + gyro_bias + noise3(so.gyro_noise);
    in.accel_B = x.R_WB.transpose() * (x.a_WB + Vec3(0, 0, kGravity)) + accel_bias +
                 noise3(so.accel_noise);
    // legs
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const auto i = static_cast<std::size_t>(leg);
      in.legs[i].p_BF = x.p_BF[i] + noise3(so.leg_position_noise);
      in.legs[i].v_BF = x.v_BF[i] + noise3(so.leg_velocity_noise);
      in.legs[i].trust = x.stance[i] ? 1.0 : 0.0;
    }
    // VIO: sample now, deliver after the latency
    in.vio.fresh = false;
    if (so.vio && k % vio_period == 0) {
      drift += so.vio_drift * (x.p_WB - last_vio_p).norm() * drift_dir;
      last_vio_p = x.p_WB;
      VioSample s;
      s.tick = k;
      s.p = x.p_WB + drift + noise3(so.vio_position_noise);
      s.v = x.v_WB + noise3(so.vio_velocity_noise);
      const Vec3 dq = noise3(so.vio_orientation_noise);
      const Quat q = Quat(x.R_WB) * Quat(Eigen::AngleAxisd(dq.norm(), dq.normalized()));
      s.q = Vec4(q.w(), q.x(), q.y(), q.z());
      pending.push_back(s);
      rec.vio_v_err.push_back((s.v - x.v_WB).norm());
    }
    if (!pending.empty() && pending.front().tick + vio_delay <= k) {
      const VioSample s = pending.front();
      pending.erase(pending.begin());
      const bool dropped = t >= so.dropout_start && t < so.dropout_end;
      if (!dropped) {
        in.vio.fresh = true;
        in.vio.stamp = so.vio_stamp_as_arrival ? t : s.tick * dt;
        in.vio.p_WB = s.p;
        in.vio.v_WB = s.v;
        in.vio.quat_WB = s.q;
      }
    }
    estimator.Update(in, &est);
    // record
    rec.t.push_back(t);
    rec.p_err.push_back(est.p_WB - x.p_WB);
    rec.v_err.push_back(est.v_WB - x.v_WB);
    const Vec3 rpy_est = EulerZyxFromRotation(est.R_WB);
    const Vec3 rpy_true = EulerZyxFromRotation(x.R_WB);
    Vec3 e = rpy_est - rpy_true;
    e.z() = WrapAngle(e.z());
    rec.rpy_err.push_back(e);
    rec.vio_drift.push_back(drift);
    rec.slipping.push_back(est.slipping);
  }
  rec.final_estimate = est;
  rec.final_gyro_bias = gyro_bias;
  rec.final_accel_bias = accel_bias;
  return rec;
}

/// RMS of |v| over the ticks with t in [from, to).
inline double Rms(const RunRecord& r, const std::vector<Vec3>& v, double from,
                  double to = std::numeric_limits<double>::infinity()) {
  double sum = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < r.t.size(); ++i) {
    if (r.t[i] < from || r.t[i] >= to) continue;
    sum += v[i].squaredNorm();
    ++n;
  }
  return n > 0 ? std::sqrt(sum / n) : 0.0;
}

/// Index of the first tick at or after time t.
inline std::size_t TickAt(const RunRecord& r, double t) {
  return static_cast<std::size_t>(std::lower_bound(r.t.begin(), r.t.end(), t - 1e-9) -
                                  r.t.begin());
}

}  // namespace hector::estimation::test

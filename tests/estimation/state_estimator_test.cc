// The state estimator on synthetic streams (synthetic_walk.h) from a known trajectory: a
// 1 s stand, then a 10 m walk at 0.5 m/s with sway, bob, roll/pitch and yaw oscillation; IMU
// with noise and bias, legs with noise, VIO at 200 Hz with latency, noise and 1 % drift.
// Issue #13 items 2, 3 (slip) and 7 (allocation).
#include "hector/estimation/state_estimator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "common/alloc_counter.h"
#include "estimation/synthetic_walk.h"

namespace hector::estimation {
namespace {

using test::RunRecord;
using test::RunSynthetic;
using test::SensorOptions;
using test::WalkOptions;

constexpr double kDeg = std::numbers::pi / 180.0;

WalkOptions TenMetreWalk() {
  WalkOptions w;
  w.duration = w.stand_s + w.ramp_s + 20.0;  // 10.25 m at 0.5 m/s
  return w;
}

EstimatorConfig VioOff() {
  EstimatorConfig c;
  c.vio.enabled = false;
  return c;
}

double MaxNorm(const RunRecord& r, const std::vector<Vec3>& v, double from, double to = 1e9) {
  double m = 0.0;
  for (std::size_t i = 0; i < r.t.size(); ++i) {
    if (r.t[i] >= from && r.t[i] < to) m = std::max(m, v[i].norm());
  }
  return m;
}

Vec3 Horizontal(const Vec3& v) { return Vec3(v.x(), v.y(), 0.0); }

TEST(StateEstimatorTest, ConvergesFromWrongInitialState) {
  WalkOptions w;
  w.duration = 8.0;
  const RunRecord r = RunSynthetic(w, SensorOptions{}, EstimatorConfig{}, Vec3(0.08, -0.06, 0.04),
                                   Vec3(6 * kDeg, -5 * kDeg, 15 * kDeg));
  // at the start the errors are what the reset was given
  EXPECT_GT(r.p_err.front().norm(), 0.09);
  EXPECT_GT(std::abs(r.rpy_err.front().z()), 14 * kDeg);
  // after 5 s (walking since 2 s): attitude, position and velocity have converged
  const double from = 5.0;
  // position against the VIO's reference (the fused position follows the VIO's drift)
  double p_max = 0.0;
  for (std::size_t i = test::TickAt(r, from); i < r.t.size(); ++i) {
    p_max = std::max(p_max, (r.p_err[i] - r.vio_drift[i]).norm());
  }
  const double v_rms = test::Rms(r, r.v_err, from);
  double tilt_max = 0.0, yaw_max = 0.0;
  for (std::size_t i = test::TickAt(r, from); i < r.t.size(); ++i) {
    tilt_max = std::max({tilt_max, std::abs(r.rpy_err[i].x()), std::abs(r.rpy_err[i].y())});
    yaw_max = std::max(yaw_max, std::abs(r.rpy_err[i].z()));
  }
  std::printf("converged (t >= 5 s): |p err - VIO drift| max %.4f m, v rms %.4f m/s, tilt max %.3f deg, "
              "yaw max %.3f deg\n", p_max, v_rms, tilt_max / kDeg, yaw_max / kDeg);
  EXPECT_LT(p_max, 0.03);
  EXPECT_LT(v_rms, 0.05);
  EXPECT_LT(tilt_max, 1.0 * kDeg);
  EXPECT_LT(yaw_max, 1.0 * kDeg);
}

TEST(StateEstimatorTest, EstimatesGyroAndAccelBias) {
  SensorOptions so;
  so.gyro_bias_B = Vec3(0.01, -0.008, 0.006);
  so.accel_bias_B = Vec3(0.1, -0.05, 0.2);
  const RunRecord r = RunSynthetic(TenMetreWalk(), so, EstimatorConfig{});
  const Vec3 gyro_err = r.final_estimate.gyro_bias_B - r.final_gyro_bias;
  const double accel_z_err = r.final_estimate.accel_bias_B.z() - r.final_accel_bias.z();
  std::printf("gyro bias true (%.4f %.4f %.4f) est (%.4f %.4f %.4f) rad/s; accel z bias true "
              "%.3f est %.3f m/s^2\n", r.final_gyro_bias.x(), r.final_gyro_bias.y(),
              r.final_gyro_bias.z(), r.final_estimate.gyro_bias_B.x(),
              r.final_estimate.gyro_bias_B.y(), r.final_estimate.gyro_bias_B.z(),
              r.final_accel_bias.z(), r.final_estimate.accel_bias_B.z());
  // each gyro axis within 1.5 mrad/s (biases of 6-10 mrad/s), accel z within 0.04 of 0.2 m/s^2
  for (int i = 0; i < 3; ++i) EXPECT_LT(std::abs(gyro_err[i]), 0.0015) << "axis " << i;
  EXPECT_LT(std::abs(accel_z_err), 0.04);
}

TEST(StateEstimatorTest, VioOffWalkDriftsUnderTwoPercent) {
  const RunRecord r = RunSynthetic(TenMetreWalk(), SensorOptions{}, VioOff());
  ASSERT_GT(r.distance, 10.0);
  const double drift = Horizontal(r.p_err.back()).norm();
  const double drift_max = MaxNorm(r, r.p_err, 0.0);
  const double v_rms = test::Rms(r, r.v_err, 0.0);
  std::printf("VIO off, %.2f m: final horizontal error %.4f m (%.2f %%), max |p err| %.4f m, "
              "velocity rmse %.4f m/s\n", r.distance, drift, 100 * drift / r.distance, drift_max,
              v_rms);
  EXPECT_LT(drift, 0.02 * r.distance);
  EXPECT_LT(drift_max, 0.02 * r.distance);
  EXPECT_LT(v_rms, 0.05);
}

TEST(StateEstimatorTest, VioOnBeatsEitherSourceAlone) {
  const WalkOptions w = TenMetreWalk();
  const RunRecord fused = RunSynthetic(w, SensorOptions{}, EstimatorConfig{});
  const RunRecord legs = RunSynthetic(w, SensorOptions{}, VioOff());
  double vio_sq = 0.0;
  for (double e : fused.vio_v_err) vio_sq += e * e;
  const double vio_rms = std::sqrt(vio_sq / static_cast<double>(fused.vio_v_err.size()));
  const double fused_rms = test::Rms(fused, fused.v_err, 0.0);
  const double legs_rms = test::Rms(legs, legs.v_err, 0.0);
  std::printf("velocity rmse: fused %.4f, legs+IMU %.4f, VIO alone %.4f m/s\n", fused_rms,
              legs_rms, vio_rms);
  EXPECT_LT(fused_rms, legs_rms);
  EXPECT_LT(fused_rms, vio_rms);
  // position within the VIO's own drift plus 3 cm, all along the walk
  double worst = -1.0;
  for (std::size_t i = 0; i < fused.t.size(); ++i) {
    worst = std::max(worst, fused.p_err[i].norm() - fused.vio_drift[i].norm());
  }
  std::printf("VIO on: max(|p err| - |VIO drift|) %.4f m, final |p err| %.4f, drift %.4f m\n",
              worst, fused.p_err.back().norm(), fused.vio_drift.back().norm());
  EXPECT_LT(worst, 0.03);
}

TEST(StateEstimatorTest, LateVioFusedAtItsStampBeatsFusedAsCurrent) {
  WalkOptions w;
  w.duration = 12.0;
  SensorOptions so;
  so.vio_latency = 0.04;
  so.vio_drift = 0.0;  // the lag alone: no drift to confound the position error
  SensorOptions as_current = so;
  as_current.vio_stamp_as_arrival = true;
  const RunRecord right = RunSynthetic(w, so, EstimatorConfig{});
  const RunRecord wrong = RunSynthetic(w, as_current, EstimatorConfig{});
  const double from = 3.0;
  const double v_right = test::Rms(right, right.v_err, from);
  const double v_wrong = test::Rms(wrong, wrong.v_err, from);
  const double p_right = test::Rms(right, right.p_err, from);
  const double p_wrong = test::Rms(wrong, wrong.p_err, from);
  std::printf("40 ms VIO: at stamp p rms %.4f m v rms %.4f m/s; as current p rms %.4f m v rms "
              "%.4f m/s\n", p_right, v_right, p_wrong, v_wrong);
  EXPECT_LT(1.3 * p_right, p_wrong);
  EXPECT_LT(1.1 * v_right, v_wrong);
}

TEST(StateEstimatorTest, SurvivesDropoutWithoutJump) {
  const WalkOptions w = TenMetreWalk();
  SensorOptions so;
  so.dropout_start = 10.0;
  so.dropout_end = 12.0;
  const RunRecord drop = RunSynthetic(w, so, EstimatorConfig{});
  const RunRecord legs = RunSynthetic(w, SensorOptions{}, VioOff());
  const std::size_t a = test::TickAt(drop, so.dropout_start);
  // the last sample before the dropout arrives up to one latency later
  const std::size_t b = test::TickAt(drop, so.dropout_end + 0.02);
  const double growth_drop = (drop.p_err[b] - drop.p_err[a]).norm();
  const double growth_legs = (legs.p_err[b] - legs.p_err[a]).norm();
  // after the return: the largest tick-to-tick step of the error and the move in 0.1 s
  double step_max = 0.0;
  for (std::size_t i = b; i + 1 < drop.t.size() && drop.t[i] < so.dropout_end + 1.0; ++i) {
    step_max = std::max(step_max, (drop.p_err[i + 1] - drop.p_err[i]).norm());
  }
  const std::size_t c = test::TickAt(drop, so.dropout_end + 0.12);
  const double move = (drop.p_err[c] - drop.p_err[b]).norm();
  std::printf("2 s dropout: error growth %.4f m (VIO off over the same 2 s: %.4f m); after the "
              "return: largest tick step %.4f m, move in 0.1 s %.4f m\n", growth_drop,
              growth_legs, step_max, move);
  EXPECT_LT(growth_drop, growth_legs + 0.01);
  EXPECT_LT(step_max, 0.005);
  EXPECT_LT(move, 0.02);
  // and it re-anchors: after 3 s back the error is within the VIO drift plus 3 cm again
  const double late = drop.p_err.back().norm() - drop.vio_drift.back().norm();
  EXPECT_LT(late, 0.03);
}

TEST(StateEstimatorTest, SlippingFootIsFlaggedAndDoesNotDragTheEstimate) {
  WalkOptions w;
  w.duration = 8.0;
  w.slip_leg = kLeft;
  // a stance of the left foot: stepping starts at 1.5 s, left stance in [0.4, 1.0) of the cycle
  const double cycle = 1.5 + 5 * w.gait_period;
  w.slip_start = cycle + 0.5 * w.gait_period;
  w.slip_end = w.slip_start + 0.15;
  SensorOptions so;
  so.vio = false;
  const RunRecord gated = RunSynthetic(w, so, VioOff());
  EstimatorConfig no_gate = VioOff();
  no_gate.kalman.slip_gate = 1e12;
  const RunRecord ungated = RunSynthetic(w, so, no_gate);
  int flagged = 0, slip_ticks = 0, false_flags = 0, other_ticks = 0;
  for (std::size_t i = 0; i < gated.t.size(); ++i) {
    const bool in_slip = gated.t[i] >= w.slip_start && gated.t[i] < w.slip_end;
    if (in_slip) {
      ++slip_ticks;
      flagged += gated.slipping[i][kLeft] ? 1 : 0;
    } else {
      other_ticks += 2;
      false_flags += (gated.slipping[i][kLeft] ? 1 : 0) + (gated.slipping[i][kRight] ? 1 : 0);
    }
  }
  const double v_gated = MaxNorm(gated, gated.v_err, w.slip_start, w.slip_end + 0.1);
  const double v_ungated = MaxNorm(ungated, ungated.v_err, w.slip_start, w.slip_end + 0.1);
  const double p_gated = (gated.p_err[test::TickAt(gated, w.slip_end + 0.2)] -
                          gated.p_err[test::TickAt(gated, w.slip_start)]).norm();
  const double p_ungated = (ungated.p_err[test::TickAt(ungated, w.slip_end + 0.2)] -
                            ungated.p_err[test::TickAt(ungated, w.slip_start)]).norm();
  std::printf("slip 0.3 m/s for 0.15 s: flagged %d of %d ticks, false flags %d of %d; max v "
              "err %.4f (no gate %.4f) m/s, position dragged %.4f (no gate %.4f) m\n", flagged,
              slip_ticks, false_flags, other_ticks, v_gated, v_ungated, p_gated, p_ungated);
  EXPECT_GT(flagged, slip_ticks / 2);
  EXPECT_LT(false_flags, other_ticks / 100);
  EXPECT_LT(v_gated, 0.5 * v_ungated);
  EXPECT_LT(p_gated, 0.5 * p_ungated);
}

TEST(StateEstimatorTest, UpdateDoesNotAllocate) {
  const test::SyntheticWalk walk(TenMetreWalk());
  StateEstimator estimator;
  estimator.Setup(EstimatorConfig{}, 1e-3);
  const test::Truth x0 = walk.At(0.0);
  estimator.Reset(0.0, x0.p_WB, x0.R_WB, x0.p_BF);
  // precomputed inputs, so that only Update() runs while counting
  std::vector<EstimatorInput> inputs(3000);
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    const double t = 1e-3 * static_cast<double>(k + 1);
    const test::Truth x = walk.At(t);
    EstimatorInput& in = inputs[k];
    in.time = t;
    in.gyro_B = x.w_B;
    in.accel_B = x.R_WB.transpose() * (x.a_WB + Vec3(0, 0, kGravity));
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const auto i = static_cast<std::size_t>(leg);
      in.legs[i] = LegInput{x.p_BF[i], x.v_BF[i], x.stance[i] ? 1.0 : 0.0};
    }
    if (k >= 20 && k % 5 == 0) {
      const test::Truth s = walk.At(t - 0.02);
      in.vio.fresh = true;
      in.vio.stamp = t - 0.02;
      in.vio.p_WB = s.p_WB;
      in.vio.v_WB = s.v_WB;
      const Quat q(s.R_WB);
      in.vio.quat_WB = Vec4(q.w(), q.x(), q.y(), q.z());
    }
  }
  Estimate out;
  for (std::size_t k = 0; k < 200; ++k) estimator.Update(inputs[k], &out);
  hector::test::AllocCounter counter;
  for (std::size_t k = 200; k < inputs.size(); ++k) estimator.Update(inputs[k], &out);
  EXPECT_EQ(counter.count(), 0);
  EXPECT_GT(out.vio_fused, 500);
  // perfect inputs: the estimate is the truth within a few millimetres
  EXPECT_LT((out.p_WB - walk.At(inputs.back().time).p_WB).norm(), 0.005);
}

}  // namespace
}  // namespace hector::estimation

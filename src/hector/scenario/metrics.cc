#include "hector/scenario/metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "hector/common/error.h"
#include "hector/common/rotation.h"
#include "hector/sim/terrain.h"

namespace hector::scenario {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double Horizontal(const Vec3& a, const Vec3& b) { return (a - b).head<2>().norm(); }

}  // namespace

MetricsRecorder::MetricsRecorder(const ScenarioConfig& scenario, int max_ticks,
                                 const FallCheck& fall)
    : scenario_(scenario), fall_(fall), samples_(std::max(max_ticks, 1)) {
  if (scenario.pass.cross && !sim::TerrainFieldEndX(scenario.terrain)) {
    throw ConfigError("scenario '" + scenario.name + "'", 0, "pass.cross",
                      "terrain.type " + std::string(EnumToName(scenario.terrain.type)) +
                          " has no terrain field to cross (slope, slats, random_slats, "
                          "wet_grass have one)");
  }
}

bool MetricsRecorder::Record(const MetricsSample& in, const robot::GroundTruth& truth) {
  if (num_samples_ >= static_cast<int>(samples_.size())) return !fell_;
  MetricsSample& s = samples_[num_samples_];
  s = in;
  // unwrap yaw so heading errors and turns over several revolutions are measured right
  if (num_samples_ == 0) {
    prev_yaw_ = in.yaw;
    yaw_offset_ = 0.0;
  } else {
    const double d = WrapAngle(in.yaw - prev_yaw_);
    yaw_offset_ += d - (in.yaw - prev_yaw_);
    prev_yaw_ = in.yaw;
  }
  s.yaw = in.yaw + yaw_offset_;
  ++num_samples_;

  if (!fell_) {
    const double height = truth.p_WB.z() - truth.terrain_height_below;
    const char* reason = nullptr;
    if (height < fall_.min_trunk_height) reason = "trunk_height";
    else if (std::abs(in.roll) > fall_.max_tilt || std::abs(in.pitch) > fall_.max_tilt)
      reason = "tilt";
    else if (truth.body_touches_ground) reason = "body_contact";
    if (reason != nullptr) {
      fell_ = true;
      fall_time_ = in.t;
      fall_reason_ = reason;  // short literal: fits the small-string buffer, no heap
    }
  }
  return !fell_;
}

ScenarioMetrics MetricsRecorder::Finish() const {
  ScenarioMetrics m;
  m.fell = fell_;
  m.fall_time = fall_time_;
  m.fall_reason = fall_reason_;
  const int n = num_samples_;
  if (n == 0) return m;
  const MetricsSample& first = samples_[0];
  m.duration = samples_[n - 1].t;
  m.final_height = samples_[n - 1].p_WB.z();
  // the estimator against ground truth
  const double nan = std::numeric_limits<double>::quiet_NaN();
  m.est_position_error_final = m.est_position_error_max = m.est_distance = nan;
  m.est_drift_percent = m.est_velocity_rmse = nan;
  m.est_roll_error_max = m.est_pitch_error_max = m.est_yaw_error_max = nan;
  if (samples_[0].has_estimate) {
    double v_sq = 0.0, dist = 0.0, e_max = 0.0, roll = 0.0, pitch = 0.0, yaw = 0.0;
    for (int i = 0; i < n; ++i) {
      const MetricsSample& s = samples_[i];
      e_max = std::max(e_max, (s.est_p_WB - s.true_p_WB).norm());
      v_sq += s.est_v_err_W.squaredNorm();
      roll = std::max(roll, std::abs(s.est_rpy_err.x()));
      pitch = std::max(pitch, std::abs(s.est_rpy_err.y()));
      yaw = std::max(yaw, std::abs(s.est_rpy_err.z()));
      if (i > 0) dist += (s.true_p_WB - samples_[i - 1].true_p_WB).head<2>().norm();
    }
    const MetricsSample& last = samples_[n - 1];
    m.est_position_error_final = (last.est_p_WB - last.true_p_WB).norm();
    m.est_position_error_max = e_max;
    m.est_distance = dist;
    m.est_drift_percent =
        dist >= 0.5 ? 100.0 * (last.est_p_WB - last.true_p_WB).head<2>().norm() / dist : nan;
    m.est_velocity_rmse = std::sqrt(v_sq / n);
    m.est_roll_error_max = roll;
    m.est_pitch_error_max = pitch;
    m.est_yaw_error_max = yaw;
  }

  auto index_at = [&](double t) {
    int lo = 0, hi = n - 1;
    while (lo < hi) {
      const int mid = (lo + hi) / 2;
      if (samples_[mid].t < t) lo = mid + 1;
      else hi = mid;
    }
    return lo;
  };

  // drift (from drift_start_time on), torque and saturation statistics, furthest x
  int saturated_ticks = 0;
  m.max_x = first.p_WB.x();
  const int i_drift = index_at(scenario_.pass.drift_start_time);
  for (int i = 0; i < n; ++i) {
    const MetricsSample& s = samples_[i];
    if (i >= i_drift) {
      m.max_com_drift = std::max(m.max_com_drift, Horizontal(s.p_WC, samples_[i_drift].p_WC));
    }
    m.max_torque_fraction = std::max(m.max_torque_fraction, s.max_torque_fraction);
    if (s.saturated) ++saturated_ticks;
    m.max_x = std::max(m.max_x, s.p_WB.x());
  }
  m.saturation_fraction = static_cast<double>(saturated_ticks) / n;

  // crossing: the first tick the trunk is past the end of the terrain field plus the margin,
  // before any fall
  const std::optional<double> field_end = sim::TerrainFieldEndX(scenario_.terrain);
  m.cross_x = field_end ? *field_end + scenario_.pass.cross_margin : kNaN;
  m.cross_time = kNaN;
  if (field_end) {
    for (int i = 0; i < n; ++i) {
      const MetricsSample& s = samples_[i];
      if (fell_ && s.t >= fall_time_) break;
      if (s.p_WB.x() >= m.cross_x) {
        m.cross_time = s.t;
        break;
      }
    }
  }

  // stance-foot slip: displacement from where each contact phase started
  for (int leg = 0; leg < kNumLegs; ++leg) {
    Vec3 anchor = Vec3::Zero();
    bool in_contact = false;
    for (int i = 0; i < n; ++i) {
      const MetricsSample& s = samples_[i];
      if (!s.contact[leg]) {
        in_contact = false;
        continue;
      }
      if (!in_contact) {
        // a new contact phase: anchor after the touchdown settles (first sample of contact)
        anchor = s.p_WF[leg];
        in_contact = true;
      }
      m.max_foot_slip = std::max(m.max_foot_slip, Horizontal(s.p_WF[leg], anchor));
    }
  }

  // push recovery: CoM error at (push end + recovery_time) against the CoM just before it.
  // a push whose check time lies after the last sample (the run was too short, or stopped at
  // a fall) has no measurement: it is counted as unjudged instead of given a value
  const double recovery_time = scenario_.pass.recovery_time.value_or(2.0);
  int judged_pushes = 0;
  for (const sim::Disturbance& d : scenario_.disturbances) {
    const double t_check = d.t + d.duration + recovery_time;
    if (t_check > m.duration + 1e-9) {
      ++m.unjudged_pushes;
      continue;
    }
    const int i0 = std::max(0, index_at(d.t) - 1);
    const int i1 = index_at(t_check);
    const double error = Horizontal(samples_[i1].p_WC, samples_[i0].p_WC);
    m.max_recovery_error = judged_pushes == 0 ? error : std::max(m.max_recovery_error, error);
    ++judged_pushes;
  }
  if (judged_pushes == 0) m.max_recovery_error = kNaN;

  // walking: speed along the initial heading, lateral drift from the commanded path, heading
  const double t0 = scenario_.pass.speed_window[0];
  const double t1 = std::min(scenario_.pass.speed_window[1], m.duration);
  const double psi0 = first.yaw;
  const Vec2 fwd(std::cos(psi0), std::sin(psi0));
  const Vec2 left(-fwd.y(), fwd.x());
  // integrate the commanded path (in the commanded yaw frame) alongside
  Vec2 p_cmd = first.p_WC.head<2>();
  double yaw_cmd = psi0;
  double cmd_speed_sum = 0.0;
  int cmd_speed_count = 0;
  for (int i = 1; i < n; ++i) {
    const MetricsSample& s = samples_[i];
    const double dt = s.t - samples_[i - 1].t;
    const MetricsSample& prev = samples_[i - 1];
    const Vec2 v_cmd = RotZ(yaw_cmd).topLeftCorner<2, 2>() * Vec2(prev.cmd_vx, prev.cmd_vy);
    p_cmd += v_cmd * dt;
    yaw_cmd += prev.cmd_yaw_rate * dt;
    if (s.t >= t0 && s.t <= t1) {
      cmd_speed_sum += s.cmd_vx;
      ++cmd_speed_count;
      // lateral: distance from the commanded path, perpendicular to the commanded heading
      const Vec2 err = s.p_WC.head<2>() - p_cmd;
      const Vec2 left_cmd(-std::sin(yaw_cmd), std::cos(yaw_cmd));
      m.max_lateral_drift = std::max(m.max_lateral_drift, std::abs(err.dot(left_cmd)));
      m.max_heading_error = std::max(m.max_heading_error, std::abs(WrapAngle(s.yaw - yaw_cmd)));
    }
  }
  (void)left;
  if (t1 > t0) {
    const MetricsSample& a = samples_[index_at(t0)];
    const MetricsSample& b = samples_[index_at(t1)];
    const double dt = b.t - a.t;
    m.mean_speed = dt > 0 ? (b.p_WC - a.p_WC).head<2>().dot(fwd) / dt : kNaN;
    m.mean_commanded_speed = cmd_speed_count > 0 ? cmd_speed_sum / cmd_speed_count : kNaN;
  } else {
    m.mean_speed = kNaN;
    m.mean_commanded_speed = kNaN;
  }

  // yaw-rate tracking per hold: a hold is a maximal run of ticks with the same nonzero
  // commanded yaw rate; its first yaw_rate_settle_s are excluded
  const double settle = scenario_.pass.yaw_rate_settle_s;
  int i = 0;
  while (i < n) {
    const double cmd = samples_[i].cmd_yaw_rate;
    int j = i;
    while (j < n && samples_[j].cmd_yaw_rate == cmd) ++j;
    if (cmd != 0.0) {
      const double t_start = samples_[i].t + settle;
      double sum = 0.0;
      int count = 0;
      for (int k = i; k < j; ++k) {
        if (samples_[k].t < t_start) continue;
        const double e = samples_[k].yaw_rate_W - cmd;
        sum += e * e;
        ++count;
      }
      if (count > 0) m.yaw_rate_rmse_per_hold.push_back(std::sqrt(sum / count));
    }
    i = j;
  }
  ComputePayloadMetrics(n, &m);

  m.max_yaw_rate_rmse = 0.0;
  for (double r : m.yaw_rate_rmse_per_hold) m.max_yaw_rate_rmse = std::max(m.max_yaw_rate_rmse, r);
  if (m.yaw_rate_rmse_per_hold.empty()) m.max_yaw_rate_rmse = kNaN;
  return m;
}

void MetricsRecorder::ComputePayloadMetrics(int n, ScenarioMetrics* m) const {
  m->payload_est_rms = m->payload_est_error_after_pick = m->payload_est_converge_time = kNaN;
  m->payload_est_after_drop = m->payload_offset_rms = kNaN;
  auto index_at = [&](double t) {
    int lo = 0, hi = n - 1;
    while (lo < hi) {
      const int mid = (lo + hi) / 2;
      if (samples_[mid].t < t) lo = mid + 1;
      else hi = mid;
    }
    return lo;
  };
  const auto held = [&](int i) { return samples_[i].payload_mass_true > 0.0; };
  const auto error = [&](int i) {
    return samples_[i].payload_mass_est - samples_[i].payload_mass_true;
  };
  // RMS over the held time
  double e_sq = 0.0, o_sq = 0.0;
  int count = 0, o_count = 0;
  for (int i = 0; i < n; ++i) {
    if (!held(i) || !std::isfinite(samples_[i].payload_mass_est)) continue;
    e_sq += error(i) * error(i);
    ++count;
    if (std::isfinite(samples_[i].payload_offset_err)) {
      o_sq += samples_[i].payload_offset_err * samples_[i].payload_offset_err;
      ++o_count;
    }
  }
  if (count == 0) return;
  m->payload_est_rms = std::sqrt(e_sq / count);
  if (o_count > 0) m->payload_offset_rms = std::sqrt(o_sq / o_count);
  // each pick: the error 1 s later, the time until it stays inside the band (until the drop)
  double max_after_pick = 0.0, max_converge = 0.0, max_after_drop = 0.0;
  bool any_pick = false, any_drop = false;
  for (int i = 0; i < n; ++i) {
    if (held(i) && (i == 0 || !held(i - 1))) {
      int j = i;
      while (j < n && held(j)) ++j;  // first sample after the held interval
      const double t_pick = samples_[i].t;
      if (samples_[j - 1].t >= t_pick + kPayloadCheckDelay) {
        const double e = std::abs(error(index_at(t_pick + kPayloadCheckDelay)));
        m->payload_est_error_after_pick_per_pick.push_back(e);
        max_after_pick = std::max(max_after_pick, e);
        any_pick = true;
      }
      // last sample outside the band; converged at the sample after it
      int last_out = i - 1;
      for (int k = i; k < j; ++k) {
        const double band =
            std::max(kPayloadBandFraction * samples_[k].payload_mass_true, kPayloadBandKg);
        if (!(std::abs(error(k)) <= band)) last_out = k;
      }
      const double converge =
          last_out + 1 < j ? samples_[last_out + 1].t - t_pick : kNaN;
      m->payload_est_converge_time_per_pick.push_back(converge);
      max_converge = std::isnan(converge) ? kNaN : std::max(max_converge, converge);
    }
    if (i > 0 && !held(i) && held(i - 1) && samples_[n - 1].t >= samples_[i].t + kPayloadCheckDelay) {
      const int k = index_at(samples_[i].t + kPayloadCheckDelay);
      max_after_drop = std::max(max_after_drop, std::abs(samples_[k].payload_mass_est));
      any_drop = true;
    }
  }
  if (any_pick) m->payload_est_error_after_pick = max_after_pick;
  if (!m->payload_est_converge_time_per_pick.empty()) {
    m->payload_est_converge_time = max_converge;
  }
  if (any_drop) m->payload_est_after_drop = max_after_drop;
}

PickForceRise MetricsRecorder::GroundForceRise(double t_pick, double t_drop) const {
  PickForceRise r;
  const int n = num_samples_;
  if (n == 0) return r;
  const double t_end = samples_[n - 1].t;
  r.window_before = {std::max(0.0, t_pick + kPickForceWindowBefore[0]),
                     t_pick + kPickForceWindowBefore[1]};
  r.window_after = {t_pick + kPickForceWindowAfter[0],
                    std::min({t_pick + kPickForceWindowAfter[1], t_drop, t_end})};
  // means over [t0, t1) of the ground force and the held mass
  const auto mean = [&](const std::array<double, 2>& w, auto value) {
    if (!(w[1] - w[0] >= kPickForceMinWindow)) return kNaN;
    double sum = 0.0;
    int count = 0;
    for (int i = 0; i < n; ++i) {
      if (samples_[i].t < w[0] || samples_[i].t >= w[1]) continue;
      sum += value(samples_[i]);
      ++count;
    }
    return count > 0 ? sum / count : kNaN;
  };
  const auto force = [](const MetricsSample& s) { return s.ground_force_z; };
  r.force_before = mean(r.window_before, force);
  r.force_after = mean(r.window_after, force);
  r.rise = r.force_after - r.force_before;
  r.mass = mean(r.window_after, [](const MetricsSample& s) { return s.payload_mass_true; });
  r.weight = r.mass * kGravity;
  r.ratio = r.weight > 0.0 ? r.rise / r.weight : kNaN;
  r.support_after =
      mean(r.window_after, [](const MetricsSample& s) { return s.payload_support_z; });
  return r;
}

Verdict Judge(const ScenarioMetrics& m, const PassCriteria& pass) {
  Verdict v;
  auto check_max = [&](const char* name, double value, const std::optional<double>& limit) {
    if (!limit) return;
    CriterionResult r{name, value, *limit, std::isfinite(value) && value <= *limit};
    v.passed = v.passed && r.passed;
    v.criteria.push_back(r);
  };
  if (pass.must_not_fall) {
    CriterionResult r{"no_fall", m.fell ? 1.0 : 0.0, 0.0, !m.fell};
    v.passed = v.passed && r.passed;
    v.criteria.push_back(r);
  }
  check_max("max_com_drift", m.max_com_drift, pass.max_com_drift);
  check_max("max_recovery_error", m.max_recovery_error, pass.max_recovery_error);
  if (pass.max_recovery_error) {
    // every push must have been checked: a push the run ended too early to judge is no pass
    CriterionResult r{"unjudged_pushes", static_cast<double>(m.unjudged_pushes), 0.0,
                      m.unjudged_pushes == 0};
    v.passed = v.passed && r.passed;
    v.criteria.push_back(r);
  }
  check_max("max_foot_slip", m.max_foot_slip, pass.max_foot_slip);
  if (pass.speed_tolerance) {
    const double target = pass.target_speed.value_or(m.mean_commanded_speed);
    check_max("speed_error", std::abs(m.mean_speed - target), pass.speed_tolerance);
  }
  check_max("max_lateral_drift", m.max_lateral_drift, pass.max_lateral_drift);
  check_max("max_heading_error", m.max_heading_error, pass.max_heading_error);
  check_max("yaw_rate_rmse", m.max_yaw_rate_rmse, pass.yaw_rate_rmse);
  check_max("torque_fraction", m.max_torque_fraction, pass.torque_fraction);
  check_max("saturation_fraction", m.saturation_fraction, pass.saturation_fraction);
  if (pass.reach_x) {
    CriterionResult r{"reach_x", m.max_x, *pass.reach_x, m.max_x >= *pass.reach_x};
    v.passed = v.passed && r.passed;
    v.criteria.push_back(r);
  }
  if (pass.cross) {
    CriterionResult r{"cross", m.max_x, m.cross_x, std::isfinite(m.cross_time)};
    v.passed = v.passed && r.passed;
    v.criteria.push_back(r);
  }
  if (pass.payload_rests_on) {
    // every released payload: on an object of that type at the end, moving with it
    const std::string prefix = "object_" + std::string(EnumToName(*pass.payload_rests_on));
    int resting = 0, released = 0;
    for (const PayloadMetrics& p : m.payloads) {
      if (!p.released) continue;
      ++released;
      if (p.rests_on.rfind(prefix, 0) == 0 && p.final_speed_relative <= pass.payload_rest_speed) {
        ++resting;
      }
    }
    CriterionResult r{"payload_rests_on", static_cast<double>(resting),
                      static_cast<double>(released), released > 0 && resting == released};
    v.passed = v.passed && r.passed;
    v.criteria.push_back(r);
  }
  if (pass.min_duration) {
    const double balanced = m.fell ? m.fall_time : m.duration;
    CriterionResult r{"min_duration", balanced, *pass.min_duration,
                      balanced + 1e-9 >= *pass.min_duration};
    v.passed = v.passed && r.passed;
    v.criteria.push_back(r);
  }
  return v;
}

}  // namespace hector::scenario

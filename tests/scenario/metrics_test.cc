#include "hector/scenario/metrics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <string>

#include "hector/common/error.h"
#include "hector/common/rotation.h"

namespace hector::scenario {
namespace {

constexpr double kDt = 0.01;  // s, sample period of the synthetic runs

/// One synthetic tick: what the runner hands the recorder.
struct Tick {
  MetricsSample sample;
  robot::GroundTruth truth;
};

/// A robot standing still: CoM 0.5 m high, trunk origin 0.55 m, both feet in contact.
Tick Standing() {
  Tick k;
  k.sample.p_WC = Vec3(0.0, 0.0, 0.50);
  k.sample.p_WB = Vec3(0.0, 0.0, 0.55);
  k.sample.p_WF = {Vec3(0.0, 0.1, 0.0), Vec3(0.0, -0.1, 0.0)};
  k.sample.contact = {true, true};
  k.truth.valid = true;
  k.truth.p_WB = k.sample.p_WB;
  return k;
}

/// Records ticks at t = 0, kDt, ... up to duration_s from tick(t) and returns the recorder.
MetricsRecorder RecordRun(const ScenarioConfig& scenario, double duration_s,
                          const std::function<Tick(double)>& tick) {
  const int n = static_cast<int>(std::lround(duration_s / kDt)) + 1;
  MetricsRecorder recorder(scenario, n);
  for (int i = 0; i < n; ++i) {
    const double t = i * kDt;
    Tick k = tick(t);
    k.sample.t = t;
    recorder.Record(k.sample, k.truth);
  }
  return recorder;
}

ScenarioMetrics Metrics(const ScenarioConfig& scenario, double duration_s,
                        const std::function<Tick(double)>& tick) {
  return RecordRun(scenario, duration_s, tick).Finish();
}

void AddPush(ScenarioConfig* scenario, double t, double duration) {
  sim::Disturbance& d = scenario->disturbances.emplace_back();
  d.t = t;
  d.duration = duration;
  d.force_W = Vec3(30.0, 0.0, 0.0);
}

const CriterionResult* Find(const Verdict& v, const std::string& name) {
  for (const CriterionResult& c : v.criteria) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

/// The verdict of only one criterion (must_not_fall off), with its single line.
Verdict JudgeOnly(const ScenarioMetrics& m, PassCriteria pass) {
  pass.must_not_fall = false;
  return Judge(m, pass);
}

TEST(MetricsTest, NoCriterionSetMeansNoLineAndAPass) {
  const ScenarioMetrics m = Metrics(ScenarioConfig{}, 1.0, [](double) { return Standing(); });
  PassCriteria pass;
  pass.must_not_fall = false;
  const Verdict v = Judge(m, pass);
  EXPECT_TRUE(v.passed);
  EXPECT_TRUE(v.criteria.empty());
}

TEST(MetricsTest, StandingStillPassesTheStandCriteria) {
  ScenarioConfig scenario;
  const ScenarioMetrics m = Metrics(scenario, 5.0, [](double) { return Standing(); });
  EXPECT_NEAR(m.duration, 5.0, 1e-9);
  EXPECT_FALSE(m.fell);
  EXPECT_DOUBLE_EQ(m.max_com_drift, 0.0);
  EXPECT_DOUBLE_EQ(m.max_foot_slip, 0.0);
  EXPECT_NEAR(m.final_height, 0.55, 1e-12);
  PassCriteria pass;
  pass.max_com_drift = 0.01;
  pass.max_foot_slip = 0.01;
  pass.min_duration = 5.0;
  const Verdict v = Judge(m, pass);
  EXPECT_TRUE(v.passed);
  ASSERT_EQ(v.criteria.size(), 4u);
  for (const CriterionResult& c : v.criteria) EXPECT_TRUE(c.passed) << c.name;
}

TEST(MetricsTest, ComDriftCountsFromDriftStartTime) {
  // the stand-up moves the CoM 5 cm forward in the first second, then it drifts 1.5 cm left
  const auto tick = [](double t) {
    Tick k = Standing();
    k.sample.p_WC.x() = 0.05 * std::min(t, 1.0);
    k.sample.p_WC.y() = t > 1.0 ? 0.015 * (t - 1.0) / 4.0 : 0.0;
    k.sample.p_WC.z() = 0.5 + 0.1 * t;  // height changes are not drift
    return k;
  };
  ScenarioConfig scenario;
  scenario.pass.drift_start_time = 1.0;
  const ScenarioMetrics after = Metrics(scenario, 5.0, tick);
  EXPECT_NEAR(after.max_com_drift, 0.015, 1e-9);
  scenario.pass.drift_start_time = 0.0;
  const ScenarioMetrics all = Metrics(scenario, 5.0, tick);
  EXPECT_NEAR(all.max_com_drift, std::hypot(0.05, 0.015), 1e-9);

  PassCriteria pass;
  pass.max_com_drift = 0.02;
  EXPECT_TRUE(JudgeOnly(after, pass).passed);
  EXPECT_FALSE(JudgeOnly(all, pass).passed);
  pass.max_com_drift = 0.01;
  const Verdict v = JudgeOnly(after, pass);
  EXPECT_FALSE(v.passed);
  ASSERT_NE(Find(v, "max_com_drift"), nullptr);
  EXPECT_NEAR(Find(v, "max_com_drift")->value, 0.015, 1e-9);
  EXPECT_DOUBLE_EQ(Find(v, "max_com_drift")->threshold, 0.01);
}

TEST(MetricsTest, LowTrunkIsAFallMeasuredAboveTheTerrain) {
  // the trunk origin sits 0.5 m above W; on a 0.2 m step it is only 0.3 m above the ground
  const auto tick = [](double terrain) {
    return [terrain](double t) {
      Tick k = Standing();
      k.truth.p_WB.z() = 0.5;
      k.truth.terrain_height_below = t >= 2.0 ? terrain : 0.0;
      return k;
    };
  };
  const ScenarioMetrics flat = Metrics(ScenarioConfig{}, 4.0, tick(0.0));
  EXPECT_FALSE(flat.fell);
  EXPECT_DOUBLE_EQ(flat.fall_time, -1.0);
  const ScenarioMetrics step = Metrics(ScenarioConfig{}, 4.0, tick(0.2));
  EXPECT_TRUE(step.fell);
  EXPECT_EQ(step.fall_reason, "trunk_height");
  EXPECT_NEAR(step.fall_time, 2.0, 1e-9);

  PassCriteria pass;
  Verdict v = Judge(step, pass);
  EXPECT_FALSE(v.passed);
  ASSERT_NE(Find(v, "no_fall"), nullptr);
  EXPECT_FALSE(Find(v, "no_fall")->passed);
  EXPECT_TRUE(Judge(flat, pass).passed);
  // must_not_fall off: the fall alone does not fail the run
  pass.must_not_fall = false;
  v = Judge(step, pass);
  EXPECT_TRUE(v.passed);
  EXPECT_EQ(Find(v, "no_fall"), nullptr);
}

TEST(MetricsTest, TiltAndBodyContactAreFalls) {
  const auto tilted = [](double t) {
    Tick k = Standing();
    k.sample.pitch = t >= 1.5 ? -0.61 : -0.59;
    return k;
  };
  MetricsRecorder recorder = RecordRun(ScenarioConfig{}, 3.0, tilted);
  EXPECT_TRUE(recorder.fell());
  const ScenarioMetrics tilt = recorder.Finish();
  EXPECT_EQ(tilt.fall_reason, "tilt");
  EXPECT_NEAR(tilt.fall_time, 1.5, 1e-9);
  // the recorder keeps recording after the fall (the log shows it), the first fall counts
  EXPECT_EQ(recorder.num_samples(), 301);
  EXPECT_NEAR(tilt.duration, 3.0, 1e-9);

  const auto rolled = [](double t) {
    Tick k = Standing();
    k.sample.roll = t >= 0.5 ? 0.7 : 0.0;
    k.truth.body_touches_ground = t >= 1.0;
    return k;
  };
  const ScenarioMetrics roll = Metrics(ScenarioConfig{}, 2.0, rolled);
  EXPECT_EQ(roll.fall_reason, "tilt");
  EXPECT_NEAR(roll.fall_time, 0.5, 1e-9);

  const auto touching = [](double t) {
    Tick k = Standing();
    k.truth.body_touches_ground = t >= 0.8;
    return k;
  };
  const ScenarioMetrics touch = Metrics(ScenarioConfig{}, 2.0, touching);
  EXPECT_TRUE(touch.fell);
  EXPECT_EQ(touch.fall_reason, "body_contact");
  EXPECT_NEAR(touch.fall_time, 0.8, 1e-9);
  EXPECT_FALSE(Judge(touch, PassCriteria{}).passed);
}

TEST(MetricsTest, RecordReturnsFalseFromTheFallOn) {
  MetricsRecorder recorder(ScenarioConfig{}, 10);
  Tick k = Standing();
  k.sample.t = 0.0;
  EXPECT_TRUE(recorder.Record(k.sample, k.truth));
  k.sample.t = 0.01;
  k.sample.roll = 1.0;
  EXPECT_FALSE(recorder.Record(k.sample, k.truth));
  k.sample.t = 0.02;
  k.sample.roll = 0.0;
  EXPECT_FALSE(recorder.Record(k.sample, k.truth));
  EXPECT_NEAR(recorder.Finish().fall_time, 0.01, 1e-12);
}

TEST(MetricsTest, MinDurationCountsTheBalancedTime) {
  const auto falls_at = [](double t_fall) {
    return [t_fall](double t) {
      Tick k = Standing();
      k.sample.roll = t >= t_fall ? 1.0 : 0.0;
      return k;
    };
  };
  PassCriteria pass;
  pass.min_duration = 10.0;
  const ScenarioMetrics whole = Metrics(ScenarioConfig{}, 10.0, falls_at(1e9));
  Verdict v = JudgeOnly(whole, pass);
  EXPECT_TRUE(v.passed);
  EXPECT_NEAR(Find(v, "min_duration")->value, 10.0, 1e-9);
  // a fall at 4 s: the run was balanced for 4 s only, even though it was recorded to 10 s
  const ScenarioMetrics fell = Metrics(ScenarioConfig{}, 10.0, falls_at(4.0));
  v = JudgeOnly(fell, pass);
  EXPECT_FALSE(v.passed);
  EXPECT_NEAR(Find(v, "min_duration")->value, 4.0, 1e-9);
  // a run shorter than asked fails too
  const ScenarioMetrics short_run = Metrics(ScenarioConfig{}, 6.0, falls_at(1e9));
  EXPECT_FALSE(JudgeOnly(short_run, pass).passed);
}

// CoM after a push at t0 lasting 0.1 s: pushed 5 cm forward over 0.5 s, then back to within
// `residual` of its start over the next 0.5 s, where it stays.
Vec3 PushedCom(double t, double t0, double residual) {
  const double s = t - t0;
  double x = 0.0;
  if (s > 0.0 && s <= 0.5) x = 0.05 * s / 0.5;
  else if (s > 0.5 && s <= 1.0) x = 0.05 + (residual - 0.05) * (s - 0.5) / 0.5;
  else if (s > 1.0) x = residual;
  return Vec3(x, 0.0, 0.5);
}

TEST(MetricsTest, RecoveryErrorIsTheCoMErrorAfterRecoveryTime) {
  ScenarioConfig scenario;
  scenario.pass.recovery_time = 2.0;
  AddPush(&scenario, 1.0, 0.1);
  AddPush(&scenario, 5.0, 0.1);
  // the first push leaves 4 mm, the second 12 mm (measured from the CoM before each push)
  const auto tick = [](double t) {
    Tick k = Standing();
    k.sample.p_WC = t < 5.0 ? PushedCom(t, 1.0, 0.004)
                            : Vec3(0.004, 0.0, 0.0) + PushedCom(t, 5.0, 0.012);
    return k;
  };
  const ScenarioMetrics m = Metrics(scenario, 8.0, tick);
  EXPECT_NEAR(m.max_recovery_error, 0.012, 1e-9);
  EXPECT_EQ(m.unjudged_pushes, 0);
  // the peak of the excursion is not the recovery error
  EXPECT_GT(m.max_com_drift, 0.05);

  PassCriteria pass;
  pass.max_recovery_error = 0.02;
  Verdict v = JudgeOnly(m, pass);
  EXPECT_TRUE(v.passed);
  ASSERT_NE(Find(v, "unjudged_pushes"), nullptr);
  EXPECT_TRUE(Find(v, "unjudged_pushes")->passed);
  pass.max_recovery_error = 0.01;
  v = JudgeOnly(m, pass);
  EXPECT_FALSE(v.passed);
  EXPECT_FALSE(Find(v, "max_recovery_error")->passed);
}

TEST(MetricsTest, RecoveryCheckTimeUsesRecoveryTime) {
  ScenarioConfig scenario;
  AddPush(&scenario, 1.0, 0.1);
  const auto tick = [](double t) {
    Tick k = Standing();
    k.sample.p_WC = PushedCom(t, 1.0, 0.0);
    return k;
  };
  // at 0.5 s after the push ends the CoM is still about 4 cm out; after 2 s it is back
  scenario.pass.recovery_time = 0.4;
  EXPECT_NEAR(Metrics(scenario, 4.0, tick).max_recovery_error, 0.05, 1e-6);
  scenario.pass.recovery_time.reset();  // the default is 2 s (SPEC section 10)
  EXPECT_NEAR(Metrics(scenario, 4.0, tick).max_recovery_error, 0.0, 1e-9);
}

TEST(MetricsTest, RunEndingInsideARecoveryWindowLeavesThatPushUnjudged) {
  ScenarioConfig scenario;
  scenario.pass.recovery_time = 2.0;
  AddPush(&scenario, 1.0, 0.1);  // checked at 3.1 s
  AddPush(&scenario, 4.0, 0.1);  // checked at 6.1 s: after the end of a 5 s run
  const auto tick = [](double t) {
    Tick k = Standing();
    k.sample.p_WC = t < 4.0 ? PushedCom(t, 1.0, 0.003)
                            : Vec3(0.003, 0.0, 0.0) + PushedCom(t, 4.0, 0.0);
    return k;
  };
  const ScenarioMetrics m = Metrics(scenario, 5.0, tick);
  // the value is that of the judged push: finite, not the infinity of a run "too short"
  EXPECT_NEAR(m.max_recovery_error, 0.003, 1e-9);
  EXPECT_EQ(m.unjudged_pushes, 1);
  PassCriteria pass;
  pass.max_recovery_error = 0.02;
  const Verdict v = JudgeOnly(m, pass);
  // the judged push recovered, but the run cannot show the second did: no pass
  EXPECT_FALSE(v.passed);
  EXPECT_TRUE(Find(v, "max_recovery_error")->passed);
  ASSERT_NE(Find(v, "unjudged_pushes"), nullptr);
  EXPECT_FALSE(Find(v, "unjudged_pushes")->passed);
  EXPECT_DOUBLE_EQ(Find(v, "unjudged_pushes")->value, 1.0);

  // a run ending before any push could be checked: nothing measured (NaN, JSON null), and
  // the criterion fails
  const ScenarioMetrics cut = Metrics(scenario, 2.5, tick);
  EXPECT_TRUE(std::isnan(cut.max_recovery_error));
  EXPECT_EQ(cut.unjudged_pushes, 2);
  EXPECT_FALSE(JudgeOnly(cut, pass).passed);
  EXPECT_FALSE(Find(JudgeOnly(cut, pass), "max_recovery_error")->passed);
}

TEST(MetricsTest, RecoveryWithoutPushesIsNotMeasured) {
  const ScenarioMetrics m = Metrics(ScenarioConfig{}, 3.0, [](double) { return Standing(); });
  EXPECT_TRUE(std::isnan(m.max_recovery_error));
  EXPECT_EQ(m.unjudged_pushes, 0);
  PassCriteria pass;
  pass.max_recovery_error = 0.02;
  EXPECT_FALSE(JudgeOnly(m, pass).passed);
}

TEST(MetricsTest, FootSlipIsMeasuredWithinEachContactPhase) {
  // the left foot steps 0.3 m forward in the air between two contact phases and slides
  // 4 mm in the second one; the right foot stays put
  const auto tick = [](double t) {
    Tick k = Standing();
    if (t >= 1.0 && t < 1.4) {
      k.sample.contact[kLeft] = false;
      k.sample.p_WF[kLeft].x() = 0.3 * (t - 1.0) / 0.4;
    } else if (t >= 1.4) {
      k.sample.p_WF[kLeft].x() = 0.3 + 0.004 * std::min((t - 1.4) / 0.5, 1.0);
      k.sample.p_WF[kLeft].z() = 0.01 * (t - 1.4);  // vertical motion is not slip
    }
    return k;
  };
  const ScenarioMetrics m = Metrics(ScenarioConfig{}, 3.0, tick);
  EXPECT_NEAR(m.max_foot_slip, 0.004, 1e-9);
  PassCriteria pass;
  pass.max_foot_slip = 0.01;
  EXPECT_TRUE(JudgeOnly(m, pass).passed);
  pass.max_foot_slip = 0.003;
  EXPECT_FALSE(JudgeOnly(m, pass).passed);

  // a foot sliding while it is not in contact is not slipping
  const auto airborne = [](double t) {
    Tick k = Standing();
    k.sample.contact[kRight] = false;
    k.sample.p_WF[kRight].y() = -0.1 - 0.1 * t;
    return k;
  };
  EXPECT_DOUBLE_EQ(Metrics(ScenarioConfig{}, 2.0, airborne).max_foot_slip, 0.0);
}

// Walking straight at speed v along heading psi0 from t_start on, commanded vx = v_cmd.
std::function<Tick(double)> StraightWalk(double psi0, double v, double v_cmd, double t_start,
                                         double lateral_offset = 0.0, double yaw_offset = 0.0) {
  return [=](double t) {
    Tick k = Standing();
    const Vec3 fwd(std::cos(psi0), std::sin(psi0), 0.0);
    const Vec3 left(-std::sin(psi0), std::cos(psi0), 0.0);
    const double s = std::max(t - t_start, 0.0);
    k.sample.p_WC = Vec3(0, 0, 0.5) + v * s * fwd + (t > t_start ? lateral_offset : 0.0) * left;
    k.sample.p_WB = k.sample.p_WC + Vec3(0, 0, 0.05);
    k.truth.p_WB = k.sample.p_WB;
    k.sample.yaw = psi0 + (t > t_start ? yaw_offset : 0.0);
    k.sample.cmd_vx = t >= t_start ? v_cmd : 0.0;
    return k;
  };
}

TEST(MetricsTest, MeanSpeedIsAlongTheInitialHeadingOverTheWindow) {
  ScenarioConfig scenario;
  scenario.pass.speed_window = {3.0, 1e6};  // clipped to the end of the run
  // standing for the first 2 s, then walking at exactly the commanded 0.6 m/s, heading 0.5 rad
  const ScenarioMetrics m = Metrics(scenario, 10.0, StraightWalk(0.5, 0.6, 0.6, 2.0));
  EXPECT_NEAR(m.mean_speed, 0.6, 1e-9);
  EXPECT_NEAR(m.mean_commanded_speed, 0.6, 1e-12);
  EXPECT_NEAR(m.max_lateral_drift, 0.0, 1e-9);
  EXPECT_NEAR(m.max_heading_error, 0.0, 1e-12);

  PassCriteria pass;
  pass.speed_tolerance = 0.05;  // target: the mean commanded speed
  Verdict v = JudgeOnly(m, pass);
  EXPECT_TRUE(v.passed);
  EXPECT_NEAR(Find(v, "speed_error")->value, 0.0, 1e-9);
  pass.target_speed = 0.7;  // an explicit target overrides the commanded speed
  v = JudgeOnly(m, pass);
  EXPECT_FALSE(v.passed);
  EXPECT_NEAR(Find(v, "speed_error")->value, 0.1, 1e-9);

  // the window starting at 0 includes the 2 s of standing: the mean drops
  scenario.pass.speed_window = {0.0, 10.0};
  const ScenarioMetrics whole = Metrics(scenario, 10.0, StraightWalk(0.5, 0.6, 0.6, 2.0));
  EXPECT_NEAR(whole.mean_speed, 0.6 * 8.0 / 10.0, 1e-9);
}

TEST(MetricsTest, SpeedWindowAfterTheEndIsNotMeasured) {
  ScenarioConfig scenario;
  scenario.pass.speed_window = {3.0, 15.0};
  const ScenarioMetrics m = Metrics(scenario, 2.0, StraightWalk(0.0, 0.6, 0.6, 0.0));
  EXPECT_TRUE(std::isnan(m.mean_speed));
  PassCriteria pass;
  pass.speed_tolerance = 10.0;
  EXPECT_FALSE(JudgeOnly(m, pass).passed);
}

TEST(MetricsTest, LateralDriftAndHeadingErrorAgainstTheCommandedPath) {
  ScenarioConfig scenario;
  scenario.pass.speed_window = {3.0, 10.0};
  // 4 cm to the left of the commanded straight path, 0.08 rad off its heading
  const ScenarioMetrics m =
      Metrics(scenario, 10.0, StraightWalk(-1.0, 0.5, 0.5, 1.0, 0.04, 0.08));
  EXPECT_NEAR(m.max_lateral_drift, 0.04, 1e-9);
  EXPECT_NEAR(m.max_heading_error, 0.08, 1e-9);
  PassCriteria pass;
  pass.max_lateral_drift = 0.05;
  pass.max_heading_error = 0.1;
  EXPECT_TRUE(JudgeOnly(m, pass).passed);
  pass.max_lateral_drift = 0.03;
  Verdict v = JudgeOnly(m, pass);
  EXPECT_FALSE(v.passed);
  EXPECT_FALSE(Find(v, "max_lateral_drift")->passed);
  EXPECT_TRUE(Find(v, "max_heading_error")->passed);
  pass.max_lateral_drift = 0.05;
  pass.max_heading_error = 0.05;
  v = JudgeOnly(m, pass);
  EXPECT_FALSE(v.passed);
  EXPECT_FALSE(Find(v, "max_heading_error")->passed);
}

// Walking a circle of radius v / w as commanded (vx = v, yaw rate = w), the CoM drifting
// outward off the commanded circle at `outward_rate` m/s; the yaw is reported wrapped to
// (-pi, pi].
std::function<Tick(double)> CircleWalk(double v, double w, double outward_rate) {
  return [=](double t) {
    const double outward = outward_rate * t;
    Tick k = Standing();
    const double yaw = w * t;
    const double radius = v / w;
    // centre at (0, radius): the path starts at the origin heading +x and turns left
    const Vec3 centre(0.0, radius, 0.5);
    const Vec3 radial(std::sin(yaw), -std::cos(yaw), 0.0);
    k.sample.p_WC = centre + (radius + outward) * radial;
    k.sample.yaw = WrapAngle(yaw);
    k.sample.yaw_rate_W = w;
    k.sample.cmd_vx = v;
    k.sample.cmd_yaw_rate = w;
    return k;
  };
}

TEST(MetricsTest, CurvedCommandedPathAndUnwrappedYaw) {
  ScenarioConfig scenario;
  scenario.pass.speed_window = {0.0, 12.0};
  scenario.pass.drift_start_time = 0.0;
  // 12 s at 0.8 rad/s: almost 1.6 turns, the reported yaw wraps three times
  MetricsRecorder on_path = RecordRun(scenario, 12.0, CircleWalk(0.4, 0.8, 0.0));
  EXPECT_NEAR(on_path.sample(on_path.num_samples() - 1).yaw, 0.8 * 12.0, 1e-9);
  const ScenarioMetrics m = on_path.Finish();
  // the recorder integrates the commanded path with its sample period (explicit Euler): it
  // stays within v dt = 4 mm of the circle
  EXPECT_LT(m.max_lateral_drift, 0.005);
  EXPECT_LT(m.max_heading_error, 0.01);
  // drifting 5 mm/s outward: 6 cm off the commanded path after 12 s
  const ScenarioMetrics outside = Metrics(scenario, 12.0, CircleWalk(0.4, 0.8, 0.005));
  EXPECT_NEAR(outside.max_lateral_drift, 0.06, 0.005);
  EXPECT_LT(outside.max_heading_error, 0.01);
}

TEST(MetricsTest, YawRateRmsePerHoldExcludesTheSettleTime) {
  ScenarioConfig scenario;
  scenario.pass.yaw_rate_settle_s = 1.0;
  // holds of +2.0 rad/s in [1, 5) s and -1.75 rad/s in [5, 9) s; the robot is 1 rad/s off in
  // each hold's first second, then off by a steady 0.1 and 0.2 rad/s
  const auto tick = [](double t) {
    Tick k = Standing();
    double cmd = 0.0, error = 0.0;
    if (t >= 1.0 && t < 5.0) {
      cmd = 2.0;
      error = t < 2.0 ? 1.0 : 0.1;
    } else if (t >= 5.0 && t < 9.0) {
      cmd = -1.75;
      error = t < 6.0 ? 1.0 : -0.2;
    } else {
      error = 0.5;  // zero commands are not holds
    }
    k.sample.cmd_yaw_rate = cmd;
    k.sample.yaw_rate_W = cmd + error;
    return k;
  };
  const ScenarioMetrics m = Metrics(scenario, 10.0, tick);
  ASSERT_EQ(m.yaw_rate_rmse_per_hold.size(), 2u);
  EXPECT_NEAR(m.yaw_rate_rmse_per_hold[0], 0.1, 1e-9);
  EXPECT_NEAR(m.yaw_rate_rmse_per_hold[1], 0.2, 1e-9);
  EXPECT_NEAR(m.max_yaw_rate_rmse, 0.2, 1e-9);
  PassCriteria pass;
  pass.yaw_rate_rmse = 0.25;
  EXPECT_TRUE(JudgeOnly(m, pass).passed);
  pass.yaw_rate_rmse = 0.15;
  EXPECT_FALSE(JudgeOnly(m, pass).passed);
  // without the settle exclusion the first second's error counts
  scenario.pass.yaw_rate_settle_s = 0.0;
  EXPECT_GT(Metrics(scenario, 10.0, tick).max_yaw_rate_rmse, 0.4);
}

TEST(MetricsTest, YawRateWithoutATurnIsNotMeasured) {
  const ScenarioMetrics m = Metrics(ScenarioConfig{}, 2.0, [](double) { return Standing(); });
  EXPECT_TRUE(m.yaw_rate_rmse_per_hold.empty());
  EXPECT_TRUE(std::isnan(m.max_yaw_rate_rmse));
  PassCriteria pass;
  pass.yaw_rate_rmse = 1.0;
  EXPECT_FALSE(JudgeOnly(m, pass).passed);
}

TEST(MetricsTest, TorqueFractionAndSaturationFraction) {
  // 401 ticks; the commanded torque peaks at 85 % of peak once, 3 ticks saturate
  const auto tick = [](double t) {
    Tick k = Standing();
    const int i = static_cast<int>(std::lround(t / kDt));
    k.sample.max_torque_fraction = i == 200 ? 0.85 : 0.4;
    k.sample.saturated = i == 10 || i == 11 || i == 300;
    return k;
  };
  const ScenarioMetrics m = Metrics(ScenarioConfig{}, 4.0, tick);
  EXPECT_DOUBLE_EQ(m.max_torque_fraction, 0.85);
  EXPECT_NEAR(m.saturation_fraction, 3.0 / 401.0, 1e-12);
  PassCriteria pass;
  pass.torque_fraction = 0.9;       // SPEC section 10: at or under 90 % of peak
  pass.saturation_fraction = 0.01;  // and saturated in under 1 % of ticks
  EXPECT_TRUE(JudgeOnly(m, pass).passed);
  pass.torque_fraction = 0.8;
  Verdict v = JudgeOnly(m, pass);
  EXPECT_FALSE(v.passed);
  EXPECT_FALSE(Find(v, "torque_fraction")->passed);
  EXPECT_TRUE(Find(v, "saturation_fraction")->passed);
  pass.torque_fraction = 0.9;
  pass.saturation_fraction = 0.005;
  v = JudgeOnly(m, pass);
  EXPECT_FALSE(v.passed);
  EXPECT_FALSE(Find(v, "saturation_fraction")->passed);
}

TEST(MetricsTest, ReachXUsesTheFurthestTrunkPosition) {
  // the trunk walks to x = 2 m and then steps back 0.5 m: the furthest point counts
  const auto tick = [](double t) {
    Tick k = Standing();
    const double x = t <= 4.0 ? 0.5 * t : 2.0 - 0.5 * (t - 4.0);
    k.sample.p_WB.x() = x;
    k.sample.p_WC.x() = x - 0.3;  // the CoM lags behind: not what reach_x measures
    return k;
  };
  const ScenarioMetrics m = Metrics(ScenarioConfig{}, 5.0, tick);
  EXPECT_NEAR(m.max_x, 2.0, 1e-9);
  PassCriteria pass;
  pass.reach_x = 1.9;
  EXPECT_TRUE(JudgeOnly(m, pass).passed);
  pass.reach_x = 2.1;
  const Verdict v = JudgeOnly(m, pass);
  EXPECT_FALSE(v.passed);
  EXPECT_NEAR(Find(v, "reach_x")->value, 2.0, 1e-9);
}

TEST(MetricsTest, CrossingIsPassingTheEndOfTheTerrainFieldPlusTheMargin) {
  // stacked slats 0.6 + 2 x 0.6 + 0.15 = 1.95 m long; with the 0.5 m margin the trunk must
  // pass x = 2.45 m. It walks at 0.5 m/s: there at t = 4.9 s
  ScenarioConfig scenario;
  scenario.terrain.type = sim::TerrainType::kSlats;
  scenario.pass.cross = true;
  const auto walk = [](double t) {
    Tick k = Standing();
    k.sample.p_WB.x() = 0.5 * t;
    k.truth.p_WB = k.sample.p_WB;
    return k;
  };
  ScenarioMetrics m = Metrics(scenario, 6.0, walk);
  EXPECT_NEAR(m.cross_x, 2.45, 1e-9);
  EXPECT_NEAR(m.cross_time, 4.9, kDt + 1e-9);
  Verdict v = JudgeOnly(m, scenario.pass);
  EXPECT_TRUE(v.passed);
  ASSERT_NE(Find(v, "cross"), nullptr);
  EXPECT_NEAR(Find(v, "cross")->value, 3.0, 1e-9);
  EXPECT_NEAR(Find(v, "cross")->threshold, 2.45, 1e-9);
  // a run that ends at 4.5 s has not crossed
  m = Metrics(scenario, 4.5, walk);
  EXPECT_TRUE(std::isnan(m.cross_time));
  EXPECT_FALSE(JudgeOnly(m, scenario.pass).passed);
  // a larger margin moves the line: at 5.8 s the trunk is at 2.9 m, short of 2.95 m
  scenario.pass.cross_margin = 1.0;
  m = Metrics(scenario, 5.8, walk);
  EXPECT_NEAR(m.cross_x, 2.95, 1e-9);
  EXPECT_TRUE(std::isnan(m.cross_time));
}

TEST(MetricsTest, CrossingAfterAFallDoesNotCount) {
  // random slats up to x = 3 m, half a 0.5 m slat further: the line is at 3.75 m. The trunk
  // falls (too low) at 2 s and slides on past the line: no crossing
  ScenarioConfig scenario;
  scenario.terrain.type = sim::TerrainType::kRandomSlats;
  scenario.pass.cross = true;
  const auto tumble = [](double t) {
    Tick k = Standing();
    k.sample.p_WB.x() = 1.0 * t;
    k.truth.p_WB = k.sample.p_WB;
    if (t >= 2.0) k.truth.p_WB.z() = 0.2;
    return k;
  };
  const ScenarioMetrics m = Metrics(scenario, 5.0, tumble);
  EXPECT_NEAR(m.cross_x, 3.75, 1e-9);
  EXPECT_TRUE(m.fell);
  EXPECT_GT(m.max_x, m.cross_x);
  EXPECT_TRUE(std::isnan(m.cross_time));
  EXPECT_FALSE(JudgeOnly(m, scenario.pass).passed);
}

TEST(MetricsTest, CrossingOnTerrainWithoutAFieldIsAConfigError) {
  ScenarioConfig scenario;
  scenario.name = "flat_cross";
  scenario.pass.cross = true;
  for (const sim::TerrainType type : {sim::TerrainType::kFlat, sim::TerrainType::kSeesaw}) {
    scenario.terrain.type = type;
    try {
      MetricsRecorder recorder(scenario, 10);
      ADD_FAILURE() << "no ConfigError for " << EnumToName(type);
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.key(), "pass.cross");
      EXPECT_NE(std::string(e.what()).find(EnumToName(type)), std::string::npos) << e.what();
    }
  }
  // without pass.cross the crossing line is not defined there
  scenario.pass.cross = false;
  EXPECT_TRUE(std::isnan(Metrics(scenario, 1.0, [](double) { return Standing(); }).cross_x));
}

TEST(MetricsTest, NonFiniteValueNeverPasses) {
  ScenarioMetrics m;
  m.max_com_drift = std::numeric_limits<double>::quiet_NaN();
  m.max_foot_slip = std::numeric_limits<double>::infinity();
  PassCriteria pass;
  pass.max_com_drift = 1e9;
  EXPECT_FALSE(JudgeOnly(m, pass).passed);
  pass.max_com_drift.reset();
  pass.max_foot_slip = 1e9;
  EXPECT_FALSE(JudgeOnly(m, pass).passed);
}

TEST(MetricsTest, RecorderStopsAtItsCapacity) {
  MetricsRecorder recorder(ScenarioConfig{}, 3);
  Tick k = Standing();
  for (int i = 0; i < 5; ++i) {
    k.sample.t = i * 0.1;
    recorder.Record(k.sample, k.truth);
  }
  EXPECT_EQ(recorder.num_samples(), 3);
  EXPECT_NEAR(recorder.Finish().duration, 0.2, 1e-12);
}

TEST(MetricsTest, PayloadRestsOnNeedsEveryReleasedPayloadOnTheObjectAndMovingWithIt) {
  ScenarioMetrics m;
  PassCriteria pass;
  pass.must_not_fall = false;
  pass.payload_rests_on = sim::SceneObjectType::kConveyor;
  // nothing released: no pass (the task was not done)
  EXPECT_FALSE(Judge(m, pass).passed);
  PayloadMetrics p;
  p.picked = p.released = true;
  p.rests_on = "object_conveyor_1";
  p.final_speed_relative = 0.01;
  m.payloads = {p};
  Verdict v = Judge(m, pass);
  EXPECT_TRUE(v.passed);
  ASSERT_EQ(v.criteria.size(), 1u);
  EXPECT_EQ(v.criteria[0].name, "payload_rests_on");
  EXPECT_EQ(v.criteria[0].value, 1.0);
  // sliding on it, on another object, on the floor: no pass
  m.payloads[0].final_speed_relative = 0.2;
  EXPECT_FALSE(Judge(m, pass).passed);
  m.payloads[0].final_speed_relative = 0.0;
  m.payloads[0].rests_on = "object_table_0";
  EXPECT_FALSE(Judge(m, pass).passed);
  m.payloads[0].rests_on = "floor";
  EXPECT_FALSE(Judge(m, pass).passed);
  // a payload never released does not count
  m.payloads[0].rests_on = "object_conveyor_1";
  PayloadMetrics kept;
  kept.picked = true;
  m.payloads.push_back(kept);
  EXPECT_TRUE(Judge(m, pass).passed);
}

// The payload estimate metrics on a synthetic run: picked 3 kg at 1 s, the estimate rising
// linearly to it over 0.5 s, dropped at 4 s, the estimate back at 0 0.3 s later.
TEST(MetricsTest, PayloadEstimateErrorsAreTakenOverTheHeldTime) {
  ScenarioConfig scenario;
  const ScenarioMetrics m = Metrics(scenario, 6.0, [](double t) {
    Tick k = Standing();
    const bool held = t >= 1.0 && t < 4.0;
    k.sample.payload_mass_true = held ? 3.0 : 0.0;
    k.sample.payload_mass_est = held ? 3.0 * std::min((t - 1.0) / 0.5, 1.0) + 0.05
                                     : (t >= 4.0 && t < 4.3 ? 3.0 : 0.0);
    k.sample.payload_offset_err = held ? 0.01 : std::numeric_limits<double>::quiet_NaN();
    return k;
  });
  ASSERT_EQ(m.payload_est_error_after_pick_per_pick.size(), 1u);
  EXPECT_NEAR(m.payload_est_error_after_pick, 0.05, 1e-9);
  // inside the band (0.3 kg) once the estimate is above 2.7 kg: 0.5 x 2.65 / 3 s after
  EXPECT_NEAR(m.payload_est_converge_time, 0.5 * 2.65 / 3.0, kDt + 1e-9);
  EXPECT_NEAR(m.payload_est_after_drop, 0.0, 1e-12);
  EXPECT_NEAR(m.payload_offset_rms, 0.01, 1e-12);
  // the RMS is over the held ticks only: the ramp's error dominates it
  EXPECT_GT(m.payload_est_rms, 0.05);
  EXPECT_LT(m.payload_est_rms, 1.0);
}

TEST(MetricsTest, PayloadMetricsAreNanWithoutAHeldPayload) {
  ScenarioConfig scenario;
  const ScenarioMetrics m = Metrics(scenario, 1.0, [](double) { return Standing(); });
  EXPECT_TRUE(std::isnan(m.payload_est_rms));
  EXPECT_TRUE(std::isnan(m.payload_est_error_after_pick));
  EXPECT_TRUE(std::isnan(m.payload_est_converge_time));
  EXPECT_TRUE(std::isnan(m.payload_est_after_drop));
}

// The ground force rise of a pick (PickForceRise) on a synthetic run: the feet carry 160 N,
// a 2.5 kg payload picked at 2 s adds its weight after a 0.3 s transient (a 40 N overshoot,
// inside the settling time the after window leaves out), dropped at 5 s.
TEST(MetricsTest, GroundForceRiseIsTheMeanForceAfterThePickMinusTheMeanBefore) {
  ScenarioConfig scenario;
  const double m_o = 2.5;
  const MetricsRecorder recorder = RecordRun(scenario, 6.0, [&](double t) {
    Tick k = Standing();
    const bool held = t >= 2.0 && t < 5.0;
    k.sample.payload_mass_true = held ? m_o : 0.0;
    k.sample.payload_support_z = held ? 1.5 : 0.0;
    k.sample.ground_force_z = 160.0 + (held ? m_o * kGravity : 0.0) +
                              (t >= 2.0 && t < 2.3 ? 40.0 : 0.0) + 2.0 * std::sin(40.0 * t);
    return k;
  });
  const PickForceRise r = recorder.GroundForceRise(2.0, 5.0);
  EXPECT_DOUBLE_EQ(r.window_before[0], 1.5);
  EXPECT_DOUBLE_EQ(r.window_before[1], 2.0);
  EXPECT_DOUBLE_EQ(r.window_after[0], 2.5);
  EXPECT_DOUBLE_EQ(r.window_after[1], 3.5);
  // the 2 N ripple averages out to within 0.25 N over 0.5 s and 1 s (3 and 6 periods)
  EXPECT_NEAR(r.force_before, 160.0, 0.25);
  EXPECT_NEAR(r.force_after, 160.0 + m_o * kGravity, 0.25);
  EXPECT_NEAR(r.rise, m_o * kGravity, 0.5);
  EXPECT_DOUBLE_EQ(r.mass, m_o);
  EXPECT_DOUBLE_EQ(r.weight, m_o * kGravity);
  EXPECT_NEAR(r.ratio, 1.0, 0.5 / (m_o * kGravity));
  EXPECT_DOUBLE_EQ(r.support_after, 1.5);
  // a drop 0.6 s after the pick leaves 0.1 s of the after window: too short, NaN
  const PickForceRise early = recorder.GroundForceRise(2.0, 2.6);
  EXPECT_DOUBLE_EQ(early.window_after[1], 2.6);
  EXPECT_TRUE(std::isnan(early.force_after));
  EXPECT_TRUE(std::isnan(early.ratio));
  // a pick at 0.1 s: the before window is cut at the start, too short, NaN
  EXPECT_TRUE(std::isnan(recorder.GroundForceRise(0.1, 5.0).force_before));
}

}  // namespace
}  // namespace hector::scenario

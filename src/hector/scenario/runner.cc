#include "hector/scenario/runner.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>

#include "hector/common/error.h"
#include "hector/io/config_io.h"
#include "hector/io/json_writer.h"
#include "hector/scenario/command_script.h"
#include "hector/scenario/payloads.h"
#include "hector/scenario/plots.h"
#include "hector/scenario/trials.h"

namespace hector::scenario {

void WriteMpcStatsJson(const MpcStats& mpc, io::JsonWriter* json) {
  json->BeginObject();
  json->Key("updates").Value(mpc.updates);
  json->Key("failures").Value(mpc.failures);
  json->Key("median_us").Value(mpc.median_us);
  json->Key("p99_us").Value(mpc.p99_us);
  json->Key("max_us").Value(mpc.max_us);
  json->EndObject();
}
namespace fs = std::filesystem;
namespace {

// Set by SIGINT/SIGTERM while a run is active. A signal handler can reach nothing else, so
// this is the one piece of file-scope mutable state here.
std::atomic<bool> g_stop_requested{false};

void OnSignal(int) { g_stop_requested.store(true); }

// Installs the handlers for the lifetime of a run and restores the previous ones.
class SignalScope {
 public:
  SignalScope() {
    g_stop_requested.store(false);
    struct sigaction sa {};
    sa.sa_handler = OnSignal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
  }
  ~SignalScope() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
};

std::string DefaultConfigDir() { return (fs::path(HECTOR_SOURCE_DIR) / "config").string(); }

// one file per section: a missing file is an error, never silently the built-in values
template <typename T>
void LoadDefaults(const fs::path& dir, const char* file, T* section) {
  const fs::path path = dir / file;
  if (!fs::is_regular_file(path)) {
    throw ConfigError(path.string(), 0, "",
                      "default config file missing (a config folder holds sim.yaml, "
                      "fixture.yaml, controller.yaml, estimator.yaml, mpc.yaml, gains.yaml and"
                      " gaits.yaml)");
  }
  io::ReadOptions options;
  options.check_required = false;
  io::LoadYamlFile(path.string(), section, options);
}


}  // namespace

void WriteMetricsJson(const RunConfig& config, const RunResult& r, const std::string& path) {
  io::JsonWriter json;
  json.BeginObject();
  json.Key("scenario").Value(config.scenario.name);
  json.Key("description").Value(config.scenario.description);
  json.Key("robot").Value(EnumToName(config.scenario.robot));
  json.Key("passed").Value(r.passed);
  json.Key("interrupted").Value(r.interrupted);
  json.Key("stopped").Value(r.stopped);
  json.Key("error").Value(r.error);
  if (r.error) json.Key("error_message").Value(r.error_message);
  if (!r.observer_error.empty()) json.Key("observer_error").Value(r.observer_error);
  const ScenarioMetrics& m = r.metrics;
  json.Key("metrics").BeginObject();
  json.Key("duration_s").Value(m.duration);
  json.Key("fell").Value(m.fell);
  json.Key("fall_time_s").Value(m.fall_time);
  json.Key("fall_reason").Value(m.fall_reason);
  json.Key("max_com_drift_m").Value(m.max_com_drift);
  json.Key("max_recovery_error_m").Value(m.max_recovery_error);
  json.Key("max_foot_slip_m").Value(m.max_foot_slip);
  json.Key("mean_speed_mps").Value(m.mean_speed);
  json.Key("mean_commanded_speed_mps").Value(m.mean_commanded_speed);
  json.Key("max_lateral_drift_m").Value(m.max_lateral_drift);
  json.Key("max_heading_error_rad").Value(m.max_heading_error);
  json.Key("max_yaw_rate_rmse_radps").Value(m.max_yaw_rate_rmse);
  json.Key("yaw_rate_rmse_per_hold_radps").Value(std::span<const double>(m.yaw_rate_rmse_per_hold));
  json.Key("max_torque_fraction").Value(m.max_torque_fraction);
  json.Key("saturation_fraction").Value(m.saturation_fraction);
  json.Key("max_trunk_x_m").Value(m.max_x);
  json.Key("cross_x_m").Value(m.cross_x);
  json.Key("cross_time_s").Value(m.cross_time);
  json.Key("final_trunk_height_m").Value(m.final_height);
  json.Key("hand_target_clamps").Value(static_cast<double>(m.hand_target_clamps));
  // the state estimator against ground truth (null on ground truth)
  json.Key("estimator").BeginObject();
  json.Key("position_error_final_m").Value(m.est_position_error_final);
  json.Key("position_error_max_m").Value(m.est_position_error_max);
  json.Key("distance_m").Value(m.est_distance);
  json.Key("drift_percent_of_distance").Value(m.est_drift_percent);
  json.Key("velocity_rmse_mps").Value(m.est_velocity_rmse);
  json.Key("roll_error_max_rad").Value(m.est_roll_error_max);
  json.Key("pitch_error_max_rad").Value(m.est_pitch_error_max);
  json.Key("yaw_error_max_rad").Value(m.est_yaw_error_max);
  json.EndObject();
  // the payloads' ground truth (sim/payload.h): release, landing (a throw's distance), end
  json.Key("payloads").BeginArray();
  for (const PayloadMetrics& p : m.payloads) {
    json.BeginObject();
    json.Key("picked").Value(p.picked);
    json.Key("released").Value(p.released);
    json.Key("release_time_s").Value(p.release_time);
    json.Key("release_point_m").Value(std::span<const double>(p.release_point.data(), 3));
    json.Key("release_speed_mps").Value(p.release_speed);
    json.Key("hands_speed_at_release_mps").Value(p.hands_speed);
    json.Key("landed").Value(p.landed);
    json.Key("landing_time_s").Value(p.landing_time);
    json.Key("landing_point_m").Value(std::span<const double>(p.landing_point.data(), 3));
    json.Key("landing_on").Value(p.landing_on);
    json.Key("landing_distance_from_release_m").Value(p.landing_distance_release);
    json.Key("landing_distance_from_trunk_m").Value(p.landing_distance_trunk);
    json.Key("final_position_m").Value(std::span<const double>(p.final_position.data(), 3));
    json.Key("final_speed_relative_mps").Value(p.final_speed_relative);
    json.Key("rests_on").Value(p.rests_on);
    json.Key("grasp_offset_B_m").Value(std::span<const double>(p.grasp_offset_B.data(), 3));
    // the plant's vertical ground force on the feet before and after the pick (metrics.h
    // PickForceRise; windows in s, absolute)
    const PickForceRise& f = p.ground_force;
    json.Key("ground_force").BeginObject();
    json.Key("window_before_s").Value(std::span<const double>(f.window_before));
    json.Key("window_after_s").Value(std::span<const double>(f.window_after));
    json.Key("fz_before_N").Value(f.force_before);
    json.Key("fz_after_N").Value(f.force_after);
    json.Key("rise_N").Value(f.rise);
    json.Key("held_mass_kg").Value(f.mass);
    json.Key("m_o_g_N").Value(f.weight);
    json.Key("rise_over_m_o_g").Value(f.ratio);
    json.Key("payload_support_after_N").Value(f.support_after);
    json.EndObject();
    json.EndObject();
  }
  json.EndArray();
  // the online payload estimate against the plant's held mass (null without one)
  json.Key("payload_estimate").BeginObject();
  json.Key("mass_rms_kg").Value(m.payload_est_rms);
  json.Key("error_1s_after_pick_kg").Value(m.payload_est_error_after_pick);
  json.Key("error_1s_after_pick_per_pick_kg")
      .Value(std::span<const double>(m.payload_est_error_after_pick_per_pick));
  json.Key("converge_time_s").Value(m.payload_est_converge_time);
  json.Key("converge_time_per_pick_s")
      .Value(std::span<const double>(m.payload_est_converge_time_per_pick));
  json.Key("mass_1s_after_drop_kg").Value(m.payload_est_after_drop);
  json.Key("offset_rms_m").Value(m.payload_offset_rms);
  json.EndObject();
  json.EndObject();
  WriteCriteriaJson(r.verdict, &json);
  json.Key("mpc");
  WriteMpcStatsJson(r.mpc, &json);
  json.Key("wall_time_s").Value(r.wall_time_s);
  json.Key("realtime_factor").Value(r.realtime_factor);
  json.Key("log").Value(r.log_path);
  json.EndObject();
  json.WriteFile(path);
}

RunConfig LoadDefaultConfig(const std::string& config_dir) {
  RunConfig config;
  const fs::path dir = config_dir.empty() ? DefaultConfigDir() : config_dir;
  if (!fs::is_directory(dir)) {
    throw ConfigError(dir.string(), 0, "--config-dir", "no such folder");
  }
  LoadDefaults(dir, "sim.yaml", &config.sim);
  LoadDefaults(dir, "fixture.yaml", &config.fixture);
  LoadDefaults(dir, "controller.yaml", &config.controller);
  LoadDefaults(dir, "estimator.yaml", &config.estimator);
  LoadDefaults(dir, "mpc.yaml", &config.mpc);
  LoadDefaults(dir, "gains.yaml", &config.gains);
  LoadDefaults(dir, "gaits.yaml", &config.gaits);
  return config;
}

RunConfig LoadRunConfig(const std::string& scenario_path, const LoadOptions& options) {
  RunConfig config = LoadDefaultConfig(options.config_dir);
  io::LoadYamlFile(scenario_path, &config);
  io::ApplyOverrides(options.overrides, &config);
  ValidateCommandScript(config.scenario.control.commands, scenario_path);
  ValidatePayloads(config.scenario.payloads, scenario_path);
  const std::optional<std::array<double, 2>>& window = config.scenario.plot_window;
  if (window && !((*window)[0] < (*window)[1])) {
    throw ConfigError(scenario_path, 0, "plot_window",
                      "needs t0 < t1 [s], got [" + std::to_string((*window)[0]) + ", " +
                          std::to_string((*window)[1]) + "]");
  }
  // a trial set's key and values are checked before anything runs (exit 2)
  if (HasTrials(config.scenario)) ExpandTrials(config, scenario_path);
  return config;
}

RunResult RunScenario(const RunConfig& config, const RunOptions& options) {
  const ScenarioConfig& sc = config.scenario;
  RunResult result;
  const fs::path out = options.out_dir.empty() ? fs::path("out") / sc.name : fs::path(options.out_dir);
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw ConfigError(out.string(), 0, "--out", "cannot create folder: " + ec.message());
  result.log_path = (out / "log.csv").string();
  result.metrics_path = (out / "metrics.json").string();
  io::SaveYamlFile((out / "config.yaml").string(), config);

  ClosedLoopOptions loop_options;
  loop_options.log_path = result.log_path;
  loop_options.dump_qp_dir = options.dump_qp_dir;
  loop_options.row_sink = options.row_sink;
  ClosedLoop loop(config, loop_options);
  std::unique_ptr<RunObserver> observer;
  if (options.make_observer) observer = options.make_observer(loop, out.string());
  // the observer sees the state before every tick; its failure ends only the observer
  const auto observe = [&] {
    if (observer == nullptr || !result.observer_error.empty()) return;
    if (!observer->Observe(loop)) result.observer_error = observer->error();
  };
  const double dt = loop.dt();
  const auto ticks = static_cast<std::int64_t>(std::llround(sc.duration_s / dt));
  const auto fall_ticks = static_cast<std::int64_t>(0.5 / dt);

  const auto wall_start = std::chrono::steady_clock::now();
  SignalScope signals;
  std::int64_t fall_tick = -1;
  try {
    for (std::int64_t tick = 0; tick < ticks; ++tick) {
      if (g_stop_requested.load()) {
        result.interrupted = true;
        break;
      }
      if (options.before_tick && !options.before_tick(loop)) {
        result.stopped = true;
        break;
      }
      observe();
      if (!loop.Step().ok) {
        result.error = true;
        result.error_message = loop.stop_reason();
        break;
      }
      // after a fall, record half a second more (to see it in the log), then stop
      if (loop.recorder().fell() && fall_tick < 0) fall_tick = tick;
      if (fall_tick >= 0 && tick - fall_tick > fall_ticks) break;
    }
  } catch (const std::exception& e) {
    result.error = true;
    result.error_message = e.what();
  }
  loop.CloseLog();
  if (observer != nullptr && !observer->Finish() && result.observer_error.empty()) {
    result.observer_error = observer->error();
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  result.wall_time_s = wall;
  result.realtime_factor = wall > 0 ? loop.time() / wall : 0.0;
  result.metrics = loop.ComputeMetrics();
  result.mpc = loop.ComputeMpcStats();
  result.verdict = Judge(result.metrics, sc.pass);
  result.passed = result.verdict.passed && !result.error && !result.interrupted;
  WriteMetricsJson(config, result, result.metrics_path);
  if (options.plots) {
    std::string plot_error;
    result.plots = WritePlots(out.string(), PlotOptionsFor(loop.robot(), sc), &plot_error);
    if (!plot_error.empty()) std::fprintf(stderr, "warning: plots: %s\n", plot_error.c_str());
  }
  return result;
}

void WriteCriteriaJson(const Verdict& verdict, io::JsonWriter* json) {
  json->Key("criteria").BeginArray();
  for (const CriterionResult& c : verdict.criteria) {
    json->BeginObject();
    json->Key("name").Value(c.name);
    json->Key("value").Value(c.value);
    json->Key("threshold").Value(c.threshold);
    json->Key("passed").Value(c.passed);
    json->EndObject();
  }
  json->EndArray();
}

}  // namespace hector::scenario

// Runs one scenario headless (SPEC section 10): loads its configuration, steps one ClosedLoop
// (closed_loop.h: plant, controller, metrics and log row per tick) at the control rate, judges
// the run on ground truth and writes metrics.json. `hector run`, `hector suite` and
// `hector drive` all run through RunScenario. The log is flushed on every exit path: pass,
// fail, error, and SIGINT/SIGTERM.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "hector/scenario/closed_loop.h"
#include "hector/scenario/metrics.h"
#include "hector/scenario/run_config.h"

namespace hector::io {
class JsonWriter;
}

namespace hector::scenario {

/// Where the defaults live and what to override.
struct LoadOptions {
  std::string config_dir;               // folder of sim/controller/... .yaml; empty: repo config/
  std::vector<std::string> overrides;   // "key=value" (--set)
};

/// The effective defaults of a run: the compiled-in values with config_dir's sim.yaml,
/// fixture.yaml, controller.yaml, mpc.yaml, gains.yaml and gaits.yaml on top (empty: the
/// repository's config/). A folder that does not exist or misses one of the files is a
/// ConfigError, never a silent fall back to the compiled-in values.
RunConfig LoadDefaultConfig(const std::string& config_dir);

/// Writes a run's MPC update statistics as one JSON object (updates, failures, median_us,
/// p99_us, max_us): metrics.json's and control_metrics.json's "mpc" block.
void WriteMpcStatsJson(const MpcStats& mpc, io::JsonWriter* json);

/// Loads the defaults (LoadDefaultConfig), the scenario file on top, then the overrides, and
/// checks a trial set's key and values (trials.h ExpandTrials). Throws ConfigError (file,
/// line, key, reason) on bad input.
RunConfig LoadRunConfig(const std::string& scenario_path, const LoadOptions& options);

/// Watches a run tick by tick from outside the scenario library: the video of
/// `hector run --video` (viewer/run_video.h) renders the loop's state into an MP4.
class RunObserver {
 public:
  virtual ~RunObserver() = default;
  /// Called before every tick with the loop's current state (a run of duration D shows the
  /// states at [0, D)).
  /// Returns false when the observer failed (its error()); the runner then stops calling it
  /// and the run goes on, so its log and metrics are written as without it.
  virtual bool Observe(const ClosedLoop& loop) = 0;
  /// Finishes (the video file) on every exit path of the run. Returns false on failure.
  virtual bool Finish() = 0;
  /// Why Observe() or Finish() failed.
  virtual std::string error() const = 0;
};

/// How a run is carried out and what it writes.
struct RunOptions {
  std::string out_dir;      // created if missing; log.csv, metrics.json, config.yaml
  std::string dump_qp_dir;  // --dump-qp: every MPC QP as qp_<tick>.txt (SPEC section 6)
  bool plots = true;        // write PNG plots of the run (gnuplot)
  /// Called before every tick with the loop (hector drive: read the keyboard, set the
  /// operator command, print the state, pace the loop). Returning false ends the run early
  /// and normally (RunResult::stopped; not a failure). Empty: the scenario's script runs for
  /// duration_s.
  std::function<bool(ClosedLoop&)> before_tick;
  /// Makes the run's observer once its loop is built, before the first tick (the video needs
  /// the plant's model); out_dir is the run's folder (a trial's folder in a trial set). A
  /// ConfigError it throws ends the run before anything is simulated. Empty: no observer.
  std::function<std::unique_ptr<RunObserver>(const ClosedLoop& loop, const std::string& out_dir)>
      make_observer;
  /// Also gets every log row (live telemetry: hector run --telemetry); not owned.
  LogRowSink* row_sink = nullptr;
};

/// What a run did.
struct RunResult {
  bool passed = false;
  bool interrupted = false;   // SIGINT / SIGTERM
  bool stopped = false;       // ended early by RunOptions::before_tick (not a failure)
  bool error = false;         // the run stopped on a runtime error (message in error_message)
  std::string error_message;
  ScenarioMetrics metrics;
  Verdict verdict;
  double wall_time_s = 0.0;
  double realtime_factor = 0.0;  // simulated seconds per wall second
  MpcStats mpc;  // the MPC over the run (product controller only)
  std::string log_path;
  std::string metrics_path;
  std::vector<std::string> plots;  // PNG files written
  std::string observer_error;  // the observer (video) failed: why; the run itself went on
  /// 0 pass, 1 fail / error / interrupted / observer failed.
  int exit_code() const { return passed && observer_error.empty() ? 0 : 1; }
};

/// Runs the scenario on one ClosedLoop (closed_loop.h) for duration_s, or until half a second
/// (simulated) after a scenario fall (SPEC section 10; enough to see it in the log): writes
/// config.yaml,
/// log.csv (flushed on every exit path: pass, fail, error, SIGINT/SIGTERM), metrics.json and
/// the plots into options.out_dir (default out/<scenario name>). Setup errors (bad model, bad
/// names) throw ConfigError before anything runs; errors during the run are caught, the log is
/// flushed, and the result says so.
RunResult RunScenario(const RunConfig& config, const RunOptions& options);

/// Writes a run's metrics.json (scenario, metrics, estimator errors when recorded, criteria,
/// MPC statistics, timing, log path): `hector run` and `hector robot-sim` write the same file.
void WriteMetricsJson(const RunConfig& config, const RunResult& result, const std::string& path);

/// Writes `"criteria": [{name, value, threshold, passed}, ...]` of verdict into the JSON
/// object open in *json (metrics.json, a trial set's metrics.json, suite.json).
void WriteCriteriaJson(const Verdict& verdict, io::JsonWriter* json);

}  // namespace hector::scenario

// Runs one scenario headless: builds the plant and the controller, loops at the control rate,
// logs a CSV row every log_decimation ticks, judges the run on ground truth and writes
// metrics.json (SPEC section 10). The log is flushed on every exit path: pass, fail, error,
// and SIGINT/SIGTERM.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "hector/control/stand_pd_controller.h"
#include "hector/control/hector_controller.h"
#include "hector/model/robot_model.h"
#include "hector/sim/mujoco_plant.h"
#include "hector/scenario/metrics.h"
#include "hector/scenario/run_config.h"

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

/// Loads the defaults (LoadDefaultConfig), the scenario file on top, then the overrides.
/// Throws ConfigError (file, line, key, reason) on bad input.
RunConfig LoadRunConfig(const std::string& scenario_path, const LoadOptions& options);

/// The plant at the scenario's initial state, the controller's robot model (from the robot
/// MJCF) and the controller (the MPC controller, or only the PD stand controller with
/// use_fixture).
struct ClosedLoop {
  std::unique_ptr<sim::MujocoPlant> plant;
  model::RobotModel robot;
  std::unique_ptr<control::StandPdController> fixture;
  std::unique_ptr<control::HectorController> controller;  // null with use_fixture
};

/// Builds plant and controller for a run (terrain, disturbances, initial state, payload).
/// Throws ConfigError on bad input.
ClosedLoop BuildClosedLoop(const RunConfig& config);

struct RunOptions {
  std::string out_dir;      // created if missing; log.csv, metrics.json, config.yaml
  std::string dump_qp_dir;  // --dump-qp: every MPC QP as qp_<tick>.txt (SPEC section 6)
  bool plots = true;        // write PNG plots of the run (gnuplot)
};

struct RunResult {
  bool passed = false;
  bool interrupted = false;
  bool error = false;         // the run stopped on a runtime error (message in error_message)
  std::string error_message;
  ScenarioMetrics metrics;
  Verdict verdict;
  double wall_time_s = 0.0;
  double realtime_factor = 0.0;  // simulated seconds per wall second
  // the MPC over the run (product controller only): updates, failed solves (the controller
  // held the shifted plan), and the time per update (build + condense + solve) [us]
  std::int64_t mpc_updates = 0;
  std::int64_t mpc_failures = 0;
  double mpc_median_us = 0.0;
  double mpc_p99_us = 0.0;
  double mpc_max_us = 0.0;
  std::string log_path;
  std::string metrics_path;
  std::vector<std::string> plots;  // PNG files written
  /// 0 pass, 1 fail / error / interrupted.
  int exit_code() const { return passed ? 0 : 1; }
};

/// The metrics sample of the plant's state after Advance() (ground truth; SPEC section 10):
/// CoM, trunk pose and yaw rate, feet and contacts, the largest commanded torque as a
/// fraction of peak_torque (per joint, N m) and whether a joint saturated. Command fields
/// (cmd_*) are left for the caller.
MetricsSample GroundTruthSample(const sim::MujocoPlant& plant, const JointVector& peak_torque);

/// Runs the scenario. Setup errors (bad model, bad names) throw ConfigError before anything
/// runs; errors during the run are caught, the log is flushed, and the result says so.
RunResult RunScenario(const RunConfig& config, const RunOptions& options);

}  // namespace hector::scenario

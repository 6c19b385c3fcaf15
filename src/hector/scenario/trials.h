// Trial sets (issue #14, SPEC section 10 "random slats, several seeds"): a scenario with a
// `trials:` block (scenario_config.h TrialsConfig) runs once per value of one key. Each trial is
// the scenario with `--set key=value`, everything else the same, and writes its own folder
// OUT/trial_<value>/ (log.csv, metrics.json, config.yaml, plots); OUT/metrics.json holds the
// per-trial results and the pass fraction. A failing or erroring trial does not stop the
// others; the set passes when passed / trials >= trials.min_pass_fraction.
//
//   trials: {key: terrain.random_seed, values: [0, 1, 2], min_pass_fraction: 0.9}
//   hector run scenarios/random_slats.yaml --set trials.values=[3]   # rerun one trial
#pragma once

#include <array>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "hector/scenario/run_config.h"
#include "hector/scenario/runner.h"

namespace hector::io {
class JsonWriter;
}

namespace hector::scenario {

/// Top-level sections of the controller's tuning (config/*.yaml besides the plant's sim.yaml):
/// a scenario never sets them (tests/scenario/scenario_files_test.cc) and a trial key never
/// points into them. One controller walks every scenario (issue #12).
inline constexpr std::array<std::string_view, 6> kTuningSections = {
    "mpc", "gains", "gaits", "controller", "estimator", "fixture"};

/// One trial of a set: its value and the configuration it runs.
struct Trial {
  std::string value;     // trials.values[i] as written
  std::string dir_name;  // "trial_<value>", characters outside [A-Za-z0-9._+-] as '_'
  RunConfig config;      // the scenario with --set key=value; its trials block cleared
};

/// True when the scenario asks for a trial set (trials.key or trials.values given).
bool HasTrials(const ScenarioConfig& scenario);

/// Checks the trials block of config and returns one Trial per value, in order. Throws
/// ConfigError naming source (the scenario file), the key (trials.key, trials.values,
/// trials.values[i]) and the reason when: the key is missing, unknown (with the closest key),
/// a mapping or a list, in kTuningSections or in trials; the values are empty, repeat (also
/// after the folder-name mapping) or are not valid for the key.
std::vector<Trial> ExpandTrials(const RunConfig& config, const std::string& source);

/// What one trial did.
struct TrialResult {
  std::string value;        // trials.values[i]
  std::string out_dir;      // OUT/trial_<value>
  bool passed = false;
  std::string setup_error;  // the run could not start (its setup threw): the message
  RunResult result;         // the run (default when setup_error is set)
};

/// What a trial set did.
struct TrialSetResult {
  std::string key;                 // trials.key
  double min_pass_fraction = 1.0;  // trials.min_pass_fraction
  int num_trials = 0;              // trials.values.size(), also those an interrupt left out
  int num_passed = 0;
  double pass_fraction = 0.0;      // num_passed / num_trials
  bool passed = false;             // pass_fraction >= min_pass_fraction and not interrupted
  bool interrupted = false;        // SIGINT / SIGTERM during a trial: the rest did not run
  std::vector<TrialResult> trials; // in the order of trials.values
  double simulated_s = 0.0;        // s, simulated time summed over the trials
  double wall_time_s = 0.0;        // s, wall time summed over the trials
  std::string metrics_path;        // OUT/metrics.json
  /// Simulated seconds per wall second over the whole set.
  double realtime_factor() const { return wall_time_s > 0 ? simulated_s / wall_time_s : 0.0; }
  /// The values of the trials that did not pass.
  std::vector<std::string> failed_values() const;
  /// 0 pass, 1 fail / interrupted.
  int exit_code() const { return passed ? 0 : 1; }
};

/// Runs every trial of config's set (ExpandTrials(config, source)) with options, each into
/// options.out_dir/trial_<value>/ (options.out_dir default out/<scenario name>); writes the
/// set's config.yaml (the scenario with its trials block) and metrics.json there (QP dumps go
/// to options.dump_qp_dir/trial_<value>/). source names the scenario in errors. on_trial,
/// if set, is called after each trial (progress lines). An interrupted trial ends the set.
TrialSetResult RunTrials(const RunConfig& config, const RunOptions& options,
                         const std::string& source,
                         const std::function<void(const TrialResult&)>& on_trial = {});

/// One line: "2/3 trials passed (need 100 % of pass.max_com_drift), failed: 0.0001".
std::string TrialSummary(const TrialSetResult& set);

/// Writes the set's members into the JSON object open in *json: key, min_pass_fraction,
/// num_trials, num_passed, pass_fraction, passed, interrupted, failed_values and one entry per
/// trial (value, passed, error, fall, criteria with values, its folder). metrics.json of a set
/// and suite.json share it.
void WriteTrialSetJson(const TrialSetResult& set, io::JsonWriter* json);

}  // namespace hector::scenario

#include "hector/scenario/trials.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "hector/common/error.h"
#include "hector/io/config_io.h"
#include "hector/io/json_writer.h"
#include "hector/scenario/command_script.h"
#include "hector/scenario/payloads.h"

namespace hector::scenario {
namespace fs = std::filesystem;
namespace {

// a type a trial can set with one scalar (not a mapping, not a list or fixed-size array)
bool IsScalarKey(const io::KeyInfo& info) {
  return !info.section && info.type.find('[') == std::string::npos &&
         info.type.rfind("list of", 0) != 0;
}

// a list or array of scalars: one element of it is a scalar key
bool IsScalarListKey(const io::KeyInfo& info) { return !info.section && !IsScalarKey(info); }

const io::KeyInfo* FindKey(const std::vector<io::KeyInfo>& keys, const std::string& pattern) {
  for (const io::KeyInfo& info : keys) {
    if (info.key == pattern) return &info;
  }
  return nullptr;
}

// trials.key names one scalar key of the run's configuration outside the controller's tuning
void CheckTrialKey(const RunConfig& config, const std::string& key, const std::string& source) {
  const char* where = "trials.key";
  if (key.empty()) {
    throw ConfigError(source, 0, where,
                      "missing: trials.values need the key each trial sets (e.g. "
                      "terrain.random_seed)");
  }
  std::vector<io::detail::PathStep> steps;
  if (!io::detail::ParseOverridePath(key, &steps) || steps.front().is_index()) {
    throw ConfigError(source, 0, where, "malformed key '" + key + "'");
  }
  const std::string& top = steps.front().name;
  for (std::string_view section : kTuningSections) {
    if (top == section) {
      throw ConfigError(source, 0, where,
                        "'" + key + "' is in the controller's tuning (config/" + top +
                            ".yaml): a trial varies the world or the task, never the "
                            "controller");
    }
  }
  if (top == "trials") {
    throw ConfigError(source, 0, where, "'" + key + "': a trial cannot change the trial set");
  }
  // the key as the key list spells it: list indices as []
  std::string pattern;
  std::string parent;
  for (const io::detail::PathStep& step : steps) {
    parent = pattern;
    if (step.is_index()) {
      pattern += "[]";
    } else {
      pattern += (pattern.empty() ? "" : ".") + step.name;
    }
  }
  const std::vector<io::KeyInfo> keys = io::ListKeys(config);
  if (const io::KeyInfo* info = FindKey(keys, pattern)) {
    if (IsScalarKey(*info)) return;
    std::string reason = "'" + key + "' is a " + (info->section ? "mapping" : info->type) +
                         ": a trial sets one scalar value";
    if (IsScalarListKey(*info)) reason += " (one element of it: " + key + "[0])";
    throw ConfigError(source, 0, where, reason);
  }
  // an element of a list or array of scalars, e.g. terrain.slat_heights[1]
  if (steps.back().is_index()) {
    if (const io::KeyInfo* info = FindKey(keys, parent)) {
      if (IsScalarListKey(*info)) return;
    }
  }
  std::vector<std::string> names;
  for (const io::KeyInfo& info : keys) {
    if (!info.section) names.push_back(info.key);
  }
  std::string reason = "unknown key '" + key + "'";
  const std::string hint = io::detail::ClosestName(pattern, names);
  if (!hint.empty()) reason += " (did you mean '" + hint + "'?)";
  throw ConfigError(source, 0, where, reason);
}

// the folder name of a trial: trial_<value>, characters outside [A-Za-z0-9._+-] as '_'
std::string TrialDirName(const std::string& value) {
  std::string name = "trial_";
  for (char c : value) {
    const bool plain = std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' ||
                       c == '+' || c == '-';
    name += plain ? c : '_';
  }
  return name;
}

std::string Percent(double fraction) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.4g %%", 100.0 * fraction);
  return buf;
}

void WriteTrialSetMetricsJson(const RunConfig& config, const TrialSetResult& set,
                              const std::string& path) {
  io::JsonWriter json;
  json.BeginObject();
  json.Key("scenario").Value(config.scenario.name);
  json.Key("description").Value(config.scenario.description);
  json.Key("robot").Value(EnumToName(config.scenario.robot));
  json.Key("passed").Value(set.passed);
  json.Key("interrupted").Value(set.interrupted);
  json.Key("trials").BeginObject();
  WriteTrialSetJson(set, &json);
  json.EndObject();
  json.Key("simulated_s").Value(set.simulated_s);
  json.Key("wall_time_s").Value(set.wall_time_s);
  json.Key("realtime_factor").Value(set.realtime_factor());
  json.EndObject();
  json.WriteFile(path);
}

}  // namespace

bool HasTrials(const ScenarioConfig& scenario) {
  return !scenario.trials.key.empty() || !scenario.trials.values.empty();
}

std::vector<Trial> ExpandTrials(const RunConfig& config, const std::string& source) {
  const TrialsConfig& trials = config.scenario.trials;
  CheckTrialKey(config, trials.key, source);
  if (trials.values.empty()) {
    throw ConfigError(source, 0, "trials.values",
                      "empty: a trial set runs one trial per value, give at least one");
  }
  std::vector<Trial> out;
  for (std::size_t i = 0; i < trials.values.size(); ++i) {
    const std::string where = "trials.values[" + std::to_string(i) + "]";
    const std::string& value = trials.values[i];
    if (value.empty()) throw ConfigError(source, 0, where, "empty value");
    Trial trial;
    trial.value = value;
    trial.dir_name = TrialDirName(value);
    // each trial writes its own folder: values must differ, also as folder names
    for (std::size_t j = 0; j < out.size(); ++j) {
      if (out[j].dir_name == trial.dir_name) {
        throw ConfigError(source, 0, where,
                          "'" + value + "' repeats trials.values[" + std::to_string(j) +
                              "] ('" + out[j].value + "', folder " + trial.dir_name + ")");
      }
    }
    // the scenario with --set key=value; the trial itself is one run
    trial.config = config;
    trial.config.scenario.trials = TrialsConfig{};
    try {
      io::ApplyOverride(trials.key + "=" + value, &trial.config, source);
      ValidateCommandScript(trial.config.scenario.control.commands, source);
      ValidatePayloads(trial.config.scenario.payloads, source);
    } catch (const ConfigError& e) {
      const std::string key = e.key().empty() ? trials.key : e.key();
      throw ConfigError(source, 0, where, "'" + value + "' for " + key + ": " + e.reason());
    }
    out.push_back(std::move(trial));
  }
  return out;
}

std::vector<std::string> TrialSetResult::failed_values() const {
  std::vector<std::string> failed;
  for (const TrialResult& t : trials) {
    if (!t.passed) failed.push_back(t.value);
  }
  return failed;
}

TrialSetResult RunTrials(const RunConfig& config, const RunOptions& options,
                         const std::string& source,
                         const std::function<void(const TrialResult&)>& on_trial) {
  const std::vector<Trial> trials = ExpandTrials(config, source);
  const fs::path out = options.out_dir.empty() ? fs::path("out") / config.scenario.name
                                               : fs::path(options.out_dir);
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw ConfigError(out.string(), 0, "--out", "cannot create folder: " + ec.message());
  io::SaveYamlFile((out / "config.yaml").string(), config);

  TrialSetResult set;
  set.key = config.scenario.trials.key;
  set.min_pass_fraction = config.scenario.trials.min_pass_fraction;
  set.num_trials = static_cast<int>(trials.size());
  set.metrics_path = (out / "metrics.json").string();
  for (const Trial& trial : trials) {
    TrialResult t;
    t.value = trial.value;
    t.out_dir = (out / trial.dir_name).string();
    RunOptions run = options;
    run.out_dir = t.out_dir;
    if (!options.dump_qp_dir.empty()) {
      run.dump_qp_dir = (fs::path(options.dump_qp_dir) / trial.dir_name).string();
    }
    // a trial that cannot start (its setup throws) is a failed trial; the others still run
    try {
      t.result = RunScenario(trial.config, run);
      t.passed = t.result.passed;
    } catch (const std::exception& e) {
      t.setup_error = e.what();
      t.passed = false;
    }
    set.num_passed += t.passed ? 1 : 0;
    set.simulated_s += t.result.metrics.duration;
    set.wall_time_s += t.result.wall_time_s;
    set.interrupted = set.interrupted || t.result.interrupted;
    set.trials.push_back(std::move(t));
    if (on_trial) on_trial(set.trials.back());
    if (set.interrupted) break;
  }
  set.pass_fraction =
      set.num_trials > 0 ? static_cast<double>(set.num_passed) / set.num_trials : 0.0;
  // k of n pass when k >= fraction * n (the tolerance keeps 9 of 10 at 0.9 a pass)
  set.passed = !set.interrupted &&
               set.num_passed >= set.min_pass_fraction * set.num_trials - 1e-9;
  WriteTrialSetMetricsJson(config, set, set.metrics_path);
  return set;
}

std::string TrialSummary(const TrialSetResult& set) {
  std::string text = std::to_string(set.num_passed) + "/" + std::to_string(set.num_trials) +
                     " trials passed (" + set.key + ", need " +
                     Percent(set.min_pass_fraction) + ")";
  const std::vector<std::string> failed = set.failed_values();
  if (!failed.empty()) {
    text += ", failed:";
    for (std::size_t i = 0; i < failed.size(); ++i) text += (i == 0 ? " " : ", ") + failed[i];
  }
  if (set.interrupted) text += ", interrupted";
  return text;
}

void WriteTrialSetJson(const TrialSetResult& set, io::JsonWriter* json) {
  json->Key("key").Value(set.key);
  json->Key("min_pass_fraction").Value(set.min_pass_fraction);
  json->Key("num_trials").Value(set.num_trials);
  json->Key("num_passed").Value(set.num_passed);
  json->Key("pass_fraction").Value(set.pass_fraction);
  json->Key("passed").Value(set.passed);
  json->Key("interrupted").Value(set.interrupted);
  json->Key("failed_values").BeginArray();
  for (const std::string& v : set.failed_values()) json->Value(v);
  json->EndArray();
  json->Key("results").BeginArray();
  for (const TrialResult& t : set.trials) {
    const RunResult& r = t.result;
    json->BeginObject();
    json->Key("value").Value(t.value);
    json->Key("passed").Value(t.passed);
    json->Key("error").Value(!t.setup_error.empty() || r.error);
    if (!t.setup_error.empty()) json->Key("error_message").Value(t.setup_error);
    if (r.error) json->Key("error_message").Value(r.error_message);
    json->Key("interrupted").Value(r.interrupted);
    json->Key("duration_s").Value(r.metrics.duration);
    json->Key("fell").Value(r.metrics.fell);
    json->Key("fall_time_s").Value(r.metrics.fall_time);
    json->Key("fall_reason").Value(r.metrics.fall_reason);
    json->Key("max_trunk_x_m").Value(r.metrics.max_x);
    WriteCriteriaJson(r.verdict, json);
    json->Key("out_dir").Value(t.out_dir);
    if (t.setup_error.empty()) {
      json->Key("metrics_file").Value(r.metrics_path);
    } else {
      json->Key("metrics_file").Null();
    }
    json->EndObject();
  }
  json->EndArray();
}

}  // namespace hector::scenario

#include "hector/sweep/sweep_runner.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>

#include "hector/common/error.h"
#include "hector/io/json_writer.h"
#include "hector/io/yaml_util.h"

namespace fs = std::filesystem;

namespace hector::sweep {
namespace {

// what merge needs of a sweep, without the shard: equal for the shards of one sweep
void SweepIdentity(const std::string& name, int trials, std::uint64_t seed,
                   const std::vector<BinSpec>& bins, io::JsonWriter* json) {
  json->Key("sweep").Value(name);
  json->Key("trials").Value(trials);
  json->Key("seed").Value(static_cast<long long>(seed));
  json->Key("bins").BeginArray();
  for (const BinSpec& b : bins) {
    json->BeginObject();
    json->Key("value").Value(b.value);
    json->Key("edges").Value(std::span<const double>(b.edges));
    json->EndObject();
  }
  json->EndArray();
}

void WriteSweepJson(const SweepConfig& config, const ShardSpec& shard, const std::string& path) {
  io::JsonWriter json;
  json.BeginObject();
  SweepIdentity(config.name, config.trials, config.seed, config.bins, &json);
  json.Key("shard").Value(shard.text());
  json.Key("file").Value(config.file);
  json.Key("base").Value(config.base);
  json.EndObject();
  json.WriteFile(path);
}

// a shard folder's sweep.json
struct SweepMeta {
  SweepConfig config;  // name, trials, seed, bins only
  ShardSpec shard;
};

SweepMeta ReadSweepJson(const std::string& path) {
  if (!fs::is_regular_file(path)) {
    throw ConfigError(path, 0, "", "missing: not the folder of a sweep run");
  }
  const YAML::Node node = io::ParseYamlFile(path);
  SweepMeta m;
  try {
    m.config.name = node["sweep"].as<std::string>();
    m.config.trials = node["trials"].as<int>();
    m.config.seed = node["seed"].as<std::uint64_t>();
    for (const auto& b : node["bins"]) {
      BinSpec spec;
      spec.value = b["value"].as<std::string>();
      for (const auto& e : b["edges"]) spec.edges.push_back(e.as<double>());
      m.config.bins.push_back(spec);
    }
    m.shard = ParseShard(node["shard"].as<std::string>(), path + ": shard");
  } catch (const YAML::Exception& e) {
    throw ConfigError(path, 0, "", std::string("bad sweep.json: ") + e.what());
  }
  if (m.config.trials < 1) throw ConfigError(path, 0, "trials", "must be >= 1");
  return m;
}

std::string IdentityText(const SweepConfig& c) {
  io::JsonWriter json(0);
  json.BeginObject();
  SweepIdentity(c.name, c.trials, c.seed, c.bins, &json);
  json.EndObject();
  return json.str();
}

const char* SignalName(int signal) {
  const char* name = sigabbrev_np(signal);
  return name != nullptr ? name : "?";
}

}  // namespace

TrialRecord RecordFromRun(const TrialDraw& draw, const WorkerOutcome& outcome,
                          const std::string& run_dir) {
  TrialRecord r;
  r.trial = draw.trial;
  r.values = draw.values;
  r.wall_time_s = outcome.wall_time_s;
  r.exit_code = outcome.exit_code;
  switch (outcome.status) {
    case WorkerStatus::kTimedOut:
      r.status = TrialStatus::kTimeout;
      r.failures = {"timeout"};
      r.message = "killed after the sweep's timeout_s";
      return r;
    case WorkerStatus::kSignaled:
      r.status = TrialStatus::kCrash;
      r.signal = outcome.signal;
      r.failures = {std::string("crash (SIG") + SignalName(outcome.signal) + ")"};
      r.message = std::string("ended by signal ") + std::to_string(outcome.signal) + " (" +
                  strsignal(outcome.signal) + ")";
      return r;
    case WorkerStatus::kNotStarted:
      r.status = TrialStatus::kError;
      r.failures = {"not started"};
      r.message = outcome.error;
      return r;
    case WorkerStatus::kExited:
      break;
  }
  const std::string metrics_path = (fs::path(run_dir) / "metrics.json").string();
  if (!fs::is_regular_file(metrics_path)) {
    r.status = TrialStatus::kError;
    r.failures = {"no metrics (exit " + std::to_string(outcome.exit_code) + ")"};
    r.message = "the worker exited with " + std::to_string(outcome.exit_code) +
                " without metrics.json (see its worker.log)";
    return r;
  }
  YAML::Node m;
  try {
    m = YAML::LoadFile(metrics_path);
  } catch (const YAML::Exception& e) {
    r.status = TrialStatus::kError;
    r.failures = {"bad metrics"};
    r.message = std::string("unreadable metrics.json: ") + e.what();
    return r;
  }
  r.status = TrialStatus::kOk;
  r.passed = m["passed"] && m["passed"].as<bool>();
  if (m["error"] && m["error"].as<bool>()) {
    r.status = TrialStatus::kError;
    r.passed = false;
    r.failures.push_back("run error");
    if (m["error_message"]) r.message = m["error_message"].as<std::string>();
  }
  if (m["interrupted"] && m["interrupted"].as<bool>()) {
    r.status = TrialStatus::kError;
    r.passed = false;
    r.failures.push_back("interrupted");
  }
  auto number = [](const YAML::Node& n) {
    double v = std::nan("");
    if (n && n.IsScalar()) io::detail::ParseDouble(n.Scalar(), &v);
    return v;
  };
  if (const YAML::Node metrics = m["metrics"]) {
    r.metrics.emplace_back("duration_s", number(metrics["duration_s"]));
    r.metrics.emplace_back("fell", metrics["fell"] && metrics["fell"].as<bool>() ? 1.0 : 0.0);
    r.metrics.emplace_back("fall_time_s", number(metrics["fall_time_s"]));
  }
  for (const auto& c : m["criteria"]) {
    const std::string name = c["name"].as<std::string>();
    r.metrics.emplace_back(name, number(c["value"]));
    if (c["passed"] && !c["passed"].as<bool>()) r.failures.push_back(name);
  }
  if (!r.passed && r.failures.empty()) r.failures.push_back("failed");
  return r;
}

SweepSummary RunSweep(const SweepConfig& config, const SweepRunOptions& options) {
  HECTOR_DEMAND(!options.worker_argv.empty());
  const fs::path out(options.out_dir);
  std::error_code ec;
  fs::create_directories(out / "runs", ec);
  if (ec) throw ConfigError(options.out_dir, 0, "--out", "cannot create: " + ec.message());
  WriteSweepJson(config, options.shard, (out / "sweep.json").string());
  // the shard's trials and their worker commands
  std::vector<TrialDraw> draws;
  std::vector<WorkerJob> jobs;
  for (int k = 0; k < config.trials; ++k) {
    if (!options.shard.Contains(k)) continue;
    draws.push_back(DrawTrial(config, k));
    const fs::path run_dir = out / "runs" / ("trial_" + std::to_string(k));
    fs::remove_all(run_dir, ec);
    fs::create_directories(run_dir, ec);
    WorkerJob job;
    job.argv = options.worker_argv;
    job.argv.insert(job.argv.end(),
                    {config.base, "--out", run_dir.string(), "--no-plots", "--quiet"});
    for (const std::string& o : draws.back().overrides) job.argv.insert(job.argv.end(), {"--set", o});
    job.log_path = (run_dir / "worker.log").string();
    jobs.push_back(job);
  }
  const std::string jsonl = (out / "trials.jsonl").string();
  std::ofstream lines(jsonl, std::ios::trunc);
  if (!lines) throw ConfigError(jsonl, 0, "", "cannot write");
  int done = 0;
  RunWorkerJobs(jobs, std::max(1, options.jobs), config.timeout_s,
                [&](std::size_t i, const WorkerOutcome& outcome) {
                  const fs::path run_dir = out / "runs" / ("trial_" + std::to_string(draws[i].trial));
                  const TrialRecord r = RecordFromRun(draws[i], outcome, run_dir.string());
                  lines << TrialRecordJson(r) << "\n";
                  lines.flush();
                  std::error_code rm;
                  if (!options.keep_runs) {
                    if (r.passed) {
                      fs::remove_all(run_dir, rm);
                    } else {
                      fs::remove(run_dir / "log.csv", rm);
                    }
                  }
                  ++done;
                  if (options.on_trial) options.on_trial(r, done, static_cast<int>(jobs.size()));
                });
  lines.close();
  fs::remove(out / "runs", ec);  // only when empty
  // the summary from the file, as merge reads it
  const SweepSummary summary = Summarize(config.name, config.trials, options.shard, config.bins,
                                         ReadTrialsJsonl(jsonl));
  std::ofstream(out / "summary.json") << SummaryJson(summary) << "\n";
  return summary;
}

SweepSummary MergeSweeps(const std::vector<std::string>& dirs, const std::string& out_dir) {
  if (dirs.empty()) throw ConfigError("", 0, "DIR", "give the folders of the shards to merge");
  SweepConfig identity;
  std::string identity_text;
  std::map<int, TrialRecord> by_trial;
  for (const std::string& dir : dirs) {
    const SweepMeta meta = ReadSweepJson((fs::path(dir) / "sweep.json").string());
    const std::string text = IdentityText(meta.config);
    if (identity_text.empty()) {
      identity = meta.config;
      identity_text = text;
    } else if (text != identity_text) {
      throw ConfigError(dir, 0, "sweep.json",
                        "a different sweep from " + dirs.front() + " (name, trials, seed or bins)");
    }
    const std::string jsonl = (fs::path(dir) / "trials.jsonl").string();
    for (TrialRecord& r : ReadTrialsJsonl(jsonl)) {
      if (r.trial < 0 || r.trial >= identity.trials) {
        throw ConfigError(jsonl, 0, "trial", "trial " + std::to_string(r.trial) + " out of range");
      }
      if (by_trial.count(r.trial) != 0) {
        throw ConfigError(jsonl, 0, "trial",
                          "trial " + std::to_string(r.trial) + " is recorded twice");
      }
      by_trial.emplace(r.trial, std::move(r));
    }
  }
  const fs::path out(out_dir);
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw ConfigError(out_dir, 0, "--out", "cannot create: " + ec.message());
  {
    io::JsonWriter json;
    json.BeginObject();
    SweepIdentity(identity.name, identity.trials, identity.seed, identity.bins, &json);
    json.Key("shard").Value("0/1");
    json.Key("merged_from").BeginArray();
    for (const std::string& d : dirs) json.Value(d);
    json.EndArray();
    json.EndObject();
    json.WriteFile((out / "sweep.json").string());
  }
  std::vector<TrialRecord> records;
  std::ofstream lines(out / "trials.jsonl", std::ios::trunc);
  for (auto& [k, r] : by_trial) {
    lines << TrialRecordJson(r) << "\n";
    records.push_back(r);
  }
  lines.close();
  const SweepSummary summary =
      Summarize(identity.name, identity.trials, ShardSpec{}, identity.bins, records);
  std::ofstream(out / "summary.json") << SummaryJson(summary) << "\n";
  return summary;
}

}  // namespace hector::sweep

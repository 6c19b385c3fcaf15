#include "hector/scenario/suite.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "hector/common/error.h"
#include "hector/io/json_writer.h"

namespace hector::scenario {
namespace fs = std::filesystem;
namespace {

std::string Num(double v, int precision = 3) {
  if (!std::isfinite(v)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*g", precision, v);
  return buf;
}

// The metrics of one run, compactly: the criteria values (only the failed ones when
// failed_only), the fall and the error.
std::string RunMetrics(const RunResult& r, bool failed_only) {
  std::ostringstream os;
  bool first = true;
  for (const CriterionResult& c : r.verdict.criteria) {
    if (c.name == "no_fall" || (failed_only && c.passed)) continue;
    if (!first) os << ", ";
    os << c.name << " " << Num(c.value) << (c.passed ? "" : " (FAIL)");
    first = false;
  }
  if (r.metrics.fell) {
    if (!first) os << ", ";
    os << "fell at " << Num(r.metrics.fall_time) << " s (" << r.metrics.fall_reason << ")";
    first = false;
  }
  if (r.error) os << (first ? "" : ", ") << "error: " << r.error_message;
  if (!r.observer_error.empty()) {
    os << (first && !r.error ? "" : ", ") << r.observer_error;
  }
  return os.str();
}

// A trial set: "k/n trials passed (key, need p %)", then each failed value with its reason.
std::string TrialSetMetrics(const TrialSetResult& set) {
  std::ostringstream os;
  os << std::to_string(set.num_passed) << "/" << std::to_string(set.num_trials)
     << " trials passed (" << set.key << ", need " << Num(100.0 * set.min_pass_fraction, 4)
     << " %)";
  bool first = true;
  for (const TrialResult& t : set.trials) {
    if (t.passed) continue;
    os << (first ? "; failed: " : "; ") << t.value << " ("
       << (t.setup_error.empty() ? RunMetrics(t.result, true) : "error: " + t.setup_error)
       << ")";
    first = false;
  }
  if (set.interrupted) os << "; interrupted";
  return os.str();
}

// The metrics a reader wants per scenario: the criteria values, compactly.
std::string KeyMetrics(const SuiteEntry& e) {
  if (!e.error.empty()) return e.error;
  if (e.trials) return TrialSetMetrics(*e.trials);
  return RunMetrics(e.result, false);
}

double RealtimeFactor(const SuiteEntry& e) {
  return e.trials ? e.trials->realtime_factor() : e.result.realtime_factor;
}

// whether --only names the scenario of file (its name as the file gives it, without the
// suite's overrides; a file that does not load is selected by its stem and reports its error)
bool IsSelected(const std::string& file, const std::vector<std::string>& only) {
  std::string name = fs::path(file).stem().string();
  try {
    name = LoadRunConfig(file, LoadOptions{}).scenario.name;
  } catch (const std::exception&) {
    // the row of this file is decided by the load with the overrides below
  }
  for (const std::string& o : only) {
    if (o == name || o == name + kEstimatedSuffix) return true;
  }
  return false;
}

}  // namespace

std::vector<SuiteVariant> SuiteVariants(const std::string& file,
                                        const std::vector<std::string>& overrides) {
  std::vector<SuiteVariant> variants{SuiteVariant{}};
  try {
    LoadOptions load;
    load.overrides = overrides;
    const RunConfig config = LoadRunConfig(file, load);
    // issue #15 item 5: a load scenario of the humanoid also runs on the online estimate
    if (config.scenario.robot == RobotForm::kHumanoid && !config.scenario.payloads.empty() &&
        config.scenario.control.payload_source == control::PayloadSource::kScenario) {
      variants.push_back(
          SuiteVariant{kEstimatedSuffix, {"control.payload_source=estimated"}});
    }
  } catch (const std::exception&) {
    // a file that does not load is one row, with its error
  }
  return variants;
}

std::vector<std::string> ListSuiteScenarios(const std::string& dir) {
  std::vector<std::string> files;
  if (!fs::is_directory(dir)) throw ConfigError(dir, 0, "", "scenario folder does not exist");
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    if (entry.path().extension() != ".yaml") continue;
    files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string SuiteMarkdown(const std::vector<SuiteEntry>& entries) {
  std::ostringstream os;
  os << "| scenario | pass | realtime factor | key metrics |\n|---|---|---|---|\n";
  for (const SuiteEntry& e : entries) {
    os << "| " << e.name << " | " << (e.passed ? "PASS" : "FAIL") << " | "
       << (e.error.empty() ? Num(RealtimeFactor(e), 3) + "x" : "-") << " | "
       << KeyMetrics(e) << " |\n";
  }
  return os.str();
}

std::vector<SuiteEntry> RunSuite(const SuiteOptions& options) {
  const std::string dir = options.scenario_dir.empty()
                              ? (fs::path(HECTOR_SOURCE_DIR) / "scenarios").string()
                              : options.scenario_dir;
  std::vector<std::string> files = ListSuiteScenarios(dir);
  std::printf("suite: %zu scenarios in %s\n", files.size(), dir.c_str());
  for (const std::string& f : files) std::printf("  %s\n", fs::path(f).filename().c_str());
  std::fflush(stdout);

  std::vector<SuiteEntry> entries;
  // one row: the file with the suite's overrides plus the variant's, named name + suffix
  const auto run_entry = [&](const std::string& file, const SuiteVariant& variant) {
    SuiteEntry e;
    e.file = file;
    e.name = fs::path(file).stem().string() + variant.suffix;
    try {
      LoadOptions load;
      load.overrides = options.overrides;
      load.overrides.insert(load.overrides.end(), variant.overrides.begin(),
                            variant.overrides.end());
      const RunConfig config = LoadRunConfig(file, load);
      e.name = config.scenario.name + variant.suffix;
      if (!options.only.empty() &&
          std::find(options.only.begin(), options.only.end(), e.name) == options.only.end()) {
        return;
      }
      RunOptions run;
      run.out_dir = (fs::path(options.out_dir) / e.name).string();
      run.plots = options.plots;
      run.make_observer = options.make_observer;
      if (HasTrials(config.scenario)) {
        e.trials = RunTrials(config, run, file, [&](const TrialResult& t) {
          std::printf("  %-14s trial %s=%s %s  %s\n", e.name.c_str(),
                      config.scenario.trials.key.c_str(), t.value.c_str(),
                      t.passed ? "PASS" : "FAIL",
                      t.setup_error.empty() ? RunMetrics(t.result, false).c_str()
                                            : ("error: " + t.setup_error).c_str());
          std::fflush(stdout);
        });
        e.passed = e.trials->passed;
      } else {
        e.result = RunScenario(config, run);
        e.passed = e.result.passed;
      }
    } catch (const std::exception& ex) {
      e.error = ex.what();
      e.passed = false;
    }
    std::printf("%-16s %s  %s\n", e.name.c_str(), e.passed ? "PASS" : "FAIL", KeyMetrics(e).c_str());
    std::fflush(stdout);
    entries.push_back(std::move(e));
  };
  for (const std::string& file : files) {
    // --only: a scenario left out is not loaded with the overrides (an override meant for the
    // chosen ones, e.g. trials.values=[3], may not apply to the others)
    if (!options.only.empty() && !IsSelected(file, options.only)) continue;
    for (const SuiteVariant& variant : SuiteVariants(file, options.overrides)) {
      run_entry(file, variant);
    }
  }

  fs::create_directories(options.out_dir);
  const std::string md = SuiteMarkdown(entries);
  std::ofstream(fs::path(options.out_dir) / "suite.md") << md;
  io::JsonWriter json;
  json.BeginObject();
  int passed = 0;
  for (const SuiteEntry& e : entries) passed += e.passed ? 1 : 0;
  json.Key("passed").Value(passed == static_cast<int>(entries.size()));
  json.Key("num_passed").Value(passed);
  json.Key("num_scenarios").Value(static_cast<int>(entries.size()));
  json.Key("scenarios").BeginArray();
  for (const SuiteEntry& e : entries) {
    json.BeginObject();
    json.Key("name").Value(e.name);
    json.Key("file").Value(e.file);
    json.Key("passed").Value(e.passed);
    if (!e.error.empty()) json.Key("error").Value(e.error);
    json.Key("realtime_factor").Value(RealtimeFactor(e));
    if (e.trials) {
      json.Key("metrics_file").Value(e.trials->metrics_path);
      json.Key("trials").BeginObject();
      WriteTrialSetJson(*e.trials, &json);
      json.EndObject();
    } else {
      json.Key("metrics_file").Value(e.result.metrics_path);
      WriteCriteriaJson(e.result.verdict, &json);
    }
    json.EndObject();
  }
  json.EndArray();
  json.EndObject();
  json.WriteFile((fs::path(options.out_dir) / "suite.json").string());
  std::printf("\n%s\nsuite: %d of %zu passed; table in %s/suite.md\n", md.c_str(), passed,
              entries.size(), options.out_dir.c_str());
  return entries;
}

}  // namespace hector::scenario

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

// The metrics a reader wants per scenario: the criteria values, compactly.
std::string KeyMetrics(const SuiteEntry& e) {
  if (!e.error.empty()) return e.error;
  std::ostringstream os;
  bool first = true;
  for (const CriterionResult& c : e.result.verdict.criteria) {
    if (c.name == "no_fall") continue;
    if (!first) os << ", ";
    os << c.name << " " << Num(c.value) << (c.passed ? "" : " (FAIL)");
    first = false;
  }
  if (e.result.metrics.fell) {
    if (!first) os << ", ";
    os << "fell at " << Num(e.result.metrics.fall_time) << " s (" << e.result.metrics.fall_reason
       << ")";
  }
  if (e.result.error) os << (first ? "" : ", ") << "error: " << e.result.error_message;
  return os.str();
}

}  // namespace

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
       << (e.error.empty() ? Num(e.result.realtime_factor, 3) + "x" : "-") << " | "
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
  for (const std::string& file : files) {
    SuiteEntry e;
    e.file = file;
    e.name = fs::path(file).stem().string();
    try {
      LoadOptions load;
      load.overrides = options.overrides;
      const RunConfig config = LoadRunConfig(file, load);
      e.name = config.scenario.name;
      if (!options.only.empty() &&
          std::find(options.only.begin(), options.only.end(), e.name) == options.only.end()) {
        continue;
      }
      RunOptions run;
      run.out_dir = (fs::path(options.out_dir) / e.name).string();
      run.plots = options.plots;
      e.result = RunScenario(config, run);
      e.passed = e.result.passed;
    } catch (const std::exception& ex) {
      e.error = ex.what();
      e.passed = false;
    }
    std::printf("%-16s %s  %s\n", e.name.c_str(), e.passed ? "PASS" : "FAIL", KeyMetrics(e).c_str());
    std::fflush(stdout);
    entries.push_back(std::move(e));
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
    json.Key("realtime_factor").Value(e.result.realtime_factor);
    json.Key("metrics_file").Value(e.result.metrics_path);
    json.Key("criteria").BeginArray();
    for (const CriterionResult& c : e.result.verdict.criteria) {
      json.BeginObject();
      json.Key("name").Value(c.name);
      json.Key("value").Value(c.value);
      json.Key("threshold").Value(c.threshold);
      json.Key("passed").Value(c.passed);
      json.EndObject();
    }
    json.EndArray();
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

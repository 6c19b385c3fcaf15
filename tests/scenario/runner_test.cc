// The loading half of scenario/runner.cc: the defaults of a run come from one config folder
// (every file present, never a silent fall back to the compiled-in values), the scenario file
// on top, then --set overrides.
#include "hector/scenario/runner.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "common/config_test_util.h"
#include "hector/common/error.h"
#include "hector/common/rotation.h"
#include "hector/scenario/log_reader.h"
#include "scenario/scenario_test_util.h"

namespace hector::scenario {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const std::string kConfigDir = std::string(HECTOR_SOURCE_DIR) + "/config";

// A fresh copy of the repository's config folder under the test's temporary folder.
fs::path CopyConfigDir(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const auto& entry : fs::directory_iterator(kConfigDir)) {
    fs::copy_file(entry.path(), dir / entry.path().filename());
  }
  return dir;
}

TEST(RunnerTest, DefaultsComeFromTheConfigFolder) {
  const RunConfig built_in;
  const RunConfig defaults = LoadDefaultConfig("");
  // config/mpc.yaml departs from the compiled-in MpcConfig on these keys (see there)
  EXPECT_EQ(built_in.mpc.f_min, 1.0);
  EXPECT_EQ(defaults.mpc.f_min, 5.0);
  EXPECT_EQ(built_in.mpc.riccati_tolerance, 0.0);
  EXPECT_EQ(defaults.mpc.riccati_tolerance, 1e-5);
  EXPECT_EQ(LoadDefaultConfig(kConfigDir).mpc.f_min, 5.0);
}

TEST(RunnerTest, EveryConfigFileListsEveryKeyOfItsSection) {
  const RunConfig c;
  hector::test::ExpectEveryKeyPresent(c.sim, kConfigDir + "/sim.yaml");
  hector::test::ExpectEveryKeyPresent(c.fixture, kConfigDir + "/fixture.yaml");
  hector::test::ExpectEveryKeyPresent(c.controller, kConfigDir + "/controller.yaml");
  hector::test::ExpectEveryKeyPresent(c.estimator, kConfigDir + "/estimator.yaml");
  hector::test::ExpectEveryKeyPresent(c.mpc, kConfigDir + "/mpc.yaml");
  hector::test::ExpectEveryKeyPresent(c.gains, kConfigDir + "/gains.yaml");
  hector::test::ExpectEveryKeyPresent(c.gaits, kConfigDir + "/gaits.yaml");
}

TEST(RunnerTest, MissingConfigFolderIsAnError) {
  try {
    LoadDefaultConfig("/nonexistent/hector_config");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), "/nonexistent/hector_config");
    EXPECT_EQ(e.key(), "--config-dir");
    EXPECT_EQ(e.reason(), "no such folder");
  }
}

TEST(RunnerTest, EachMissingConfigFileIsAnError) {
  for (const char* file :
       {"sim.yaml", "fixture.yaml", "controller.yaml", "estimator.yaml", "mpc.yaml", "gains.yaml",
        "gaits.yaml"}) {
    const fs::path dir = CopyConfigDir("hector_runner_test_partial");
    fs::remove(dir / file);
    try {
      LoadDefaultConfig(dir.string());
      ADD_FAILURE() << "no error without " << file;
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.file(), (dir / file).string());
      EXPECT_THAT(e.reason(), HasSubstr("default config file missing"));
    }
  }
}

TEST(RunnerTest, ScenarioAndOverridesGoOnTopOfTheFolder) {
  const fs::path dir = CopyConfigDir("hector_runner_test_layers");
  // a folder file may set only some keys of its section; the others keep the built-in values
  std::ofstream(dir / "mpc.yaml", std::ios::trunc) << "horizon: 12\nsolver: riccati\n";
  const fs::path scenario = dir / "scenario.yaml";
  std::ofstream(scenario) << "name: layers\nduration_s: 1\nmpc: {dt: 0.03}\n";
  LoadOptions options;
  options.config_dir = dir.string();
  options.overrides = {"mpc.horizon=20"};
  const RunConfig config = LoadRunConfig(scenario.string(), options);
  EXPECT_EQ(config.mpc.horizon, 20);                     // --set
  EXPECT_EQ(config.mpc.dt, 0.03);                        // scenario
  EXPECT_EQ(config.mpc.solver, mpc::MpcSolver::kRiccati);  // folder
  EXPECT_EQ(config.mpc.f_min, mpc::MpcConfig{}.f_min);   // built-in (not in the folder's file)
}


// --- building and running (a short PD-baseline stand) ---
using test::FreshDir;
using test::ReadFile;
using test::WriteStandScenario;

int CountLines(const std::string& text) {
  int n = 0;
  for (char c : text) n += c == '\n' ? 1 : 0;
  return n;
}

RunOptions Quiet(const fs::path& out) {
  RunOptions o;
  o.out_dir = out.string();
  o.plots = false;
  return o;
}

TEST(RunnerTest, LoadsDefaultsThenTheScenarioThenTheOverrides) {
  const fs::path dir = FreshDir("load");
  const std::string file = WriteStandScenario(dir, "s.yaml", "load_test", 2.0);
  LoadOptions options;
  options.overrides = {"duration_s=0.75", "sim.seed=4"};
  const RunConfig config = LoadRunConfig(file, options);
  EXPECT_EQ(config.scenario.name, "load_test");
  EXPECT_TRUE(config.use_fixture);
  EXPECT_DOUBLE_EQ(config.scenario.duration_s, 0.75);  // the override wins over the file
  EXPECT_EQ(config.sim.seed, 4);
}

TEST(RunnerTest, BadScenarioIsAConfigErrorNamingTheFile) {
  const fs::path dir = FreshDir("bad");
  const std::string file =
      WriteStandScenario(dir, "bad.yaml", "bad", 1.0, "pass:\n  max_com_drfit: 0.02\n");
  try {
    LoadRunConfig(file, LoadOptions{});
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), file);
    EXPECT_NE(std::string(e.what()).find("max_com_drfit"), std::string::npos) << e.what();
  }
}

TEST(RunnerTest, PlotWindowIsLoadedAndMustBeIncreasing) {
  const fs::path dir = FreshDir("plot_window");
  const RunConfig config = LoadRunConfig(
      WriteStandScenario(dir, "ok.yaml", "plot_window_test", 1.0, "plot_window: [0.25, 0.75]\n"),
      LoadOptions{});
  ASSERT_TRUE(config.scenario.plot_window.has_value());
  EXPECT_DOUBLE_EQ((*config.scenario.plot_window)[0], 0.25);
  EXPECT_DOUBLE_EQ((*config.scenario.plot_window)[1], 0.75);
  EXPECT_FALSE(LoadRunConfig(WriteStandScenario(dir, "none.yaml", "x", 1.0), LoadOptions{})
                   .scenario.plot_window.has_value());
  // t0 >= t1, in the file or from --set (hector run --plot-window), names file and key
  const std::string bad =
      WriteStandScenario(dir, "bad.yaml", "plot_window_bad", 1.0, "plot_window: [5, 3]\n");
  LoadOptions set;
  set.overrides = {"plot_window=[2, 2]"};
  for (const auto& [file, options] :
       {std::pair{bad, LoadOptions{}},
        std::pair{WriteStandScenario(dir, "set.yaml", "x", 1.0), set}}) {
    try {
      LoadRunConfig(file, options);
      ADD_FAILURE() << "expected ConfigError for " << file;
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.file(), file);
      EXPECT_EQ(e.key(), "plot_window");
    }
  }
}

TEST(RunnerTest, BuildsThePlantAndOnlyTheBaselineController) {
  const fs::path dir = FreshDir("build");
  const RunConfig config =
      LoadRunConfig(WriteStandScenario(dir, "s.yaml", "build_test", 1.0), LoadOptions{});
  ClosedLoop loop(config);
  EXPECT_EQ(loop.plant().num_joints(), kMaxJoints);
  EXPECT_EQ(loop.controller(), nullptr);  // use_fixture: no MPC controller
  // the initial state is the stand keyframe: feet on the ground, trunk up and level
  const robot::GroundTruth& truth = loop.plant().ground_truth();
  EXPECT_TRUE(truth.foot_contact[kLeft]);
  EXPECT_TRUE(truth.foot_contact[kRight]);
  EXPECT_GT(truth.p_WB.z(), 0.4);
  const Vec3 rpy = EulerZyxFromRotation(
      RotationFromQuat(truth.quat_WB(0), truth.quat_WB(1), truth.quat_WB(2), truth.quat_WB(3)));
  EXPECT_NEAR(rpy.x(), 0.0, 0.05);
  EXPECT_NEAR(rpy.y(), 0.0, 0.05);
}

TEST(RunnerTest, APassingRunWritesLogMetricsAndConfig) {
  const fs::path dir = FreshDir("pass");
  const fs::path out = dir / "out";
  const RunConfig config = LoadRunConfig(
      WriteStandScenario(dir, "s.yaml", "pass_test", 0.5, "pass:\n  max_com_drift: 0.05\n"),
      LoadOptions{});
  const RunResult r = RunScenario(config, Quiet(out));
  EXPECT_TRUE(r.passed);
  EXPECT_FALSE(r.error) << r.error_message;
  EXPECT_EQ(r.exit_code(), 0);
  EXPECT_NEAR(r.metrics.duration, 0.5, 0.01);
  EXPECT_FALSE(r.metrics.fell);
  ASSERT_EQ(r.log_path, (out / "log.csv").string());
  const std::string log = ReadFile(r.log_path);
  EXPECT_EQ(log.rfind("t_s,", 0), 0u) << log.substr(0, 80);
  // one row every log_decimation control ticks, plus the header
  const double rows = 0.5 / (config.sim.control_period * config.scenario.log_decimation);
  EXPECT_NEAR(CountLines(log) - 1, rows, 2.0);
  const std::string metrics = ReadFile(r.metrics_path);
  EXPECT_NE(metrics.find("\"passed\": true"), std::string::npos) << metrics;
  EXPECT_NE(metrics.find("\"max_com_drift\""), std::string::npos) << metrics;
  // config.yaml is the effective configuration: it runs again as it is
  const RunConfig again = LoadRunConfig((out / "config.yaml").string(), LoadOptions{});
  EXPECT_EQ(again.scenario.name, "pass_test");
  EXPECT_DOUBLE_EQ(again.scenario.duration_s, 0.5);
}

TEST(RunnerTest, AFailingCriterionFailsTheRunAndKeepsTheLog) {
  const fs::path dir = FreshDir("fail");
  const RunConfig config = LoadRunConfig(
      WriteStandScenario(dir, "s.yaml", "fail_test", 0.3, "pass:\n  max_com_drift: 0.0\n"),
      LoadOptions{});
  const RunResult r = RunScenario(config, Quiet(dir / "out"));
  EXPECT_FALSE(r.passed);
  EXPECT_EQ(r.exit_code(), 1);
  EXPECT_GT(fs::file_size(r.log_path), 100u);
  ASSERT_FALSE(r.verdict.criteria.empty());
  bool drift_failed = false;
  for (const CriterionResult& c : r.verdict.criteria) {
    if (c.name == "max_com_drift") drift_failed = !c.passed;
  }
  EXPECT_TRUE(drift_failed);
  EXPECT_NE(ReadFile(r.metrics_path).find("\"passed\": false"), std::string::npos);
}


// --- the before_tick hook `hector drive` uses ---
RunConfig LoadStandPd(const std::vector<std::string>& overrides) {
  LoadOptions options;
  options.overrides = overrides;
  return LoadRunConfig(std::string(HECTOR_SOURCE_DIR) + "/scenarios/fixtures/stand_pd.yaml",
                       options);
}

int CountCsvRows(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line;
  int rows = -1;  // the header
  while (std::getline(in, line)) ++rows;
  return rows;
}

TEST(RunnerTest, BeforeTickCommandsTheLoopAndCanEndTheRunEarly) {
  // what `hector drive` does: an external command every tick, and a stop that is not a
  // failure; the log and metrics cover the ticks that ran
  const fs::path dir = FreshDir("hook");
  RunOptions options;
  options.out_dir = dir.string();
  options.plots = false;
  int calls = 0;
  options.before_tick = [&](ClosedLoop& loop) {
    if (loop.tick() == 50) return false;
    control::OperatorCommand command;
    command.vx = 0.2;
    loop.SetOperatorCommand(command);
    ++calls;
    return true;
  };
  const RunResult r = RunScenario(LoadStandPd({"duration_s=5"}), options);
  EXPECT_EQ(calls, 50);
  EXPECT_TRUE(r.stopped);
  EXPECT_TRUE(r.passed) << "ending early is not a failure";
  EXPECT_NEAR(r.metrics.duration, 0.05, 1e-9);
  EXPECT_EQ(CountCsvRows(dir / "log.csv"), 5);
  // the logged command is the hook's, not the (empty) script's
  std::string error;
  const std::vector<std::string> header = ReadCsvHeader((dir / "log.csv").string(), &error);
  const auto column = std::find(header.begin(), header.end(), "cmd_vx_mps") - header.begin();
  std::ifstream in(dir / "log.csv");
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::stringstream fields(line);
    std::string field;
    for (long i = 0; i <= column; ++i) std::getline(fields, field, ',');
    EXPECT_EQ(field, "0.2");
  }
  EXPECT_NE(ReadFile(dir / "metrics.json").find("\"stopped\": true"), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace hector::scenario

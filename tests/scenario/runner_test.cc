// RunScenario (scenario/runner.h) on the PD fixture scenario: the files a run writes, the
// before_tick hook `hector drive` uses (external command, ending early), and the verdict.
#include "hector/scenario/runner.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "hector/scenario/log_reader.h"

namespace hector::scenario {
namespace {

namespace fs = std::filesystem;

RunConfig Load(const std::vector<std::string>& overrides) {
  LoadOptions options;
  options.overrides = overrides;
  return LoadRunConfig(std::string(HECTOR_SOURCE_DIR) + "/scenarios/fixtures/stand_pd.yaml",
                       options);
}

fs::path FreshDir(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) /
                       ("hector_runner_test_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(dir);
  return dir;
}

std::string ReadText(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

int CountRows(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line;
  int rows = -1;  // the header
  while (std::getline(in, line)) ++rows;
  return rows;
}

TEST(RunnerTest, ARunWritesConfigLogAndMetrics) {
  const fs::path dir = FreshDir("files");
  RunOptions options;
  options.out_dir = dir.string();
  options.plots = false;
  const RunResult r = RunScenario(Load({"duration_s=0.2"}), options);
  EXPECT_TRUE(r.passed);
  EXPECT_FALSE(r.stopped || r.interrupted || r.error);
  EXPECT_EQ(r.exit_code(), 0);
  EXPECT_NEAR(r.metrics.duration, 0.2, 1e-9);
  EXPECT_EQ(r.mpc.updates, 0);  // the fixture has no MPC
  EXPECT_EQ(r.log_path, (dir / "log.csv").string());
  EXPECT_EQ(CountRows(dir / "log.csv"), 20);  // 200 ticks, one row every 10
  EXPECT_NE(ReadText(dir / "config.yaml").find("use_fixture: true"), std::string::npos);
  const std::string metrics = ReadText(dir / "metrics.json");
  EXPECT_NE(metrics.find("\"scenario\": \"stand_pd\""), std::string::npos) << metrics;
  EXPECT_NE(metrics.find("\"passed\": true"), std::string::npos) << metrics;
  EXPECT_NE(metrics.find("\"stopped\": false"), std::string::npos) << metrics;
  fs::remove_all(dir);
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
  const RunResult r = RunScenario(Load({"duration_s=5"}), options);
  EXPECT_EQ(calls, 50);
  EXPECT_TRUE(r.stopped);
  EXPECT_TRUE(r.passed) << "ending early is not a failure";
  EXPECT_NEAR(r.metrics.duration, 0.05, 1e-9);
  EXPECT_EQ(CountRows(dir / "log.csv"), 5);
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
  EXPECT_NE(ReadText(dir / "metrics.json").find("\"stopped\": true"), std::string::npos);
  fs::remove_all(dir);
}

TEST(RunnerTest, AFailedCriterionFailsTheRunAndKeepsItsFiles) {
  const fs::path dir = FreshDir("fail");
  RunOptions options;
  options.out_dir = dir.string();
  options.plots = false;
  const RunResult r = RunScenario(Load({"duration_s=0.1", "pass.max_com_drift=0.0"}), options);
  EXPECT_FALSE(r.passed);
  EXPECT_EQ(r.exit_code(), 1);
  EXPECT_EQ(CountRows(dir / "log.csv"), 10);
  EXPECT_NE(ReadText(dir / "metrics.json").find("\"passed\": false"), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace hector::scenario

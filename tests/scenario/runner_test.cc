// The loading half of scenario/runner.cc: the defaults of a run come from one config folder
// (every file present, never a silent fall back to the compiled-in values), the scenario file
// on top, then --set overrides.
#include "hector/scenario/runner.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "common/config_test_util.h"
#include "hector/common/error.h"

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
  test::ExpectEveryKeyPresent(c.sim, kConfigDir + "/sim.yaml");
  test::ExpectEveryKeyPresent(c.fixture, kConfigDir + "/fixture.yaml");
  test::ExpectEveryKeyPresent(c.controller, kConfigDir + "/controller.yaml");
  test::ExpectEveryKeyPresent(c.mpc, kConfigDir + "/mpc.yaml");
  test::ExpectEveryKeyPresent(c.gains, kConfigDir + "/gains.yaml");
  test::ExpectEveryKeyPresent(c.gaits, kConfigDir + "/gaits.yaml");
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
       {"sim.yaml", "fixture.yaml", "controller.yaml", "mpc.yaml", "gains.yaml", "gaits.yaml"}) {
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

}  // namespace
}  // namespace hector::scenario

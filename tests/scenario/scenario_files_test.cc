// One controller, one set of weights and gains for every experiment (issue #12): the scenario
// files under scenarios/ describe the world and the task (commands, terrain, payloads,
// disturbances, initial state, duration, pass criteria) and never tune the controller. Every
// file is checked twice: no top-level section of the controller's tuning (kTuningSections of
// scenario/trials.h), also not as the key of a trial set, and its effective configuration's
// tuning sections equal the defaults of config/, in every trial of a set too.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "hector/io/config_io.h"
#include "hector/scenario/runner.h"
#include "hector/scenario/trials.h"

namespace hector::scenario {
namespace {

namespace fs = std::filesystem;


std::vector<fs::path> ScenarioFiles() {
  std::vector<fs::path> files;
  const fs::path dir = fs::path(HECTOR_SOURCE_DIR) / "scenarios";
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (entry.is_regular_file() && entry.path().extension() == ".yaml") {
      files.push_back(entry.path());
    }
  }
  return files;
}

TEST(ScenarioFilesTest, ThereAreScenarios) { EXPECT_GE(ScenarioFiles().size(), 8u); }

TEST(ScenarioFilesTest, NoScenarioTunesTheController) {
  for (const fs::path& file : ScenarioFiles()) {
    const YAML::Node root = YAML::LoadFile(file.string());
    ASSERT_TRUE(root.IsMap()) << file;
    for (const auto& kv : root) {
      const std::string key = kv.first.as<std::string>();
      for (std::string_view section : kTuningSections) {
        EXPECT_NE(key, section) << file << " sets '" << key
                                << ".*': a scenario describes the world and the task, never "
                                   "the controller's tuning (config/" << section << ".yaml)";
      }
    }
    // a trial set varies the world or the task too (the loader also refuses it)
    if (root["trials"] && root["trials"]["key"]) {
      const std::string key = root["trials"]["key"].as<std::string>();
      const std::string top = key.substr(0, key.find_first_of(".["));
      for (std::string_view section : kTuningSections) {
        EXPECT_NE(top, section) << file << ": trials.key '" << key << "' varies the controller";
      }
    }
    // `control` holds the task (commands) and the state source, nothing else
    if (root["control"]) {
      for (const auto& kv : root["control"]) {
        const std::string key = kv.first.as<std::string>();
        EXPECT_TRUE(key == "commands" || key == "state_source") << file << ": control." << key;
      }
    }
  }
}

TEST(ScenarioFilesTest, EffectiveTuningIsTheDefaults) {
  const RunConfig defaults = LoadDefaultConfig("");
  const std::string mpc = io::WriteYaml(defaults.mpc);
  const std::string gains = io::WriteYaml(defaults.gains);
  const std::string gaits = io::WriteYaml(defaults.gaits);
  const std::string controller = io::WriteYaml(defaults.controller);
  const std::string fixture = io::WriteYaml(defaults.fixture);
  const std::string estimator = io::WriteYaml(defaults.estimator);
  for (const fs::path& file : ScenarioFiles()) {
    const RunConfig config = LoadRunConfig(file.string(), LoadOptions{});
    // the scenario's one run, or each trial of its set
    std::vector<RunConfig> runs = {config};
    if (HasTrials(config.scenario)) {
      for (const Trial& t : ExpandTrials(config, file.string())) runs.push_back(t.config);
    }
    for (const RunConfig& c : runs) {
      EXPECT_EQ(io::WriteYaml(c.mpc), mpc) << file;
      EXPECT_EQ(io::WriteYaml(c.gains), gains) << file;
      EXPECT_EQ(io::WriteYaml(c.gaits), gaits) << file;
      EXPECT_EQ(io::WriteYaml(c.controller), controller) << file;
      EXPECT_EQ(io::WriteYaml(c.fixture), fixture) << file;
      EXPECT_EQ(io::WriteYaml(c.estimator), estimator) << file;
    }
  }
}

// the shipped config has no inertia override: the MPC runs on the robot's own model
TEST(ScenarioFilesTest, TheShippedMpcUsesTheModelsInertia) {
  const RunConfig defaults = LoadDefaultConfig("");
  EXPECT_TRUE(defaults.mpc.inertia_override.isZero());
  EXPECT_EQ(defaults.mpc.mass_override, 0.0);
}

}  // namespace
}  // namespace hector::scenario

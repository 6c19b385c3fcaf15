// Scenario data model (src/hector/scenario/scenario_config.h) through the io archives.
#include "hector/scenario/scenario_config.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "hector/io/config_io.h"

namespace hector::scenario {
namespace {

using ::testing::HasSubstr;

constexpr char kPushYaml[] = R"(
name: push
description: pushes at the trunk CoM in stance
robot: humanoid
terrain: {type: flat, friction: 0.8}
initial: {keyframe: stand, position: [0, 0, 0], yaw: 0.1}
duration_s: 20
control:
  state_source: ground_truth
  commands:
    - {t: 0, gait: stance}
disturbances:
  - {t: 2, duration: 0.1, force: [30, 0, 0]}
  - {t: 5, duration: 0.1, force: [-30, 0, 0]}
  - {t: 8, duration: 1.0, body: trunk, force: [0, 20, 0], torque: [0, 0, 1]}
seed: 3
log_decimation: 5
pass:
  must_not_fall: true
  max_recovery_error: 0.02
  recovery_time: 2
  max_foot_slip: 0.01
)";

constexpr char kSlatsYaml[] = R"(
name: wet_grass
duration_s: 15
terrain:
  type: random_slats
  friction: 0.4
  random_seed: 7
  random_slat_count: 20
  random_x_max: 5
  slat_heights: [0.02, 0.04]
payloads:
  - {t_pick: 0, mass: 2.5, r_o: [0.35, 0, -0.1]}
control:
  commands:
    - {t: 0, vx: 0.0, gait: walk}
    - {t: 1, vx: 0.6, ramp_s: 1}
pass:
  reach_x: 5.5
)";

TEST(ScenarioConfigTest, LoadsPushScenario) {
  ScenarioConfig s;
  io::LoadYamlString(kPushYaml, &s, "push.yaml");
  EXPECT_EQ(s.name, "push");
  EXPECT_EQ(s.terrain.friction, 0.8);
  EXPECT_EQ(s.initial.yaw, 0.1);
  EXPECT_EQ(s.duration_s, 20.0);
  EXPECT_EQ(s.control.state_source, "ground_truth");
  ASSERT_EQ(s.disturbances.size(), 3u);
  EXPECT_EQ(s.disturbances[0].body, "trunk");
  EXPECT_EQ(s.disturbances[2].force_W, Vec3(0, 20, 0));
  EXPECT_EQ(s.disturbances[2].torque_W, Vec3(0, 0, 1));
  EXPECT_EQ(s.seed, 3);
  EXPECT_TRUE(s.pass.must_not_fall);
  EXPECT_EQ(*s.pass.max_recovery_error, 0.02);
  EXPECT_FALSE(s.pass.max_com_drift.has_value());
}

TEST(ScenarioConfigTest, LoadsSlatsAndPayloads) {
  ScenarioConfig s;
  io::LoadYamlString(kSlatsYaml, &s, "wet_grass.yaml");
  EXPECT_EQ(s.terrain.type, "random_slats");
  EXPECT_EQ(s.terrain.random_slat_count, 20);
  EXPECT_EQ(s.terrain.random_x_max, 5.0);
  ASSERT_EQ(s.terrain.slat_heights.size(), 2u);
  EXPECT_EQ(s.terrain.slat_heights[1], 0.04);
  ASSERT_EQ(s.payloads.size(), 1u);
  EXPECT_EQ(s.payloads[0].mass, 2.5);
  EXPECT_EQ(s.payloads[0].t_drop, 1e6);
  ASSERT_EQ(s.control.commands.size(), 2u);
  EXPECT_EQ(s.control.commands[1].ramp_s, 1.0);
  EXPECT_EQ(s.control.state_source, "ground_truth");  // default until the estimator lands
  EXPECT_EQ(*s.pass.reach_x, 5.5);
}

TEST(ScenarioConfigTest, RoundTrip) {
  ScenarioConfig original;
  io::LoadYamlString(kSlatsYaml, &original, "wet_grass.yaml");
  ScenarioConfig loaded;
  io::LoadYamlString(io::WriteYaml(original), &loaded, "dump.yaml");
  EXPECT_EQ(io::WriteYaml(original), io::WriteYaml(loaded));
}

TEST(ScenarioConfigTest, Errors) {
  ScenarioConfig s;
  try {
    io::LoadYamlString("name: x\n", &s, "x.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "duration_s");
    EXPECT_EQ(e.reason(), "missing required key");
  }
  try {
    io::LoadYamlString("name: x\nduration_s: 1\nterrain: {type: lava}\n", &s, "x.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "terrain.type");
    EXPECT_EQ(e.line(), 3);
    EXPECT_THAT(e.reason(), HasSubstr("'flat', 'slope', 'slats', 'random_slats', 'seesaw'"));
  }
  try {
    io::LoadYamlString("name: x\nduration_s: 1\ndisturbances:\n  - {duration: 1}\n", &s, "x.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "disturbances[0].t");
  }
}

TEST(ScenarioConfigTest, OverridesForTheSuite) {
  ScenarioConfig s;
  io::LoadYamlString(kSlatsYaml, &s, "wet_grass.yaml");
  io::ApplyOverrides({"seed=11", "terrain.friction=0.7", "control.commands[1].vx=0.4",
                      "pass.max_com_drift=0.01", "robot=biped"},
                     &s);
  EXPECT_EQ(s.seed, 11);
  EXPECT_EQ(s.terrain.friction, 0.7);
  EXPECT_EQ(s.control.commands[1].vx, 0.4);
  EXPECT_EQ(*s.pass.max_com_drift, 0.01);
  EXPECT_EQ(s.robot, "biped");
  EXPECT_THROW(io::ApplyOverride("robot=quadruped", &s), ConfigError);
}

// scenarios/README.md carries the generated key table between markers. Regenerate with
//   HECTOR_UPDATE_README=1 ./io_test --gtest_filter='*Readme*'
TEST(ScenarioConfigTest, ReadmeListsEveryKey) {
  const std::string path = std::string(HECTOR_SOURCE_DIR) + "/scenarios/README.md";
  const std::string table = io::FormatKeyMarkdown(io::ListKeys(ScenarioConfig{}));
  const std::string begin = "<!-- keys:begin (generated from scenario_config.h) -->\n";
  const std::string end = "<!-- keys:end -->";
  std::ifstream in(path);
  ASSERT_TRUE(in) << path;
  std::ostringstream text;
  text << in.rdbuf();
  std::string readme = text.str();
  const std::size_t b = readme.find(begin);
  const std::size_t e = readme.find(end);
  ASSERT_NE(b, std::string::npos) << "missing marker in " << path;
  ASSERT_NE(e, std::string::npos) << "missing marker in " << path;
  const std::string current = readme.substr(b + begin.size(), e - b - begin.size());
  if (std::getenv("HECTOR_UPDATE_README") != nullptr) {
    readme.replace(b + begin.size(), e - b - begin.size(), table);
    std::ofstream(path, std::ios::trunc) << readme;
    return;
  }
  EXPECT_EQ(current, table) << "scenarios/README.md is stale; regenerate (see test comment)";
}

}  // namespace
}  // namespace hector::scenario

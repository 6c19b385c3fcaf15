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
    - {t: 0, gait: standing}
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
  EXPECT_EQ(s.robot, RobotForm::kHumanoid);
  EXPECT_EQ(s.terrain.type, sim::TerrainType::kFlat);
  EXPECT_EQ(s.initial.keyframe, InitialKeyframe::kStand);
  EXPECT_EQ(s.control.state_source, estimation::StateSourceKind::kGroundTruth);
  ASSERT_EQ(s.control.commands.size(), 1u);
  EXPECT_EQ(s.control.commands[0].gait, gait::GaitId::kStanding);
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
  EXPECT_EQ(s.terrain.type, sim::TerrainType::kRandomSlats);
  EXPECT_EQ(s.terrain.random_slat_count, 20);
  EXPECT_EQ(s.terrain.random_x_max, 5.0);
  ASSERT_EQ(s.terrain.slat_heights.size(), 2u);
  EXPECT_EQ(s.terrain.slat_heights[1], 0.04);
  ASSERT_EQ(s.payloads.size(), 1u);
  EXPECT_EQ(s.payloads[0].mass, 2.5);
  EXPECT_EQ(s.payloads[0].t_drop, 1e6);
  ASSERT_EQ(s.control.commands.size(), 2u);
  EXPECT_EQ(s.control.commands[1].ramp_s, 1.0);
  EXPECT_EQ(s.control.commands[0].gait, gait::GaitId::kWalk);
  EXPECT_FALSE(s.control.commands[1].gait.has_value());  // keeps the walk
  // the default: the controller runs on the estimate
  EXPECT_EQ(s.control.state_source, estimation::StateSourceKind::kEstimator);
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
    // an unknown gait in the command script stops at reading, before any run
    io::LoadYamlString("name: x\nduration_s: 1\ncontrol:\n  commands:\n    - {t: 0, gait: trot}\n",
                       &s, "x.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "control.commands[0].gait");
    EXPECT_EQ(e.line(), 5);
    EXPECT_EQ(e.reason(), "must be one of 'standing', 'walk', 'step_in_place', got 'trot'");
  }
  try {
    io::LoadYamlString("name: x\nduration_s: 1\ncontrol: {commands: [{t: 0, gait: stand}]}\n", &s,
                       "x.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.reason(), HasSubstr("(did you mean 'standing'?)"));
  }
  try {
    // the typo of a required key is named, not only the key it misses
    io::LoadYamlString("nmae: x\nduration_s: 1\n", &s, "x.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "nmae");
    EXPECT_EQ(e.line(), 1);
    EXPECT_EQ(e.reason(), "unknown key (did you mean 'name'?)");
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
  EXPECT_EQ(s.robot, RobotForm::kBiped);
  EXPECT_THROW(io::ApplyOverride("robot=quadruped", &s), ConfigError);
  io::ApplyOverrides({"control.commands[0].gait=step_in_place", "terrain.seesaw_side=right",
                      "terrain.seesaw_axis=roll", "initial.keyframe=crouch"},
                     &s);
  EXPECT_EQ(s.control.commands[0].gait, gait::GaitId::kStepInPlace);
  EXPECT_EQ(s.terrain.seesaw_side, sim::SeesawSide::kRight);
  EXPECT_EQ(s.terrain.seesaw_axis, sim::SeesawAxis::kRoll);
  EXPECT_EQ(s.initial.keyframe, InitialKeyframe::kCrouch);
  EXPECT_THROW(io::ApplyOverride("control.commands[0].gait=gallop", &s), ConfigError);
  EXPECT_EQ(s.control.commands[0].gait, gait::GaitId::kStepInPlace);
}

// The text of scenarios/README.md.
std::string ReadReadme() {
  const std::string path = std::string(HECTOR_SOURCE_DIR) + "/scenarios/README.md";
  std::ifstream in(path);
  EXPECT_TRUE(in) << path;
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The README's example is a scenario that reads as written: every key exists, every value is
// valid (the CLI test also runs it).
TEST(ScenarioConfigTest, ReadmeExampleReads) {
  const std::string readme = ReadReadme();
  const std::size_t section = readme.find("## Example");
  ASSERT_NE(section, std::string::npos);
  const std::string fence = "```yaml\n";
  const std::size_t begin = readme.find(fence, section);
  ASSERT_NE(begin, std::string::npos);
  const std::size_t end = readme.find("```", begin + fence.size());
  ASSERT_NE(end, std::string::npos);
  const std::string example = readme.substr(begin + fence.size(), end - begin - fence.size());
  ScenarioConfig s;
  io::LoadYamlString(example, &s, "scenarios/README.md example");
  EXPECT_FALSE(s.name.empty());
  EXPECT_FALSE(s.control.commands.empty());
}

// scenarios/README.md carries the generated key table between markers. Regenerate with
//   HECTOR_UPDATE_README=1 ./io_test --gtest_filter='*Readme*'
TEST(ScenarioConfigTest, ReadmeListsEveryKey) {
  const std::string path = std::string(HECTOR_SOURCE_DIR) + "/scenarios/README.md";
  const std::string table = io::FormatKeyMarkdown(io::ListKeys(ScenarioConfig{}));
  const std::string begin = "<!-- keys:begin (generated from scenario_config.h) -->\n";
  const std::string end = "<!-- keys:end -->";
  std::string readme = ReadReadme();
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

#include "hector/sweep/sweep_config.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "hector/common/error.h"
#include "hector/scenario/runner.h"
#include "hector/scenario/trials.h"
#include "sweep/test_util.h"

namespace hector::sweep {
namespace {

using ::testing::HasSubstr;

std::string PushSweep(const std::string& base, const std::string& extra = "") {
  return "name: t\nbase: " + base +
         "\ntrials: 50\nseed: 3\nset: [duration_s=4.5]\n"
         "push:\n  direction_deg: {uniform: [0, 360]}\n  impulse: {choice: [3, 4]}\n"
         "  duration: 0.1\n  start: {uniform: [2.0, 2.4]}\n"
         "draws:\n  - {key: sim.seed, integer: [1, 5]}\n"
         "  - {key: sim.model_error.trunk_mass_scale, uniform: [0.9, 1.1]}\n"
         "bins:\n  - {value: push.direction_deg, edges: [0, 180, 360]}\n" +
         extra;
}

// the message of the ConfigError that loading `text` throws
std::string LoadError(const test::TempDir& dir, const std::string& text) {
  const std::string file = dir.Write("bad.yaml", text);
  try {
    LoadSweepFile(file);
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), file);
    return e.what();
  }
  ADD_FAILURE() << "no ConfigError for:\n" << text;
  return "";
}

const DrawnValue& Value(const TrialDraw& d, const std::string& name) {
  for (const DrawnValue& v : d.values) {
    if (v.name == name) return v;
  }
  ADD_FAILURE() << "no value " << name;
  return d.values.front();
}

TEST(SweepConfigTest, LoadsAPushSweepAndResolvesTheBaseAgainstTheFile) {
  test::TempDir dir("sweep_config_load");
  const SweepConfig c = LoadSweepFile(dir.Write("s.yaml", PushSweep(test::ScenarioPath("push.yaml"))));
  EXPECT_EQ(c.name, "t");
  EXPECT_EQ(c.trials, 50);
  EXPECT_EQ(c.seed, 3u);
  EXPECT_TRUE(c.push.enabled);
  ASSERT_EQ(c.draws.size(), 2u);
  EXPECT_EQ(c.draws[0].distribution.kind, Distribution::Kind::kInteger);
  ASSERT_EQ(c.bins.size(), 1u);
  EXPECT_EQ(c.bins[0].edges, (std::vector<double>{0, 180, 360}));
  // relative base: next to the sweep file
  std::filesystem::create_directories(dir.path() / "sub");
  std::filesystem::copy_file(test::ScenarioPath("push.yaml"), dir.path() / "push.yaml");
  const SweepConfig rel = LoadSweepFile(dir.Write("sub/r.yaml", PushSweep("../push.yaml")));
  EXPECT_EQ(rel.base, (dir.path() / "push.yaml").string());
}

TEST(SweepConfigTest, TrialDrawsDependOnlyOnSeedAndTrial) {
  test::TempDir dir("sweep_config_draws");
  const SweepConfig c = LoadSweepFile(dir.Write("s.yaml", PushSweep(test::ScenarioPath("push.yaml"))));
  const TrialDraw a = DrawTrial(c, 17);
  // drawing other trials in between changes nothing
  for (int k = 0; k < 17; ++k) DrawTrial(c, k);
  const TrialDraw b = DrawTrial(c, 17);
  EXPECT_EQ(a.overrides, b.overrides);
  EXPECT_NE(DrawTrial(c, 16).overrides, a.overrides);
  SweepConfig other_seed = c;
  other_seed.seed = 4;
  EXPECT_NE(DrawTrial(other_seed, 17).overrides, a.overrides);
}

TEST(SweepConfigTest, DrawsStayInTheirDistributionsAndMakeThePush) {
  test::TempDir dir("sweep_config_ranges");
  const SweepConfig c = LoadSweepFile(dir.Write("s.yaml", PushSweep(test::ScenarioPath("push.yaml"))));
  std::set<std::string> seeds;
  std::set<std::string> impulses;
  for (int k = 0; k < c.trials; ++k) {
    const TrialDraw d = DrawTrial(c, k);
    const double dir_deg = *Value(d, "push.direction_deg").number;
    const double impulse = *Value(d, "push.impulse").number;
    const double start = *Value(d, "push.start").number;
    EXPECT_GE(dir_deg, 0.0);
    EXPECT_LT(dir_deg, 360.0);
    EXPECT_TRUE(impulse == 3.0 || impulse == 4.0);
    EXPECT_GE(start, 2.0);
    EXPECT_LT(start, 2.4);
    impulses.insert(Value(d, "push.impulse").text);
    seeds.insert(Value(d, "sim.seed").text);
    const double mass = *Value(d, "sim.model_error.trunk_mass_scale").number;
    EXPECT_GE(mass, 0.9);
    EXPECT_LT(mass, 1.1);
    // the overrides load, and the push is impulse / duration in the drawn direction
    scenario::LoadOptions load;
    load.overrides = d.overrides;
    const scenario::RunConfig run = scenario::LoadRunConfig(c.base, load);
    ASSERT_EQ(run.scenario.disturbances.size(), 1u);
    const sim::Disturbance& push = run.scenario.disturbances[0];
    EXPECT_DOUBLE_EQ(push.t, start);
    EXPECT_DOUBLE_EQ(push.duration, 0.1);
    EXPECT_NEAR(push.force_W.norm() * push.duration, impulse, 1e-9);
    EXPECT_NEAR(std::atan2(push.force_W.y(), push.force_W.x()),
                std::remainder(dir_deg * M_PI / 180.0, 2 * M_PI), 1e-9);
    EXPECT_DOUBLE_EQ(run.scenario.duration_s, 4.5);
    EXPECT_DOUBLE_EQ(run.sim.model_error.trunk_mass_scale, mass);
  }
  // integer draws cover both ends of [1, 5]; choices both values
  EXPECT_EQ(seeds, (std::set<std::string>{"1", "2", "3", "4", "5"}));
  EXPECT_EQ(impulses.size(), 2u);
}

TEST(SweepConfigTest, PhasePushesFollowTheBaseGaitFromTheConfig) {
  test::TempDir dir("sweep_config_phase");
  const std::string text = "name: w\nbase: " + test::ScenarioPath("walk.yaml") +
                           "\ntrials: 20\npush:\n  direction_deg: 0\n  impulse: 3\n"
                           "  phase: {uniform: [0, 1]}\n  phase_after_s: 2.0\n";
  const SweepConfig c = LoadSweepFile(dir.Write("w.yaml", text));
  // walk.yaml requests the walk at its command entry; the period is config/gaits.yaml's
  const scenario::RunConfig defaults = scenario::LoadDefaultConfig("");
  const scenario::RunConfig walk = scenario::LoadRunConfig(c.base, {});
  double request = -1.0;
  for (const scenario::CommandEntry& e : walk.scenario.control.commands) {
    if (e.gait && request < 0) request = e.t;
  }
  EXPECT_DOUBLE_EQ(c.gait.start_s, request + defaults.gaits.start_delay);
  EXPECT_DOUBLE_EQ(c.gait.period_s, defaults.gaits.walk.period);
  for (int k = 0; k < c.trials; ++k) {
    const TrialDraw d = DrawTrial(c, k);
    const double phase = *Value(d, "push.phase").number;
    scenario::LoadOptions load;
    load.overrides = d.overrides;
    const double t = scenario::LoadRunConfig(c.base, load).scenario.disturbances.at(0).t;
    // at least phase_after_s after the first liftoff, less than one period later, in phase
    EXPECT_GE(t, c.gait.start_s + 2.0 - 1e-9);
    EXPECT_LT(t, c.gait.start_s + 2.0 + c.gait.period_s);
    const double cycles = (t - c.gait.start_s) / c.gait.period_s;
    EXPECT_NEAR(cycles - std::floor(cycles + 1e-9), phase, 1e-9);
  }
}

TEST(SweepConfigTest, ATrialSetOfTheBaseIsReplacedByTheDraws) {
  // random_slats.yaml runs one trial per layout seed; a sweep draws the seed instead
  test::TempDir dir("sweep_config_terrain");
  const SweepConfig c = LoadSweepFile(dir.Write(
      "t.yaml", "name: t\nbase: " + test::ScenarioPath("random_slats.yaml") +
                    "\ntrials: 5\ndraws:\n  - {key: terrain.random_seed, integer: [0, 1000]}\n"));
  for (int k = 0; k < c.trials; ++k) {
    const TrialDraw d = DrawTrial(c, k);
    scenario::LoadOptions load;
    load.overrides = d.overrides;
    const scenario::RunConfig run = scenario::LoadRunConfig(c.base, load);
    EXPECT_FALSE(scenario::HasTrials(run.scenario));
    EXPECT_EQ(std::to_string(run.scenario.terrain.random_seed), d.values.at(0).text);
  }
}

TEST(SweepConfigTest, PhaseTimeArithmetic) {
  GaitTiming g{1.5, 0.4};
  EXPECT_NEAR(g.PhaseTime(0.25, 2.0), 1.5 + 5.25 * 0.4, 1e-12);
  EXPECT_NEAR(g.PhaseTime(0.0, 2.0), 3.5, 1e-12);
  EXPECT_NEAR(g.PhaseTime(0.5, 0.0), 1.7, 1e-12);
}

TEST(SweepConfigTest, BadSweepFilesNameTheKeyAndReason) {
  test::TempDir dir("sweep_config_bad");
  const std::string push = test::ScenarioPath("push.yaml");
  const std::string base = "name: t\nbase: " + push + "\ntrials: 4\n";
  EXPECT_THAT(LoadError(dir, base + "trails: 3\n"), HasSubstr("did you mean 'trials'"));
  EXPECT_THAT(LoadError(dir, "name: t\nbase: " + push + "\n"), HasSubstr("'trials': missing"));
  EXPECT_THAT(LoadError(dir, "name: t\nbase: nowhere.yaml\ntrials: 4\n"),
              HasSubstr("not found"));
  EXPECT_THAT(LoadError(dir, base + "draws:\n  - {key: mpc.horizon, choice: [10, 20]}\n"),
              HasSubstr("controller tuning"));
  EXPECT_THAT(LoadError(dir, base + "set: [gains.swing_kp=3]\n"), HasSubstr("controller tuning"));
  EXPECT_THAT(LoadError(dir, base + "draws:\n  - {key: sim.seed, uniform: [5, 5]}\n"),
              HasSubstr("lo < hi"));
  EXPECT_THAT(LoadError(dir, base + "draws:\n  - {key: sim.seed, uniform: [1, 2], choice: [1]}\n"),
              HasSubstr("exactly one"));
  EXPECT_THAT(LoadError(dir, base + "draws:\n  - {key: sim.bogus, choice: [1]}\n"),
              HasSubstr("rejects"));
  EXPECT_THAT(LoadError(dir, base + "push:\n  direction_deg: 0\n  impulse: 3\n  start: 2\n"
                                    "bins:\n  - {value: push.directon_deg}\n"),
              HasSubstr("did you mean 'push.direction_deg'"));
  EXPECT_THAT(LoadError(dir, base + "push:\n  direction_deg: 0\n  impulse: 3\n  force: 30\n"
                                    "  start: 2\n"),
              HasSubstr("exactly one of impulse"));
  // push.yaml never walks: a gait phase has no time
  EXPECT_THAT(LoadError(dir, base + "push:\n  direction_deg: 0\n  impulse: 3\n  phase: 0.5\n"),
              HasSubstr("never starts a walking gait"));
  EXPECT_THAT(LoadError(dir, base + "bins:\n  - {value: sim.seed}\n"),
              HasSubstr("not a drawn value"));
  EXPECT_THAT(LoadError(dir, base + "draws:\n  - {key: sim.seed, integer: [1, 2]}\n"
                                    "bins:\n  - {value: sim.seed, edges: [3, 1]}\n"),
              HasSubstr("increasing"));
}

}  // namespace
}  // namespace hector::sweep

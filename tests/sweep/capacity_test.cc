#include "hector/sweep/capacity.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "hector/common/error.h"
#include "hector/scenario/runner.h"
#include "hector/sweep/sweep_config.h"
#include "sweep/test_util.h"

namespace hector::sweep {
namespace {

using ::testing::HasSubstr;

// bisection against a known survival threshold: survives an impulse below `capacity`
CapacityPoint Bisect(const CapacityConfig& c, double capacity, int* probes) {
  CapacityPoint p;
  p.failed = c.impulse_max;
  *probes = 0;
  while (const std::optional<double> impulse = NextProbe(c, p)) {
    RecordProbe(*impulse, *impulse < capacity, c, &p);
    ++*probes;
    EXPECT_LT(*probes, 100);
    if (*probes >= 100) break;
  }
  return p;
}

TEST(CapacityTest, BisectionBracketsTheThresholdWithinTheTolerance) {
  CapacityConfig c;
  c.impulse_max = 20.0;
  c.tolerance = 0.25;
  for (double capacity : {0.1, 3.3, 7.77, 12.0, 19.9}) {
    int probes = 0;
    const CapacityPoint p = Bisect(c, capacity, &probes);
    EXPECT_LE(p.survived, capacity);
    EXPECT_GE(p.failed, capacity);
    EXPECT_LE(p.failed - p.survived, c.tolerance);
    EXPECT_FALSE(p.censored);
    EXPECT_EQ(p.runs, probes);
    // impulse_max, then halving 20 down to <= 0.25: 1 + 7 probes
    EXPECT_EQ(probes, 8);
  }
  // stronger than the bracket: one probe, reported as censored at impulse_max
  int probes = 0;
  const CapacityPoint strong = Bisect(c, 50.0, &probes);
  EXPECT_TRUE(strong.censored);
  EXPECT_EQ(probes, 1);
  EXPECT_EQ(strong.capacity(), 20.0);
}

TEST(CapacityTest, LoadsStandingAndWalkingFilesAndMakesTheProbes) {
  test::TempDir dir("capacity_load");
  const CapacityConfig standing = LoadCapacityFile(dir.Write(
      "s.yaml", "name: s\nbase: " + test::ScenarioPath("push.yaml") +
                    "\nset: [duration_s=4.5]\nstart: 2.0\nimpulse_max: 12\ntolerance: 0.5\n"
                    "marks: [3, 4]\n"));
  EXPECT_EQ(standing.direction_step_deg, 15.0);
  EXPECT_EQ(standing.marks, (std::vector<double>{3, 4}));
  scenario::LoadOptions load;
  load.overrides = ProbeOverrides(standing, 90.0, 5.0, std::nullopt);
  const scenario::RunConfig run = scenario::LoadRunConfig(standing.base, load);
  ASSERT_EQ(run.scenario.disturbances.size(), 1u);
  const sim::Disturbance& d = run.scenario.disturbances[0];
  EXPECT_DOUBLE_EQ(d.t, 2.0);
  EXPECT_DOUBLE_EQ(d.duration, 0.1);
  EXPECT_NEAR(d.force_W.x(), 0.0, 1e-9);
  EXPECT_NEAR(d.force_W.y(), 50.0, 1e-9);  // 5 N s over 0.1 s, towards +y
  EXPECT_DOUBLE_EQ(run.scenario.duration_s, 4.5);

  const CapacityConfig walking = LoadCapacityFile(dir.Write(
      "w.yaml", "name: w\nbase: " + test::ScenarioPath("walk.yaml") +
                    "\nset: [\"control.commands[1].vx=0.5\"]\nphases: [0, 0.25, 0.5, 0.75]\n"
                    "phase_after_s: 2.5\n"));
  const scenario::RunConfig defaults = scenario::LoadDefaultConfig("");
  EXPECT_DOUBLE_EQ(walking.gait.period_s, defaults.gaits.walk.period);
  for (double phase : walking.phases) {
    load.overrides = ProbeOverrides(walking, 180.0, 3.0, phase);
    const scenario::RunConfig w = scenario::LoadRunConfig(walking.base, load);
    EXPECT_DOUBLE_EQ(w.scenario.disturbances.at(0).t, walking.gait.PhaseTime(phase, 2.5));
    EXPECT_NEAR(w.scenario.disturbances.at(0).force_W.x(), -30.0, 1e-9);
  }
  const std::string script = CapacityPlotScript(standing, {{"standing", std::nullopt, {}}});
  EXPECT_THAT(script, HasSubstr("set polar"));
  EXPECT_THAT(script, HasSubstr("title 'SPEC 3 N s'"));
  EXPECT_THAT(script, HasSubstr("title 'SPEC 4 N s'"));
  EXPECT_THAT(script, HasSubstr("'capacity.dat' index 0"));
}

TEST(SweepFilesTest, EverySweepAndCapacityFileOfTheRepositoryLoads) {
  // sweeps/: capacity_*.yaml are capacity files, the others sweep files
  const std::filesystem::path dir = std::filesystem::path(HECTOR_SOURCE_DIR) / "sweeps";
  int sweeps = 0;
  int capacities = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    const std::string file = entry.path().string();
    if (entry.path().filename().string().rfind("capacity_", 0) == 0) {
      const CapacityConfig c = LoadCapacityFile(file);
      EXPECT_EQ(c.direction_step_deg, 15.0) << file;
      EXPECT_EQ(c.duration, 0.1) << file;
      EXPECT_EQ(c.marks, (std::vector<double>{3, 4})) << file;
      ++capacities;
    } else {
      const SweepConfig c = LoadSweepFile(file);
      EXPECT_GT(c.trials, 0) << file;
      ++sweeps;
    }
  }
  EXPECT_GE(sweeps, 5);
  EXPECT_GE(capacities, 2);
}

TEST(CapacityTest, BadCapacityFilesNameTheKey) {
  test::TempDir dir("capacity_bad");
  const std::string base = "name: c\nbase: " + test::ScenarioPath("push.yaml") + "\n";
  auto error = [&](const std::string& text) -> std::string {
    try {
      LoadCapacityFile(dir.Write("bad.yaml", text));
    } catch (const ConfigError& e) {
      return e.what();
    }
    ADD_FAILURE() << text;
    return "";
  };
  EXPECT_THAT(error(base + "start: 2\ntolerence: 1\n"), HasSubstr("did you mean 'tolerance'"));
  EXPECT_THAT(error(base), HasSubstr("exactly one of start"));
  EXPECT_THAT(error(base + "phases: [0.5]\n"), HasSubstr("never starts a walking gait"));
  EXPECT_THAT(error(base + "phases: [1.5]\n"), HasSubstr("phases[0]"));
  EXPECT_THAT(error(base + "start: 2\nset: [mpc.horizon=5]\n"), HasSubstr("controller tuning"));
  EXPECT_THAT(error(base + "start: 2\nset: [sim.nope=1]\n"), HasSubstr("rejects"));
}

}  // namespace
}  // namespace hector::sweep

#include "hector/sweep/capacity.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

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

// one standing curve of four directions with the given capacities
std::vector<CapacityCurve> FourDirections(const std::vector<double>& capacity) {
  CapacityCurve c;
  c.label = "standing";
  for (std::size_t i = 0; i < capacity.size(); ++i) {
    CapacityPoint p;
    p.direction_deg = 90.0 * static_cast<double>(i);
    p.survived = capacity[i];
    p.failed = capacity[i] + 0.375;
    p.censored = capacity[i] >= 24.0;
    p.runs = 6;
    c.points.push_back(p);
  }
  return {c};
}

TEST(CapacityTest, OverlayReadsTheFoldersBackAndPlotsEveryCurve) {
  test::TempDir dir("capacity_overlay");
  CapacityConfig c;
  c.name = "cap";
  c.base = "push.yaml";
  c.start = 2.0;
  c.duration = 0.1;
  c.impulse_max = 24.0;
  c.tolerance = 0.5;
  c.marks = {3.0, 4.0};
  const std::filesystem::path step = dir.path() / "step", stance = dir.path() / "stance";
  std::filesystem::create_directories(step);
  std::filesystem::create_directories(stance);
  WriteCapacityJson(c, FourDirections({16.5, 24.0, 12.0, 11.25}), (step / "capacity.json").string());
  c.ablations = {"controller.step_recovery.enabled=false"};
  WriteCapacityJson(c, FourDirections({6.375, 6.0, 3.375, 6.375}),
                    (stance / "capacity.json").string());
  // read back as written
  const CapacityRecord r = ReadCapacityJson(stance.string());
  EXPECT_EQ(r.config.name, "cap");
  EXPECT_DOUBLE_EQ(r.config.duration, 0.1);
  ASSERT_EQ(r.config.ablations.size(), 1u);
  ASSERT_EQ(r.curves.size(), 1u);
  ASSERT_EQ(r.curves[0].points.size(), 4u);
  EXPECT_DOUBLE_EQ(r.curves[0].points[2].direction_deg, 180.0);
  EXPECT_DOUBLE_EQ(r.curves[0].points[2].capacity(), 3.375);
  EXPECT_DOUBLE_EQ(r.curves[0].points[2].failed, 3.75);
  EXPECT_TRUE(ReadCapacityJson(step.string()).curves[0].points[1].censored);

  const std::filesystem::path out = dir.path() / "overlay";
  const CapacityResult o =
      PlotCapacityOverlay({step.string(), stance.string()}, {}, out.string());
  ASSERT_EQ(o.curves.size(), 2u);
  EXPECT_EQ(o.curves[0].label, "as configured");
  EXPECT_EQ(o.curves[1].label, "controller.step_recovery.enabled=false");
  EXPECT_DOUBLE_EQ(o.curves[1].points[0].capacity(), 6.375);
  std::ifstream gp(out / "capacity_overlay.gp");
  const std::string script((std::istreambuf_iterator<char>(gp)), std::istreambuf_iterator<char>());
  EXPECT_THAT(script, HasSubstr("'capacity_overlay.dat' index 0"));
  EXPECT_THAT(script, HasSubstr("'capacity_overlay.dat' index 1"));
  EXPECT_THAT(script, HasSubstr("set output 'capacity_overlay.png'"));
  std::ifstream dat(out / "capacity_overlay.dat");
  const std::string data((std::istreambuf_iterator<char>(dat)), std::istreambuf_iterator<char>());
  EXPECT_THAT(data, HasSubstr("180 12 12.375\n"));
  EXPECT_THAT(data, HasSubstr("180 3.375 3.75\n"));
  EXPECT_THAT(data, HasSubstr("360 6.375 6.75\n"));  // closed
  // setup.sh installs gnuplot: the plot is drawn
  EXPECT_TRUE(std::filesystem::is_regular_file(out / "capacity_overlay.png")) << o.plot_error;
  // labels given
  EXPECT_EQ(PlotCapacityOverlay({step.string(), stance.string()}, {"stepping", "stance"},
                                out.string())
                .curves[1]
                .label,
            "stance");
  // bad input
  auto error = [&](const std::vector<std::string>& dirs, const std::vector<std::string>& labels) {
    try {
      PlotCapacityOverlay(dirs, labels, out.string());
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    ADD_FAILURE();
    return std::string();
  };
  EXPECT_THAT(error({step.string()}, {}), HasSubstr("at least two"));
  EXPECT_THAT(error({step.string(), stance.string()}, {"a"}), HasSubstr("one label per folder"));
  EXPECT_THAT(error({step.string(), (dir.path() / "none").string()}, {}), HasSubstr("missing"));
  const std::filesystem::path few = dir.path() / "few";
  std::filesystem::create_directories(few);
  WriteCapacityJson(c, FourDirections({1.0, 2.0}), (few / "capacity.json").string());
  EXPECT_THAT(error({step.string(), few.string()}, {}), HasSubstr("other directions"));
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

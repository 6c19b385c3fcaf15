// Trial sets (scenario/trials.h): one scenario run once per value of one key. The expansion
// and its checks need no simulation; the runs are short PD-baseline stands in MuJoCo.
#include "hector/scenario/trials.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "hector/common/error.h"
#include "hector/io/config_io.h"
#include "scenario/scenario_test_util.h"

namespace hector::scenario {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using test::FreshDir;
using test::ReadFile;
using test::WriteStandScenario;

int CountCsvRows(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line;
  int rows = -1;  // the header
  while (std::getline(in, line)) ++rows;
  return rows;
}

// The ConfigError LoadRunConfig throws for a stand scenario with `extra` appended.
ConfigError LoadError(const std::string& test_name, const std::string& extra,
                      std::string* file) {
  const fs::path dir = FreshDir("trials_" + test_name);
  *file = WriteStandScenario(dir, "s.yaml", test_name, 0.2, extra);
  try {
    LoadRunConfig(*file, LoadOptions{});
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "no ConfigError for:\n" << extra;
  return ConfigError("no error");
}

TEST(TrialsTest, EachTrialIsTheScenarioWithOneKeySet) {
  const fs::path dir = FreshDir("trials_expand");
  const std::string file = WriteStandScenario(
      dir, "s.yaml", "expand", 0.2, "trials:\n  key: sim.seed\n  values: [7, 8, 9]\n");
  const RunConfig base = LoadRunConfig(file, LoadOptions{});
  ASSERT_TRUE(HasTrials(base.scenario));
  const std::vector<Trial> trials = ExpandTrials(base, file);
  ASSERT_EQ(trials.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    const Trial& t = trials[i];
    EXPECT_EQ(t.value, std::to_string(7 + i));
    EXPECT_EQ(t.dir_name, "trial_" + std::to_string(7 + i));
    EXPECT_EQ(t.config.sim.seed, 7 + i);
    EXPECT_FALSE(HasTrials(t.config.scenario)) << "a trial is one run";
    // everything else is the base scenario
    RunConfig same = t.config;
    same.sim.seed = base.sim.seed;
    same.scenario.trials = base.scenario.trials;
    EXPECT_EQ(io::WriteYaml(same), io::WriteYaml(base));
  }
  EXPECT_FALSE(HasTrials(LoadRunConfig(WriteStandScenario(dir, "one.yaml", "one", 0.2),
                                       LoadOptions{})
                             .scenario));
}

TEST(TrialsTest, ListElementsAndStringValuesAreKeys) {
  const fs::path dir = FreshDir("trials_elements");
  const std::string file = WriteStandScenario(
      dir, "s.yaml", "elements", 0.2,
      "terrain:\n  slat_heights: [0.02, 0.04]\ntrials:\n  key: terrain.slat_heights[1]\n"
      "  values: [0.05, 0.06]\n");
  const std::vector<Trial> trials = ExpandTrials(LoadRunConfig(file, LoadOptions{}), file);
  ASSERT_EQ(trials.size(), 2u);
  EXPECT_EQ(trials[1].config.scenario.terrain.slat_heights,
            (std::vector<double>{0.02, 0.06}));
  const std::string names = WriteStandScenario(
      dir, "n.yaml", "names", 0.2, "trials: {key: terrain.type, values: [flat, seesaw]}\n");
  const std::vector<Trial> kinds = ExpandTrials(LoadRunConfig(names, LoadOptions{}), names);
  EXPECT_EQ(kinds[1].config.scenario.terrain.type, sim::TerrainType::kSeesaw);
  EXPECT_EQ(kinds[1].dir_name, "trial_seesaw");
}

TEST(TrialsTest, BadTrialBlocksAreConfigErrorsNamingFileAndKey) {
  struct Case {
    const char* name;
    const char* yaml;
    const char* key;
    const char* reason;
  };
  const Case cases[] = {
      {"empty", "trials: {key: sim.seed, values: []}\n", "trials.values", "empty"},
      {"no_key", "trials: {values: [1, 2]}\n", "trials.key", "missing"},
      {"unknown", "trials: {key: terrain.random_sed, values: [1]}\n", "trials.key",
       "unknown key 'terrain.random_sed' (did you mean 'terrain.random_seed'?)"},
      {"mapping", "trials: {key: terrain, values: [1]}\n", "trials.key", "is a mapping"},
      {"list", "trials: {key: terrain.slat_heights, values: [0.1]}\n", "trials.key",
       "one element of it: terrain.slat_heights[0]"},
      {"itself", "trials: {key: trials.min_pass_fraction, values: [0.5]}\n", "trials.key",
       "cannot change the trial set"},
      {"bad_value", "trials: {key: sim.seed, values: [1, abc]}\n", "trials.values[1]",
       "'abc' for sim.seed: expected an integer"},
      {"range", "trials: {key: duration_s, values: [1, -2]}\n", "trials.values[1]",
       "'-2' for duration_s: must be in"},
      {"repeat", "trials: {key: description, values: [a b, a_b]}\n", "trials.values[1]",
       "repeats trials.values[0]"},
  };
  for (const Case& c : cases) {
    std::string file;
    const ConfigError e = LoadError(c.name, c.yaml, &file);
    EXPECT_EQ(e.file(), file) << c.name;
    EXPECT_EQ(e.key(), c.key) << c.name << ": " << e.what();
    EXPECT_THAT(e.reason(), HasSubstr(c.reason)) << c.name;
  }
  // the fraction's range is the reader's: file, line and key
  std::string file;
  const ConfigError e = LoadError(
      "fraction", "trials:\n  key: sim.seed\n  values: [1]\n  min_pass_fraction: 1.5\n", &file);
  EXPECT_EQ(e.file(), file);
  EXPECT_EQ(e.line(), 9);  // the stand's 5 lines, then the block
  EXPECT_EQ(e.key(), "trials.min_pass_fraction");
  EXPECT_THAT(e.reason(), HasSubstr("[0, 1]"));
}

// one controller for every scenario (issue #12): a trial never varies the tuning
TEST(TrialsTest, AKeyOfTheControllersTuningIsAnError) {
  for (const char* key :
       {"mpc.horizon", "gains.swing.kp", "gaits.walk.period", "controller.mpc_rate_hz",
        "estimator.accel_noise", "fixture.kp"}) {
    std::string file;
    const ConfigError e = LoadError(
        "tuning", std::string("trials: {key: ") + key + ", values: [1, 2]}\n", &file);
    EXPECT_EQ(e.key(), "trials.key") << key;
    EXPECT_THAT(e.reason(), HasSubstr("the controller's tuning")) << key << ": " << e.what();
  }
}

TEST(TrialsTest, OverridesOfTheTrialsBlockAreChecked) {
  const fs::path dir = FreshDir("trials_set");
  const std::string file = WriteStandScenario(
      dir, "s.yaml", "set", 0.2, "trials: {key: sim.seed, values: [1, 2, 3]}\n");
  LoadOptions one;
  one.overrides = {"trials.values=[3]"};
  const RunConfig config = LoadRunConfig(file, one);
  ASSERT_EQ(config.scenario.trials.values, (std::vector<std::string>{"3"}));
  LoadOptions none;
  none.overrides = {"trials.values=[]"};
  EXPECT_THROW(LoadRunConfig(file, none), ConfigError);
  LoadOptions fraction;
  fraction.overrides = {"trials.min_pass_fraction=-0.1"};
  EXPECT_THROW(LoadRunConfig(file, fraction), ConfigError);
}

// Three stands of 0.2, 0.4 and 0.6 s that must stay balanced for 0.3 s: the 0.2 s trial fails
// for a real reason (the run is shorter than the criterion asks), the others pass.
RunConfig DurationTrials(const fs::path& dir, const std::string& fraction) {
  const std::string file = WriteStandScenario(
      dir, "s.yaml", "durations", 0.5,
      "log_decimation: 50\npass:\n  min_duration: 0.3\ntrials:\n  key: duration_s\n"
      "  values: [0.2, 0.4, 0.6]\n  min_pass_fraction: " +
          fraction + "\n");
  return LoadRunConfig(file, LoadOptions{});
}

RunOptions NoPlots(const fs::path& out) {
  RunOptions o;
  o.out_dir = out.string();
  o.plots = false;
  return o;
}

TEST(TrialsTest, RunsEveryTrialIntoItsFolderAndCountsThePasses) {
  const fs::path dir = FreshDir("trials_run");
  const fs::path out = dir / "out";
  std::vector<std::string> reported;
  const RunConfig config = DurationTrials(dir, "1.0");
  const TrialSetResult set = RunTrials(config, NoPlots(out), "s.yaml", [&](const TrialResult& t) {
    reported.push_back(t.value);
  });
  EXPECT_EQ(reported, (std::vector<std::string>{"0.2", "0.4", "0.6"}));
  ASSERT_EQ(set.trials.size(), 3u);
  EXPECT_EQ(set.key, "duration_s");
  EXPECT_EQ(set.num_trials, 3);
  EXPECT_EQ(set.num_passed, 2);
  EXPECT_NEAR(set.pass_fraction, 2.0 / 3.0, 1e-12);
  EXPECT_FALSE(set.passed) << "2 of 3 is short of min_pass_fraction 1";
  EXPECT_EQ(set.exit_code(), 1);
  EXPECT_EQ(set.failed_values(), (std::vector<std::string>{"0.2"}));
  EXPECT_NEAR(set.simulated_s, 1.2, 0.01);
  // the failing trial fails on its criterion, not on a fall or an error
  const TrialResult& short_run = set.trials[0];
  EXPECT_FALSE(short_run.passed);
  EXPECT_FALSE(short_run.result.metrics.fell);
  EXPECT_FALSE(short_run.result.error);
  ASSERT_EQ(short_run.result.verdict.criteria.size(), 2u);
  EXPECT_EQ(short_run.result.verdict.criteria[1].name, "min_duration");
  EXPECT_NEAR(short_run.result.verdict.criteria[1].value, 0.2, 1e-6);
  EXPECT_FALSE(short_run.result.verdict.criteria[1].passed);
  // each trial ran its own value into its own folder: log rows in proportion to its duration
  const double row_s = config.sim.control_period * config.scenario.log_decimation;
  for (const TrialResult& t : set.trials) {
    EXPECT_EQ(t.out_dir, (out / ("trial_" + t.value)).string());
    EXPECT_NEAR(CountCsvRows(fs::path(t.out_dir) / "log.csv"), std::stod(t.value) / row_s, 1.5)
        << t.value;
    EXPECT_TRUE(fs::exists(fs::path(t.out_dir) / "metrics.json"));
    // a trial's config.yaml runs that trial alone
    const RunConfig again = LoadRunConfig((fs::path(t.out_dir) / "config.yaml").string(), {});
    EXPECT_FALSE(HasTrials(again.scenario));
    EXPECT_DOUBLE_EQ(again.scenario.duration_s, std::stod(t.value));
  }
  // the set's metrics.json: the fraction and each trial's verdict and criteria
  ASSERT_EQ(set.metrics_path, (out / "metrics.json").string());
  const std::string json = ReadFile(set.metrics_path);
  EXPECT_THAT(json, HasSubstr("\"scenario\": \"durations\""));
  EXPECT_THAT(json, HasSubstr("\"passed\": false"));
  EXPECT_THAT(json, HasSubstr("\"num_trials\": 3"));
  EXPECT_THAT(json, HasSubstr("\"num_passed\": 2"));
  EXPECT_THAT(json, HasSubstr("\"pass_fraction\": 0.6666666666666666"));
  EXPECT_THAT(json, HasSubstr("\"failed_values\": [\"0.2\"]"));
  EXPECT_THAT(json, HasSubstr("\"value\": \"0.4\""));
  EXPECT_THAT(json, HasSubstr("\"name\": \"min_duration\""));
  EXPECT_THAT(json, HasSubstr("\"fall_reason\": \"\""));
  // the set's config.yaml is the whole set again
  const RunConfig whole = LoadRunConfig((out / "config.yaml").string(), {});
  EXPECT_EQ(whole.scenario.trials.values.size(), 3u);
  EXPECT_EQ(TrialSummary(set), "2/3 trials passed (duration_s, need 100 %), failed: 0.2");
}

TEST(TrialsTest, TheSetPassesWhenTheFractionIsMet) {
  const fs::path dir = FreshDir("trials_fraction");
  const TrialSetResult set = RunTrials(DurationTrials(dir, "0.66"), NoPlots(dir / "out"), "");
  EXPECT_EQ(set.num_passed, 2);
  EXPECT_TRUE(set.passed) << TrialSummary(set);
  EXPECT_EQ(set.exit_code(), 0);
  EXPECT_THAT(ReadFile(set.metrics_path), HasSubstr("\"passed\": true"));
}

TEST(TrialsTest, ATrialThatCannotStartDoesNotStopTheOthers) {
  // the first trial's model file does not exist: its setup throws; the second runs
  const fs::path dir = FreshDir("trials_setup");
  const std::string missing = (dir / "missing.xml").string();
  const std::string file = WriteStandScenario(
      dir, "s.yaml", "setup", 0.2,
      "trials:\n  key: model_file\n  values: [" + missing + ", " + std::string(HECTOR_SOURCE_DIR) +
          "/models/hector_humanoid.xml]\n  min_pass_fraction: 0.5\n");
  const TrialSetResult set =
      RunTrials(LoadRunConfig(file, LoadOptions{}), NoPlots(dir / "out"), file);
  ASSERT_EQ(set.trials.size(), 2u);
  EXPECT_FALSE(set.trials[0].passed);
  EXPECT_THAT(set.trials[0].setup_error, HasSubstr("missing.xml"));
  EXPECT_TRUE(set.trials[1].passed) << set.trials[1].result.error_message;
  EXPECT_TRUE(fs::exists(fs::path(set.trials[1].out_dir) / "log.csv"));
  EXPECT_TRUE(set.passed);
  const std::string json = ReadFile(set.metrics_path);
  EXPECT_THAT(json, HasSubstr("\"error\": true"));
  EXPECT_THAT(json, HasSubstr("\"metrics_file\": null"));
}

}  // namespace
}  // namespace hector::scenario

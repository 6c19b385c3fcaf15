#include "hector/scenario/suite.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "hector/common/error.h"
#include "scenario/scenario_test_util.h"

namespace hector::scenario {
namespace {

namespace fs = std::filesystem;
using test::FreshDir;
using test::WriteStandScenario;

std::vector<std::string> Names(const std::vector<std::string>& files) {
  std::vector<std::string> names;
  for (const std::string& f : files) names.push_back(fs::path(f).filename().string());
  return names;
}

TEST(SuiteTest, ListsTheYamlFilesOfTheFolderSortedWithoutSubfolders) {
  const fs::path dir = FreshDir("list");
  for (const char* f : {"walk.yaml", "push.yaml", "notes.txt", "stand.yaml.bak"}) {
    std::ofstream(dir / f) << "name: x\n";
  }
  fs::create_directories(dir / "fixtures");
  std::ofstream(dir / "fixtures" / "stand_pd.yaml") << "name: x\n";
  fs::create_directories(dir / "folder.yaml");  // a folder is not a scenario
  EXPECT_EQ(Names(ListSuiteScenarios(dir.string())),
            (std::vector<std::string>{"push.yaml", "walk.yaml"}));
}

TEST(SuiteTest, TheRepositorySuiteHasTheMpcScenariosAndNoBaseline) {
  const std::vector<std::string> names =
      Names(ListSuiteScenarios((fs::path(HECTOR_SOURCE_DIR) / "scenarios").string()));
  for (const char* expected : {"stand.yaml", "walk.yaml", "turn.yaml", "push.yaml"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end()) << expected;
  }
  EXPECT_EQ(std::find(names.begin(), names.end(), "stand_pd.yaml"), names.end());
  EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
}

TEST(SuiteTest, MissingFolderIsAConfigError) {
  EXPECT_THROW(ListSuiteScenarios((FreshDir("none") / "missing").string()), ConfigError);
}

TEST(SuiteTest, MarkdownHasOneRowPerScenarioWithItsFailures) {
  SuiteEntry ok;
  ok.name = "stand";
  ok.passed = true;
  ok.result.realtime_factor = 4.2;
  ok.result.verdict.criteria = {{"no_fall", 0.0, 0.0, true}, {"max_com_drift", 0.004, 0.01, true}};
  SuiteEntry failed;
  failed.name = "walk";
  failed.result.realtime_factor = 2.0;
  failed.result.verdict.criteria = {
      {"speed_error", 0.12, 0.05, false},
      {"yaw_rate_rmse", std::numeric_limits<double>::quiet_NaN(), 0.25, false}};
  failed.result.metrics.fell = true;
  failed.result.metrics.fall_time = 7.5;
  failed.result.metrics.fall_reason = "tilt";
  SuiteEntry broken;
  broken.name = "typo";
  broken.error = "typo.yaml:3: key 'robott': unknown key";
  const std::string md = SuiteMarkdown({ok, failed, broken});
  std::istringstream lines(md);
  std::vector<std::string> rows;
  for (std::string line; std::getline(lines, line);) rows.push_back(line);
  ASSERT_EQ(rows.size(), 5u) << md;  // header, rule, three scenarios
  EXPECT_EQ(rows[2].rfind("| stand | PASS | 4.2x |", 0), 0u) << rows[2];
  EXPECT_EQ(rows[2].find("no_fall"), std::string::npos) << rows[2];
  EXPECT_NE(rows[2].find("max_com_drift 0.004"), std::string::npos) << rows[2];
  EXPECT_EQ(rows[3].rfind("| walk | FAIL |", 0), 0u) << rows[3];
  EXPECT_NE(rows[3].find("speed_error 0.12 (FAIL)"), std::string::npos) << rows[3];
  EXPECT_NE(rows[3].find("yaw_rate_rmse - (FAIL)"), std::string::npos) << rows[3];
  EXPECT_NE(rows[3].find("fell at 7.5 s (tilt)"), std::string::npos) << rows[3];
  EXPECT_EQ(rows[4].rfind("| typo | FAIL | - |", 0), 0u) << rows[4];
  EXPECT_NE(rows[4].find("unknown key"), std::string::npos) << rows[4];
}

TEST(SuiteTest, RunsEachScenarioAndReportsABadFileWithoutStopping) {
  const fs::path dir = FreshDir("run");
  WriteStandScenario(dir, "a_stand.yaml", "a_stand", 0.3);
  WriteStandScenario(dir, "b_fail.yaml", "b_fail", 0.3, "pass:\n  max_com_drift: 0.0\n");
  std::ofstream(dir / "c_typo.yaml") << "name: c_typo\nduration_s: 1\nrobott: humanoid\n";
  WriteStandScenario(dir, "d_skipped.yaml", "d_skipped", 0.3);
  SuiteOptions options;
  options.scenario_dir = dir.string();
  options.out_dir = (dir / "out").string();
  options.plots = false;
  options.only = {"a_stand", "b_fail", "c_typo"};
  options.overrides = {"log_decimation=50"};
  const std::vector<SuiteEntry> entries = RunSuite(options);
  ASSERT_EQ(entries.size(), 3u);
  EXPECT_EQ(entries[0].name, "a_stand");
  EXPECT_TRUE(entries[0].passed) << entries[0].result.error_message;
  EXPECT_TRUE(fs::exists(dir / "out" / "a_stand" / "log.csv"));
  EXPECT_EQ(entries[1].name, "b_fail");
  EXPECT_FALSE(entries[1].passed);
  EXPECT_TRUE(entries[1].error.empty());
  // the bad file is a row with its error, named after the file
  EXPECT_EQ(entries[2].name, "c_typo");
  EXPECT_FALSE(entries[2].passed);
  EXPECT_NE(entries[2].error.find("robott"), std::string::npos) << entries[2].error;
  EXPECT_TRUE(fs::exists(dir / "out" / "suite.md"));
  std::ifstream json_file(dir / "out" / "suite.json");
  std::stringstream json;
  json << json_file.rdbuf();
  EXPECT_NE(json.str().find("\"num_passed\": 1"), std::string::npos) << json.str();
  EXPECT_NE(json.str().find("\"num_scenarios\": 3"), std::string::npos) << json.str();
}


TEST(SuiteTest, EveryLoadScenarioOfTheHumanoidAlsoRunsOnTheEstimate) {
  // issue #15 item 5: the repository's load scenarios, each with both payload sources
  const fs::path scenarios = fs::path(HECTOR_SOURCE_DIR) / "scenarios";
  for (const char* load : {"carry_8kg", "step_4kg", "carry_2p5kg", "varying_load", "package",
                           "package_sequential", "throw"}) {
    const std::vector<SuiteVariant> v =
        SuiteVariants((scenarios / (std::string(load) + ".yaml")).string(), {});
    ASSERT_EQ(v.size(), 2u) << load;
    EXPECT_EQ(v[0].suffix, "");
    EXPECT_TRUE(v[0].overrides.empty());
    EXPECT_EQ(v[1].suffix, "_estimated");
    EXPECT_EQ(v[1].overrides, std::vector<std::string>{"control.payload_source=estimated"});
  }
  // no payload, the biped, or already on the estimate: the file alone
  for (const char* other : {"stand.yaml", "walk.yaml", "biped_walk.yaml"}) {
    EXPECT_EQ(SuiteVariants((scenarios / other).string(), {}).size(), 1u) << other;
  }
  EXPECT_EQ(SuiteVariants((scenarios / "package.yaml").string(),
                          {"control.payload_source=estimated"})
                .size(),
            1u);
}

TEST(SuiteTest, ALoadScenarioIsTwoRowsTheSecondOnTheEstimate) {
  const fs::path dir = FreshDir("variants");
  WriteStandScenario(dir, "a_load.yaml", "a_load", 0.4,
                     "payloads:\n  - {t_pick: 0.1, mass: 1.0}\n");
  WriteStandScenario(dir, "b_stand.yaml", "b_stand", 0.3);
  SuiteOptions options;
  options.scenario_dir = dir.string();
  options.out_dir = (dir / "out").string();
  options.plots = false;
  options.overrides = {"log_decimation=50"};
  const std::vector<SuiteEntry> entries = RunSuite(options);
  ASSERT_EQ(entries.size(), 3u);
  EXPECT_EQ(entries[0].name, "a_load");
  EXPECT_EQ(entries[1].name, "a_load_estimated");
  EXPECT_EQ(entries[2].name, "b_stand");
  for (const SuiteEntry& e : entries) EXPECT_TRUE(e.error.empty()) << e.name << ": " << e.error;
  // each in its own folder, the variant's config with the estimate as the payload source
  const std::string base = test::ReadFile(dir / "out" / "a_load" / "config.yaml");
  const std::string variant = test::ReadFile(dir / "out" / "a_load_estimated" / "config.yaml");
  EXPECT_NE(base.find("payload_source: scenario"), std::string::npos) << base;
  EXPECT_NE(variant.find("payload_source: estimated"), std::string::npos) << variant;
  // --only picks a variant by its name
  options.only = {"a_load_estimated"};
  const std::vector<SuiteEntry> one = RunSuite(options);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].name, "a_load_estimated");
}


TEST(SuiteTest, ATrialSetIsOneRowWithItsPassCountAndFailedValues) {
  SuiteEntry set;
  set.name = "random_slats";
  TrialSetResult trials;
  trials.key = "terrain.random_seed";
  trials.min_pass_fraction = 0.9;
  trials.num_trials = 3;
  trials.num_passed = 2;
  trials.simulated_s = 30.0;
  trials.wall_time_s = 10.0;
  TrialResult ok;
  ok.value = "0";
  ok.passed = true;
  TrialResult fell;
  fell.value = "1";
  fell.result.verdict.criteria = {{"no_fall", 1.0, 0.0, false}, {"reach_x", 2.1, 3.5, false},
                                  {"max_lateral_drift", 0.05, 0.2, true}};
  fell.result.metrics.fell = true;
  fell.result.metrics.fall_time = 4.25;
  fell.result.metrics.fall_reason = "tilt";
  TrialResult broken;
  broken.value = "2";
  broken.setup_error = "terrain does not build";
  trials.trials = {ok, fell, broken};
  trials.num_trials = 4;  // an interrupt left the last one out
  trials.interrupted = true;
  set.trials = trials;
  SuiteEntry single;
  single.name = "stand";
  single.passed = true;
  single.result.realtime_factor = 4.2;
  single.result.verdict.criteria = {{"max_com_drift", 0.004, 0.01, true}};
  const std::string md = SuiteMarkdown({set, single});
  std::istringstream lines(md);
  std::vector<std::string> rows;
  for (std::string line; std::getline(lines, line);) rows.push_back(line);
  ASSERT_EQ(rows.size(), 4u) << md;
  EXPECT_EQ(rows[2],
            "| random_slats | FAIL | 3x | 2/4 trials passed (terrain.random_seed, need 90 %); "
            "failed: 1 (reach_x 2.1 (FAIL), fell at 4.25 s (tilt)); 2 (error: terrain does not "
            "build); interrupted |");
  EXPECT_EQ(rows[3], "| stand | PASS | 4.2x | max_com_drift 0.004 |");
}

TEST(SuiteTest, RunsATrialSetAndCountsItAsPassedWhenItsFractionIsMet) {
  const fs::path dir = FreshDir("trials");
  // 0.2 s cannot show 0.3 s of balance: one of three fails, and 2/3 >= 0.6 passes the set
  WriteStandScenario(dir, "a_trials.yaml", "a_trials", 0.5,
                     "pass: {min_duration: 0.3}\n"
                     "trials: {key: duration_s, values: [0.2, 0.4, 0.6], min_pass_fraction: "
                     "0.6}\n");
  WriteStandScenario(dir, "b_stand.yaml", "b_stand", 0.3);
  SuiteOptions options;
  options.scenario_dir = dir.string();
  options.out_dir = (dir / "out").string();
  options.plots = false;
  options.overrides = {"log_decimation=50"};
  const std::vector<SuiteEntry> entries = RunSuite(options);
  ASSERT_EQ(entries.size(), 2u);
  ASSERT_TRUE(entries[0].trials.has_value());
  EXPECT_EQ(entries[0].trials->num_passed, 2);
  EXPECT_TRUE(entries[0].passed);
  EXPECT_FALSE(entries[1].trials.has_value());
  EXPECT_TRUE(entries[1].passed);
  EXPECT_TRUE(fs::exists(dir / "out" / "a_trials" / "trial_0.2" / "log.csv"));
  EXPECT_TRUE(fs::exists(dir / "out" / "a_trials" / "metrics.json"));
  std::ifstream json_file(dir / "out" / "suite.json");
  std::stringstream json;
  json << json_file.rdbuf();
  EXPECT_NE(json.str().find("\"num_passed\": 2"), std::string::npos) << json.str();
  EXPECT_NE(json.str().find("\"failed_values\": [\"0.2\"]"), std::string::npos) << json.str();
  EXPECT_NE(json.str().find("\"value\": \"0.6\""), std::string::npos) << json.str();
  std::ifstream md_file(dir / "out" / "suite.md");
  std::stringstream md;
  md << md_file.rdbuf();
  EXPECT_NE(md.str().find("| a_trials | PASS |"), std::string::npos) << md.str();
  EXPECT_NE(md.str().find("2/3 trials passed (duration_s, need 60 %); failed: 0.2 "
                          "(min_duration 0.2 (FAIL))"),
            std::string::npos)
      << md.str();

  // --only with an override for the chosen set alone (b_stand has no trials to set)
  options.only = {"a_trials"};
  options.overrides = {"log_decimation=50", "trials.values=[0.4]"};
  const std::vector<SuiteEntry> one = RunSuite(options);
  ASSERT_EQ(one.size(), 1u);
  ASSERT_TRUE(one[0].trials.has_value());
  ASSERT_EQ(one[0].trials->trials.size(), 1u);
  EXPECT_EQ(one[0].trials->trials[0].value, "0.4");
  EXPECT_TRUE(one[0].passed);
}

}  // namespace
}  // namespace hector::scenario

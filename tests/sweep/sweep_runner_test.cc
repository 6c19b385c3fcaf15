#include "hector/sweep/sweep_runner.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "hector/common/error.h"
#include "sweep/test_util.h"

namespace hector::sweep {
namespace {

using ::testing::HasSubstr;

std::string ReadText(const std::filesystem::path& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// a 12-trial sweep of push.yaml run by the fake worker (test_util.h)
struct FakeSweep {
  explicit FakeSweep(const std::string& name) : dir(name) {
    worker = dir.Write("worker.sh", test::kFakeWorker);
    const std::string file = dir.Write(
        "s.yaml", "name: fake\nbase: " + test::ScenarioPath("push.yaml") +
                      "\ntrials: 12\nseed: 5\ntimeout_s: 1.0\n"
                      "push:\n  direction_deg: {uniform: [0, 360]}\n  impulse: {choice: [3, 4]}\n"
                      "  start: 2.0\n"
                      "bins:\n  - {value: push.direction_deg, edges: [0, 180, 360]}\n"
                      "  - {value: push.impulse}\n");
    config = LoadSweepFile(file);
  }
  SweepSummary Run(const std::string& out, ShardSpec shard = {}, int jobs = 3) {
    SweepRunOptions o;
    o.out_dir = (dir.path() / out).string();
    o.jobs = jobs;
    o.shard = shard;
    o.worker_argv = {"/bin/sh", worker};
    return RunSweep(config, o);
  }
  test::TempDir dir;
  std::string worker;
  SweepConfig config;
};

const TrialRecord& Find(const std::vector<TrialRecord>& records, int k) {
  for (const TrialRecord& r : records) {
    if (r.trial == k) return r;
  }
  ADD_FAILURE() << "no trial " << k;
  return records.front();
}

TEST(SweepRunnerTest, RecordsPassFailTimeoutCrashAndErrorAndGoesOn) {
  FakeSweep sweep("sweep_runner_status");
  const SweepSummary s = sweep.Run("all");
  EXPECT_TRUE(s.missing.empty());
  EXPECT_EQ(s.overall.n, 12);
  // trials 0, 4, 8 fail their criterion; 1 hangs, 2 crashes, 3 errs; the other 6 pass
  EXPECT_EQ(s.overall.passed, 6);
  const std::vector<TrialRecord> records =
      ReadTrialsJsonl((sweep.dir.path() / "all" / "trials.jsonl").string());
  ASSERT_EQ(records.size(), 12u);
  EXPECT_EQ(Find(records, 1).status, TrialStatus::kTimeout);
  EXPECT_EQ(Find(records, 1).failures, (std::vector<std::string>{"timeout"}));
  EXPECT_EQ(Find(records, 2).status, TrialStatus::kCrash);
  EXPECT_EQ(Find(records, 2).signal, 11);
  EXPECT_EQ(Find(records, 2).failures, (std::vector<std::string>{"crash (SIGSEGV)"}));
  EXPECT_EQ(Find(records, 3).status, TrialStatus::kError);
  EXPECT_EQ(Find(records, 3).exit_code, 1);
  EXPECT_EQ(Find(records, 4).status, TrialStatus::kOk);
  EXPECT_FALSE(Find(records, 4).passed);
  EXPECT_EQ(Find(records, 4).failures, (std::vector<std::string>{"max_recovery_error"}));
  EXPECT_TRUE(Find(records, 5).passed);
  // the drawn values are the trial's own
  EXPECT_EQ(Find(records, 7).values.size(), DrawTrial(sweep.config, 7).values.size());
  EXPECT_DOUBLE_EQ(*Find(records, 7).values[0].number,
                   *DrawTrial(sweep.config, 7).values[0].number);
  // failed trials keep their folder (worker log) without log.csv; passed ones are removed
  EXPECT_TRUE(std::filesystem::exists(sweep.dir.path() / "all/runs/trial_3/worker.log"));
  EXPECT_THAT(ReadText(sweep.dir.path() / "all/runs/trial_3/worker.log"),
              HasSubstr("setup failed"));
  EXPECT_FALSE(std::filesystem::exists(sweep.dir.path() / "all/runs/trial_5"));
  EXPECT_EQ(ReadText(sweep.dir.path() / "all/summary.json"), SummaryJson(s) + "\n");
}

TEST(SweepRunnerTest, MergedShardsGiveTheUnshardedSummary) {
  FakeSweep sweep("sweep_runner_merge");
  sweep.Run("all");
  std::vector<std::string> shards;
  for (int i = 0; i < 3; ++i) {
    const std::string out = "shard" + std::to_string(i);
    const SweepSummary s = sweep.Run(out, ShardSpec{i, 3}, 2);
    EXPECT_EQ(s.expected, 4);
    shards.push_back((sweep.dir.path() / out).string());
  }
  const std::string merged = (sweep.dir.path() / "merged").string();
  const SweepSummary m = MergeSweeps(shards, merged);
  EXPECT_TRUE(m.missing.empty());
  EXPECT_EQ(ReadText(sweep.dir.path() / "merged/summary.json"),
            ReadText(sweep.dir.path() / "all/summary.json"));
  EXPECT_EQ(ReadTrialsJsonl(merged + "/trials.jsonl").size(), 12u);
  // a missing shard shows as missing trials
  const SweepSummary partial = MergeSweeps({shards[0], shards[2]}, merged + "_partial");
  EXPECT_EQ(partial.missing, (std::vector<int>{1, 4, 7, 10}));
  // the same shard twice, a folder that is no sweep, a different sweep
  EXPECT_THROW(MergeSweeps({shards[0], shards[0]}, merged + "_twice"), ConfigError);
  EXPECT_THROW(MergeSweeps({shards[0], sweep.dir.path().string()}, merged + "_x"), ConfigError);
  FakeSweep other("sweep_runner_other");
  other.config.seed = 6;
  other.Run("all", ShardSpec{1, 3}, 2);
  try {
    MergeSweeps({shards[0], (other.dir.path() / "all").string()}, merged + "_other");
    ADD_FAILURE() << "merged two different sweeps";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("a different sweep"));
  }
}

}  // namespace
}  // namespace hector::sweep

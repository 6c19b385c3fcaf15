// Running a sweep (issue #18, docs/sweeps.md): every trial of the shard as a worker process
// (`hector run BASE --out DIR/runs/trial_K --no-plots --quiet --set ...`), --jobs at a time,
// each recorded as it ends in DIR/trials.jsonl; then DIR/summary.json and DIR/sweep.json (what
// merge needs: name, trial count, seed, bins, shard). `hector sweep merge` combines shard
// folders into the summary of the whole sweep.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "hector/sweep/sweep_config.h"
#include "hector/sweep/sweep_summary.h"
#include "hector/sweep/worker_pool.h"

namespace hector::sweep {

/// How a sweep is run.
struct SweepRunOptions {
  std::string out_dir;             // created if missing
  int jobs = 1;                    // workers at a time
  ShardSpec shard;                 // the trials to run
  /// The worker command before the scenario arguments: {hector, "run"} (a test may put a fake
  /// worker here).
  std::vector<std::string> worker_argv;
  bool keep_runs = false;          // keep every DIR/runs/trial_K (default: only failed ones,
                                   // without log.csv)
  /// Called after each trial is recorded (progress lines): the record, trials done, of total.
  std::function<void(const TrialRecord&, int, int)> on_trial;
};

/// The record of trial `draw` from its worker's outcome and run_dir/metrics.json: kOk with the
/// verdict and failed criteria when the run wrote its metrics, kTimeout, kCrash (the signal),
/// or kError (exited without metrics, a run error) otherwise.
TrialRecord RecordFromRun(const TrialDraw& draw, const WorkerOutcome& outcome,
                          const std::string& run_dir);

/// Runs the shard's trials of config (see the file comment); returns the summary of the
/// shard, also written to out_dir/summary.json.
SweepSummary RunSweep(const SweepConfig& config, const SweepRunOptions& options);

/// Combines the folders of sweep runs (shards of one sweep: same name, trial count, seed and
/// bins) into out_dir (sweep.json, trials.jsonl sorted by trial, summary.json) and returns the
/// summary of the whole sweep. ConfigError when a folder is missing its files, the sweeps
/// differ, or a trial is recorded twice.
SweepSummary MergeSweeps(const std::vector<std::string>& dirs, const std::string& out_dir);

}  // namespace hector::sweep

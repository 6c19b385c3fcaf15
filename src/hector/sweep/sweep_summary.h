// Results of a sweep (issue #18): one TrialRecord per trial (a line of DIR/trials.jsonl) and the
// summary over them (DIR/summary.json and the text on stdout): the success rate with a 95 %
// Wilson score interval, overall and per bin of a drawn value, and the failure reasons counted.
// A trial that timed out, crashed or could not run counts as a failed trial.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "hector/sweep/sweep_config.h"

namespace hector::sweep {

/// 95 % Wilson score interval of a binomial proportion: `passed` successes in n trials
/// (Wilson 1927; z = 1.959964). n = 0 gives [0, 1].
struct WilsonInterval {
  double lo = 0.0;
  double hi = 1.0;
};
WilsonInterval Wilson95(int passed, int n);

/// How a trial ended.
enum class TrialStatus { kOk, kError, kTimeout, kCrash };
/// "ok", "error", "timeout", "crash".
const char* TrialStatusName(TrialStatus status);

/// One trial's line of trials.jsonl.
struct TrialRecord {
  int trial = 0;
  std::vector<DrawnValue> values;       // what the trial drew
  TrialStatus status = TrialStatus::kError;
  bool passed = false;                  // the base scenario's verdict (false unless kOk)
  std::vector<std::string> failures;    // failed criteria, or timeout / crash / error reasons
  std::vector<std::pair<std::string, double>> metrics;  // key metrics: criteria values, ...
  double wall_time_s = 0.0;             // s, the worker's wall time
  int exit_code = -1;                   // the worker's exit status (-1: none)
  int signal = 0;                       // kCrash: the signal
  std::string message;                  // kError / kCrash / kTimeout: what happened
};

/// The JSON line of a record (no newline).
std::string TrialRecordJson(const TrialRecord& record);
/// Parses one line of trials.jsonl; ConfigError naming file and line when it is not one.
TrialRecord ParseTrialRecord(const std::string& line, const std::string& file, int line_number);
/// Reads every line of a trials.jsonl; ConfigError when the file is missing or bad.
std::vector<TrialRecord> ReadTrialsJsonl(const std::string& path);

/// Which trials a run covers: K with K % count == index (`--shard index/count`).
struct ShardSpec {
  int index = 0;
  int count = 1;
  bool Contains(int trial) const { return trial % count == index; }
  /// "index/count".
  std::string text() const;
};
/// Parses "I/N" with 0 <= I < N; ConfigError naming `option` otherwise.
ShardSpec ParseShard(const std::string& text, const std::string& option);

/// A success count with its interval.
struct RateCount {
  int n = 0;
  int passed = 0;
  double rate() const { return n > 0 ? static_cast<double>(passed) / n : 0.0; }
  WilsonInterval interval() const { return Wilson95(passed, n); }
};

/// One bin of a bin set.
struct BinRow {
  std::string label;  // "[0, 90)" or the distinct value
  RateCount count;
};

/// The rows of one BinSpec.
struct BinTable {
  std::string value;
  std::vector<BinRow> rows;
};

/// The summary of a sweep, sharded or whole.
struct SweepSummary {
  std::string name;
  int trials = 0;                 // of the whole sweep
  ShardSpec shard;                // which trials this summary covers
  int expected = 0;               // trials of the shard
  std::vector<int> missing;       // trials of the shard without a record
  RateCount overall;
  std::vector<std::pair<std::string, int>> statuses;  // status name -> count
  std::vector<std::pair<std::string, int>> failures;  // reason -> count, most frequent first
  std::vector<BinTable> bins;
};

/// Summarizes records (any order; one per trial) of config's shard.
SweepSummary Summarize(const std::string& name, int trials, const ShardSpec& shard,
                       const std::vector<BinSpec>& bins, const std::vector<TrialRecord>& records);
/// summary.json's text. Deterministic: the same records give the same bytes, so a merged
/// sweep's summary equals the unsharded one's.
std::string SummaryJson(const SweepSummary& summary);
/// The readable summary printed on stdout.
std::string SummaryText(const SweepSummary& summary);

}  // namespace hector::sweep

#include "hector/sweep/sweep_summary.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "hector/common/error.h"

namespace hector::sweep {
namespace {

using ::testing::HasSubstr;

TEST(WilsonTest, MatchesNewcombesTable) {
  // Newcombe (1998), Stat. Med. 17:857, Table II, method 3 (score interval, no continuity
  // correction), four decimals
  struct Case {
    int passed, n;
    double lo, hi;
  };
  for (const Case& c : {Case{81, 263, 0.2553, 0.3662}, Case{15, 148, 0.0624, 0.1605},
                        Case{0, 20, 0.0, 0.1611}, Case{1, 29, 0.0061, 0.1718}}) {
    const WilsonInterval w = Wilson95(c.passed, c.n);
    EXPECT_NEAR(w.lo, c.lo, 5e-5) << c.passed << "/" << c.n;
    EXPECT_NEAR(w.hi, c.hi, 5e-5) << c.passed << "/" << c.n;
  }
}

TEST(WilsonTest, IsSymmetricAndContainsTheRate) {
  for (int n : {1, 7, 40, 1000}) {
    for (int k = 0; k <= n; k += std::max(1, n / 7)) {
      const WilsonInterval w = Wilson95(k, n);
      const WilsonInterval m = Wilson95(n - k, n);
      EXPECT_NEAR(w.lo, 1.0 - m.hi, 1e-12);
      EXPECT_LE(w.lo, static_cast<double>(k) / n);
      EXPECT_GE(w.hi, static_cast<double>(k) / n);
    }
  }
  const WilsonInterval none = Wilson95(0, 0);
  EXPECT_EQ(none.lo, 0.0);
  EXPECT_EQ(none.hi, 1.0);
}

TEST(ShardTest, ShardsPartitionTheTrialsExactly) {
  for (int trials : {1, 7, 40, 101}) {
    for (int count : {1, 2, 3, 4, 8, 200}) {
      std::vector<int> seen(static_cast<std::size_t>(trials), 0);
      for (int i = 0; i < count; ++i) {
        const ShardSpec shard = ParseShard(std::to_string(i) + "/" + std::to_string(count), "s");
        for (int k = 0; k < trials; ++k) seen[static_cast<std::size_t>(k)] += shard.Contains(k);
      }
      for (int k = 0; k < trials; ++k) EXPECT_EQ(seen[static_cast<std::size_t>(k)], 1);
    }
  }
}

TEST(ShardTest, BadShardsAreConfigErrors) {
  for (const char* bad : {"3/3", "-1/2", "1", "a/b", "0/0", "1/2/3"}) {
    try {
      ParseShard(bad, "--shard");
      ADD_FAILURE() << bad;
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.key(), "--shard");
    }
  }
}

TrialRecord Record(int k, bool passed, double direction, const std::string& impulse) {
  TrialRecord r;
  r.trial = k;
  r.status = TrialStatus::kOk;
  r.passed = passed;
  r.values = {{"push.direction_deg", "x", direction}, {"push.impulse", impulse, std::stod(impulse)}};
  if (!passed) r.failures = {"max_recovery_error"};
  r.metrics = {{"max_recovery_error", passed ? 0.01 : 0.05}};
  return r;
}

TEST(SummaryTest, CountsOverallPerBinAndFailureReasons) {
  std::vector<TrialRecord> records = {Record(0, true, 10, "3"), Record(1, false, 100, "4"),
                                      Record(2, true, 359.9, "4"), Record(4, true, 360, "3")};
  TrialRecord timeout = Record(5, false, 200, "3");
  timeout.status = TrialStatus::kTimeout;
  timeout.failures = {"timeout"};
  records.push_back(timeout);
  const std::vector<BinSpec> bins = {{"push.direction_deg", {0, 90, 180, 360}},
                                     {"push.impulse", {}}};
  const SweepSummary s = Summarize("t", 6, ShardSpec{}, bins, records);
  EXPECT_EQ(s.expected, 6);
  EXPECT_EQ(s.missing, (std::vector<int>{3}));
  EXPECT_EQ(s.overall.n, 5);
  EXPECT_EQ(s.overall.passed, 3);
  ASSERT_EQ(s.bins.size(), 2u);
  ASSERT_EQ(s.bins[0].rows.size(), 3u);
  EXPECT_EQ(s.bins[0].rows[0].label, "[0, 90)");
  EXPECT_EQ(s.bins[0].rows[0].count.n, 1);
  EXPECT_EQ(s.bins[0].rows[1].count.n, 1);
  EXPECT_EQ(s.bins[0].rows[1].count.passed, 0);
  EXPECT_EQ(s.bins[0].rows[2].label, "[180, 360]");  // the last edge is closed
  EXPECT_EQ(s.bins[0].rows[2].count.n, 3);
  EXPECT_EQ(s.bins[0].rows[2].count.passed, 2);
  ASSERT_EQ(s.bins[1].rows.size(), 2u);
  EXPECT_EQ(s.bins[1].rows[0].label, "3");
  EXPECT_EQ(s.bins[1].rows[0].count.n, 3);
  EXPECT_EQ(s.bins[1].rows[1].label, "4");
  EXPECT_EQ(s.failures, (std::vector<std::pair<std::string, int>>{{"max_recovery_error", 1},
                                                                   {"timeout", 1}}));
  EXPECT_EQ(s.statuses, (std::vector<std::pair<std::string, int>>{{"ok", 4}, {"timeout", 1}}));
  // a shard counts only its own trials
  const SweepSummary odd = Summarize("t", 6, ShardSpec{1, 2}, bins, records);
  EXPECT_EQ(odd.expected, 3);
  EXPECT_EQ(odd.overall.n, 2);
  EXPECT_EQ(odd.missing, (std::vector<int>{3}));
  const std::string json = SummaryJson(s);
  EXPECT_THAT(json, HasSubstr("\"missing\": [3]"));
  EXPECT_THAT(SummaryText(s), HasSubstr("3/5 passed, 60.0 %"));
}

TEST(SummaryTest, RecordsRoundTripThroughJsonLines) {
  TrialRecord r = Record(12, false, 123.456789012345, "4");
  r.values.push_back({"terrain.kind", "slats", std::nullopt});
  r.values.push_back({"label", "3", std::nullopt});  // a string that looks like a number
  r.status = TrialStatus::kCrash;
  r.signal = 11;
  r.exit_code = -1;
  r.wall_time_s = 1.25;
  r.message = "ended by \"signal\" 11";
  const TrialRecord back = ParseTrialRecord(TrialRecordJson(r), "f", 1);
  EXPECT_EQ(TrialRecordJson(back), TrialRecordJson(r));
  EXPECT_EQ(back.status, TrialStatus::kCrash);
  EXPECT_EQ(back.signal, 11);
  EXPECT_FALSE(back.values[2].number.has_value());
  EXPECT_FALSE(back.values[3].number.has_value());
  EXPECT_DOUBLE_EQ(*back.values[0].number, 123.456789012345);
  EXPECT_THROW(ParseTrialRecord("{\"x\": 1}", "f", 3), ConfigError);
  EXPECT_THROW(ParseTrialRecord("not json {", "f", 3), ConfigError);
}

}  // namespace
}  // namespace hector::sweep

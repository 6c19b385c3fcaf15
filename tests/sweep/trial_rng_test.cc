#include "hector/sweep/trial_rng.h"

#include <gtest/gtest.h>

#include <set>

namespace hector::sweep {
namespace {

TEST(TrialRngTest, SameSeedAndTrialGiveTheSameStream) {
  TrialRng a(7, 3);
  TrialRng b(7, 3);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.Next(), b.Next());
}

TEST(TrialRngTest, TrialsAndSeedsGiveDifferentStreams) {
  std::set<std::uint64_t> first;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    for (std::uint64_t trial = 0; trial < 50; ++trial) first.insert(TrialRng(seed, trial).Next());
  }
  EXPECT_EQ(first.size(), 20u * 50u);
}

TEST(TrialRngTest, UniformIsInTheUnitIntervalWithMeanOneHalf) {
  TrialRng rng(1, 0);
  double sum = 0.0;
  const int n = 20000;
  int below_quarter = 0;
  for (int i = 0; i < n; ++i) {
    const double u = rng.Uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    below_quarter += u < 0.25;
  }
  // 4 standard deviations: 1/sqrt(12 n) for the mean, sqrt(p (1 - p) / n) for the quarter
  EXPECT_NEAR(sum / n, 0.5, 4 * 0.00204);
  EXPECT_NEAR(static_cast<double>(below_quarter) / n, 0.25, 4 * 0.00306);
}

}  // namespace
}  // namespace hector::sweep

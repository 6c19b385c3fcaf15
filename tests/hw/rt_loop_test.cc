// The real-time loop driver (hw/rt_loop.h): statistics from known wake-up times, and the
// loop's bookkeeping (ticks recorded, overruns counted when a tick's work outlasts the period,
// refused SCHED_FIFO / mlockall reported as warnings). No timing assertions.
#include "hector/hw/rt_loop.h"

#include <gtest/gtest.h>

#include <thread>
#include <vector>

namespace hector::hw {
namespace {

TEST(RtLoopTest, StatisticsOfKnownWakeUps) {
  // 1 ms period; wake-ups late by 10 us except one by 110 us, and one skipped deadline
  std::vector<double> deadline, wake;
  for (int i = 0; i < 101; ++i) {
    const double d = 1.0 + 0.001 * (i < 50 ? i : i + 1);
    deadline.push_back(d);
    wake.push_back(d + (i == 20 ? 110e-6 : 10e-6));
  }
  const LoopTimingStats s = ComputeLoopTiming(wake, deadline, 0.001, 1, 1);
  EXPECT_EQ(s.ticks, 101);
  EXPECT_EQ(s.overruns, 1);
  EXPECT_EQ(s.missed_deadlines, 1);
  // periods: 98 exact, two 100 us off (into and out of tick 20); the skipped one is left out
  EXPECT_NEAR(s.jitter_median_us, 0.0, 1e-3);
  EXPECT_NEAR(s.jitter_max_us, 100.0, 1e-3);
  EXPECT_NEAR(s.jitter_p99_us, 100.0, 1e-3);
  EXPECT_NEAR(s.lateness_median_us, 10.0, 1e-3);
  EXPECT_NEAR(s.lateness_max_us, 110.0, 1e-3);
}

TEST(RtLoopTest, RecordsEveryTickAndCountsAnOverrun) {
  RealTimeOptions options;
  options.period_s = 0.001;
  RealTimeLoop loop(options, 1000);
  EXPECT_TRUE(loop.Prepare().empty()) << "nothing asked, nothing refused";
  loop.Start();
  double last = 0.0;
  for (int i = 0; i < 50; ++i) {
    const double deadline = loop.WaitNextTick();
    if (i > 0) {
      EXPECT_GT(deadline, last) << "deadlines advance";
    }
    last = deadline;
    // one tick's work takes 3 periods
    if (i == 25) std::this_thread::sleep_for(std::chrono::milliseconds(3));
  }
  const LoopTimingStats s = loop.Stats();
  EXPECT_EQ(s.ticks, 50);
  EXPECT_GE(s.overruns, 1);
  EXPECT_GE(s.missed_deadlines, 2);
  EXPECT_LE(s.jitter_median_us, s.jitter_p99_us);
  EXPECT_LE(s.jitter_p99_us, s.jitter_max_us);
}

TEST(RtLoopTest, RefusedPrivilegesAreWarningsNotErrors) {
  RealTimeOptions options;
  options.sched_fifo = true;
  options.lock_memory = true;
  RealTimeLoop loop(options, 10);
  const std::vector<std::string> warnings = loop.Prepare();
  const LoopTimingStats s = loop.Stats();
  // granted or warned, one of the two for each request
  EXPECT_EQ(static_cast<int>(warnings.size()), (s.sched_fifo ? 0 : 1) + (s.memory_locked ? 0 : 1));
  loop.Start();
  loop.WaitNextTick();
  EXPECT_EQ(loop.Stats().ticks, 1);
}

}  // namespace
}  // namespace hector::hw

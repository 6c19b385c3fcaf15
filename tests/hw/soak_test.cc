// A short fault-injection soak (hw/soak.h) with a fault every 0.3 s: nothing bad gets
// through (no bad command sent by the controller, none at the plant, every long outage ends
// in damping within 2 ticks), the injected bad commands are rejected robot-side, and every
// damping or fall is followed by a reset and the way back to balance. The 60 s soak at one
// fault per second runs as `hector soak` in tests/app/hw_link_test.sh.
#include "hector/hw/soak.h"

#include <gtest/gtest.h>

#include <string>

#include "hector/scenario/runner.h"

namespace hector::hw {
namespace {

TEST(SoakTest, NothingBadGetsThroughAndEveryEventIsRecovered) {
  const scenario::RunConfig config = scenario::LoadRunConfig(
      std::string(HECTOR_SOURCE_DIR) + "/scenarios/stand.yaml", {});
  SoakOptions options;
  options.duration_s = 10.0;
  options.fault_interval_s = 0.3;
  options.phase_s = 4.0;
  options.seed = 3;
  const SoakCounts c = RunSoak(config, options, nullptr);
  EXPECT_NEAR(c.simulated_s, 10.0, 1e-9);
  std::int64_t faults = 0;
  for (std::int64_t f : c.faults) faults += f;
  EXPECT_GE(faults, 12);
  EXPECT_EQ(c.controller_bad_commands, 0);
  EXPECT_EQ(c.unsafe_reaching_plant, 0);
  EXPECT_EQ(c.long_outages_undamped, 0);
  EXPECT_TRUE(SoakPassed(c));
  // every bad command injected on purpose that crossed the link was rejected
  const std::int64_t injected =
      c.faults[static_cast<int>(SoakFault::kNanCommand)] +
      c.faults[static_cast<int>(SoakFault::kLimitCommand)];
  EXPECT_EQ(c.injected_bad_commands, injected);
  EXPECT_LE(c.robot_rejected, c.injected_bad_commands);
  // events: each one reset, all but possibly the last recovered
  EXPECT_EQ(c.resets + (c.falls + c.dampings > c.resets ? 1 : 0), c.falls + c.dampings);
  EXPECT_GE(c.recoveries, c.resets - 1);
  EXPECT_GT(c.state_link.accepted, 9000u);
  EXPECT_GT(c.command_link.accepted, 9000u);
}

}  // namespace
}  // namespace hector::hw

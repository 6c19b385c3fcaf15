// The online payload estimate (control/payload_estimator.h) in closed loop with the MuJoCo
// plant, in control.payload_source: estimated (the controller takes no mass or time from the
// scenario; the plant attaches the payloads[] bodies): converged within 1 s of a pick while
// standing, back to 0 after a drop, a changing mass tracked. Judged on the plant's held mass
// (ground truth) through the run's metrics.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "hector/common/error.h"
#include "hector/scenario/closed_loop.h"
#include "hector/scenario/runner.h"
#include "scenario/closed_loop_test_util.h"

namespace hector::scenario {
namespace {

using test::RunToEnd;

RunConfig Load(const std::string& scenario, const std::vector<std::string>& overrides) {
  return test::LoadRepoScenario(scenario, overrides);
}

TEST(PayloadEstimateTest, StandingPickConvergesWithinOneSecondAndADropGoesBackToZero) {
  ClosedLoopOptions options;
  ClosedLoop loop(Load("stand.yaml", {"duration_s=5.0", "control.payload_source=estimated",
                                      "payloads=[{t_pick: 2.0, t_drop: 3.6, mass: 3.0}]"}),
                  options);
  ASSERT_TRUE(RunToEnd(&loop));
  const ScenarioMetrics m = loop.ComputeMetrics();
  EXPECT_FALSE(m.fell);
  // the plant held it (the metrics see a pick) and the estimate was in the band 1 s after
  ASSERT_EQ(m.payload_est_error_after_pick_per_pick.size(), 1u);
  EXPECT_LT(m.payload_est_error_after_pick, std::max(0.1 * 3.0, 0.2));
  EXPECT_LT(m.payload_est_converge_time, 1.0);
  // dropped: back to 0, released
  EXPECT_LT(m.payload_est_after_drop, 0.1);
  EXPECT_FALSE(loop.controller()->telemetry().payload_estimate.held);
  // the load's CoM estimate stays near the held box's centre
  EXPECT_LT(m.payload_offset_rms, 0.05);
}

TEST(PayloadEstimateTest, AChangingMassIsTrackedStanding) {
  // a container filled from 0.5 to 3 kg between 2.5 and 4.5 s, picked at 2 s
  ClosedLoop loop(
      Load("stand.yaml",
           {"duration_s=5.5", "control.payload_source=estimated",
            "payloads=[{t_pick: 2.0, mass: 0.5, mass_profile: [[2.5, 0.5], [4.5, 3.0]]}]"}),
      ClosedLoopOptions{});
  ASSERT_TRUE(RunToEnd(&loop));
  const ScenarioMetrics m = loop.ComputeMetrics();
  EXPECT_FALSE(m.fell);
  EXPECT_LT(m.payload_est_rms, 0.2);
  EXPECT_TRUE(loop.controller()->telemetry().payload_estimate.held);
  EXPECT_NEAR(loop.controller()->telemetry().payload_estimate.mass, 3.0, 0.3);
}

TEST(PayloadEstimateTest, TheBipedHasNoArmsToEstimateWith) {
  EXPECT_THROW(ClosedLoop(Load("biped_walk.yaml", {"control.payload_source=estimated"}),
                          ClosedLoopOptions{}),
               ConfigError);
}

}  // namespace
}  // namespace hector::scenario

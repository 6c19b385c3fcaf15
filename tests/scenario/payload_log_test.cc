// A held payload in closed loop (issue #15 "Done when" and item 6), on a short carry_8kg run
// (the 8 kg box handed over at 2 s): the plant's vertical ground force on the feet rises by
// m_o g after the pick (metrics: PickForceRise), the box appears at the hands' centre (a zero
// grasp offset), and the log holds the scheduled mass and the hands against their targets,
// which payload.png draws.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "hector/scenario/closed_loop.h"
#include "hector/scenario/log_reader.h"
#include "hector/scenario/runner.h"
#include "scenario/closed_loop_test_util.h"

namespace hector::scenario {
namespace {

namespace fs = std::filesystem;

using test::RunToEnd;

RunConfig Load(const std::string& scenario, const std::vector<std::string>& overrides) {
  return test::LoadRepoScenario(scenario, overrides);
}

const std::vector<double>& ColumnOf(const CsvTable& table, const std::string& name) {
  static const std::vector<double> kEmpty;
  const std::vector<double>* column = table.Column(name);
  EXPECT_NE(column, nullptr) << name;
  return column != nullptr ? *column : kEmpty;
}

TEST(PayloadLogTest, AShortCarryRaisesTheGroundForceByTheHeldWeightAndLogsTheHands) {
  const fs::path dir = fs::path(::testing::TempDir()) / "hector_payload_log_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  ClosedLoopOptions options;
  options.log_path = (dir / "log.csv").string();
  // picked at 2 s; the after window [2.5, 3.5) s ends before the run does
  ClosedLoop loop(Load("carry_8kg.yaml", {"duration_s=3.6"}), options);
  ASSERT_TRUE(RunToEnd(&loop));
  loop.CloseLog();
  const ScenarioMetrics m = loop.ComputeMetrics();
  EXPECT_FALSE(m.fell);
  ASSERT_EQ(m.payloads.size(), 1u);
  const PayloadMetrics& p = m.payloads[0];
  ASSERT_TRUE(p.picked);
  // the feet carry the robot alone before the pick, and robot and box after it
  const PickForceRise& f = p.ground_force;
  EXPECT_DOUBLE_EQ(f.window_before[0], 1.5);
  EXPECT_DOUBLE_EQ(f.window_after[0], 2.5);
  EXPECT_DOUBLE_EQ(f.window_after[1], 3.5);
  const double robot_weight = loop.plant().robot_mass() * kGravity;
  EXPECT_NEAR(f.force_before, robot_weight, 0.03 * robot_weight);
  EXPECT_NEAR(f.mass, 8.0, 1e-9);
  EXPECT_NEAR(f.rise, 8.0 * kGravity, 0.1 * 8.0 * kGravity) << f.rise;
  EXPECT_NEAR(f.ratio, 1.0, 0.1);
  EXPECT_EQ(f.support_after, 0.0);  // held in the air: nothing else carries it
  // handed over: it appears at the hands' centre
  EXPECT_LT(p.grasp_offset_B.norm(), 1e-6);

  // the log: the scheduled mass is the entry's from the pick on, beside the plant's; the
  // hands (B) follow their targets (the nominal pose: carry_8kg scripts none)
  std::string error;
  const CsvTable log = ReadCsvTable(options.log_path, &error);
  ASSERT_TRUE(error.empty()) << error;
  const std::vector<double>& t = ColumnOf(log, "t_s");
  const std::vector<double>& scheduled = ColumnOf(log, "payload_scheduled_kg");
  const std::vector<double>& held = ColumnOf(log, "payload_true_kg");
  ASSERT_EQ(scheduled.size(), t.size());
  ASSERT_EQ(held.size(), t.size());
  double max_tracking = 0.0;
  for (size_t r = 0; r < t.size(); ++r) {
    if (std::abs(t[r] - 2.0) > 0.005) {
      EXPECT_EQ(scheduled[r], t[r] > 2.0 ? 8.0 : 0.0) << t[r];
    }
    if (t[r] > 2.01) {
      EXPECT_EQ(held[r], 8.0) << t[r];
    }
    for (const char* side : {"left", "right"}) {
      for (const char* a : {"x", "y", "z"}) {
        const std::string s = std::string("hand_") + side + "_";
        const double hand = ColumnOf(log, s + a + "_B_m")[r];
        const double target = ColumnOf(log, s + "target_" + a + "_B_m")[r];
        ASSERT_TRUE(std::isfinite(hand)) << s << a << " " << t[r];
        // targets from the balance state on (the stand-up holds a joint pose)
        if (t[r] > 1.5) {
          ASSERT_TRUE(std::isfinite(target)) << s << a << " " << t[r];
          max_tracking = std::max(max_tracking, std::abs(hand - target));
        }
      }
    }
  }
  // the hands in front of the trunk, on their sides
  EXPECT_GT(ColumnOf(log, "hand_left_y_B_m").back(), 0.05);
  EXPECT_LT(ColumnOf(log, "hand_right_y_B_m").back(), -0.05);
  EXPECT_LT(max_tracking, 0.05);
}

}  // namespace
}  // namespace hector::scenario

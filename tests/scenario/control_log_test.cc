// The controller side's log (scenario/control_log.h): a PlantSide and a ControlSide ticking as
// `hector control` does over a link, the log's rows are what the controller read and sent:
// the tick's sensor time and joints, its estimate, and the joint command it returned (the
// motor-side PD evaluated at the measured state); the row sink gets the same rows.
#include "hector/scenario/control_log.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "hector/common/rotation.h"
#include "hector/scenario/runner.h"

namespace hector::scenario {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream fields(line);
  std::string field;
  while (std::getline(fields, field, ',')) out.push_back(field);
  return out;
}

// collects the rows it is given
class Collect : public LogRowSink {
 public:
  void Begin(const std::vector<std::string>& columns) override { columns_ = columns; }
  void OnRow(double t_s, std::span<const double> row) override {
    times_.push_back(t_s);
    rows_.emplace_back(row.begin(), row.end());
  }
  std::vector<std::string> columns_;
  std::vector<double> times_;
  std::vector<std::vector<double>> rows_;
};

TEST(ControlLogTest, RowsAreWhatTheControllerReadAndSent) {
  LoadOptions load;
  load.overrides = {"duration_s=0.2"};
  const RunConfig config =
      LoadRunConfig(std::string(HECTOR_SOURCE_DIR) + "/scenarios/walk.yaml", load);
  ClosedLoopOptions options;
  options.record = false;
  PlantSide plant(config, options);
  const double dt = plant.plant().control_period();
  ControlSide control(config, plant.plant().robot_model(), dt, PoseOf(plant.plant()), nullptr,
                      options);
  const std::string path = (fs::path(::testing::TempDir()) /
                            ("hector_control_log_test_" + std::to_string(::getpid()) + ".csv"))
                               .string();
  Collect sink;
  const int n = plant.plant().num_joints();
  std::vector<robot::Sensors> read;
  std::vector<robot::JointCommand> sent;
  std::vector<Vec3> est_p;
  {
    ControlLog log(plant.plant().robot_model(), path, &sink, /*decimation=*/2);
    ASSERT_EQ(sink.columns_, log.columns());
    robot::Sensors sensors;
    robot::JointCommand command;
    for (int tick = 0; tick < 1200; ++tick) {
      plant.ReadSensors(&sensors);
      TickInfo info;
      ASSERT_TRUE(control.Compute(sensors, &command, &info));
      log.Append(sensors, control, command);
      if (tick % 2 == 0) {
        read.push_back(sensors);
        sent.push_back(command);
        est_p.push_back(control.base_state().p_WB);
      }
      ASSERT_TRUE(plant.Advance(command, control.operator_command(), nullptr));
    }
  }  // the log's destructor writes the rest
  std::ifstream in(path);
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  const std::vector<std::string> header = Split(line);
  EXPECT_EQ(header, sink.columns_);
  const auto col = [&](const std::string& name) {
    for (size_t i = 0; i < header.size(); ++i) {
      if (header[i] == name) return static_cast<int>(i);
    }
    ADD_FAILURE() << "no column " << name;
    return 0;
  };
  const int t = col("t_s"), x = col("est_trunk_x_m"), fsm = col("fsm_state");
  const int knee_q = col("q_left_knee_rad"), knee_tau = col("tau_cmd_left_knee_Nm");
  const int knee = robot::LegJointIndex(0, 3);
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> row;
    for (const std::string& f : Split(line)) row.push_back(std::strtod(f.c_str(), nullptr));
    ASSERT_EQ(row.size(), header.size());
    rows.push_back(row);
  }
  ASSERT_EQ(rows.size(), read.size());  // every second tick, from the first
  ASSERT_EQ(sink.rows_.size(), rows.size());
  bool balanced = false;
  for (size_t k = 0; k < rows.size(); ++k) {
    EXPECT_NEAR(rows[k][t], read[k].time, 1e-9);
    EXPECT_NEAR(sink.times_[k], read[k].time, 1e-12);
    EXPECT_NEAR(rows[k][x], est_p[k].x(), 1e-7);
    EXPECT_NEAR(rows[k][knee_q], read[k].joints.q(knee), 1e-7);
    const robot::JointCommand& c = sent[k];
    const double tau = c.tau_ff(knee) + c.kp(knee) * (c.q_des(knee) - read[k].joints.q(knee)) +
                       c.kd(knee) * (c.qd_des(knee) - read[k].joints.qd(knee));
    EXPECT_NEAR(rows[k][knee_tau], tau, 1e-6 * (1.0 + std::abs(tau)));
    EXPECT_EQ(sink.rows_[k][knee_tau], tau);
    balanced = balanced || rows[k][fsm] == static_cast<double>(control::FsmState::kBalance);
  }
  EXPECT_TRUE(balanced) << "the controller reached balance in 1.2 s";
  EXPECT_EQ(static_cast<int>(header.size()), col("tau_cmd_left_hip_yaw_Nm") + n);
  fs::remove(path);
}

}  // namespace
}  // namespace hector::scenario

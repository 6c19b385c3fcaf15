// The one closed-loop tick (scenario/closed_loop.h) on the repository's scenarios: no heap
// allocation per tick (log flushes included), log rows that are the plant's ground truth of
// their tick with the model's joint names, the command input (script or external), the state
// source seam and the MPC statistics.
#include "hector/scenario/closed_loop.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "common/alloc_counter.h"
#include "hector/common/error.h"
#include "hector/estimation/estimator_source.h"
#include "hector/estimation/ground_truth_source.h"
#include "hector/scenario/command_script.h"
#include "hector/scenario/log_reader.h"
#include "hector/scenario/runner.h"

namespace hector::scenario {
namespace {

namespace fs = std::filesystem;

RunConfig Load(const std::string& scenario, const std::vector<std::string>& overrides = {}) {
  LoadOptions options;
  options.overrides = overrides;
  return LoadRunConfig(std::string(HECTOR_SOURCE_DIR) + "/scenarios/" + scenario, options);
}

std::string TempLog(const std::string& name) {
  return (fs::path(::testing::TempDir()) /
          ("hector_closed_loop_test_" + std::to_string(::getpid()) + "_" + name + ".csv"))
      .string();
}

// the rows of a CSV file after its header, as numbers ("nan" reads as NaN)
std::vector<std::vector<double>> ReadRows(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream fields(line);
    std::string field;
    while (std::getline(fields, field, ',')) row.push_back(std::strtod(field.c_str(), nullptr));
    rows.push_back(row);
  }
  return rows;
}

int IndexOf(const std::vector<std::string>& header, const std::string& name) {
  for (size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return static_cast<int>(i);
  }
  ADD_FAILURE() << "no column " << name;
  return 0;
}

TEST(ClosedLoopTest, StepDoesNotAllocateWhileWalkingAndFlushing) {
  // the walk scenario (ramp to 0.6 m/s from 1.5 s), with a small log buffer so that rows are
  // flushed to the file inside the counted ticks. Warm-up to 3 s: stand-up, balance and the
  // first steps, so that the MPC has met every QP shape of the gait (ForceMpc allocates each
  // new shape once: its shape cache; tests/control counts the controller the same way)
  ClosedLoopOptions options;
  options.log_path = TempLog("alloc");
  options.log_capacity_rows = 64;
  ClosedLoop loop(Load("walk.yaml", {"duration_s=6"}), options);
  for (int k = 0; k < 3000; ++k) ASSERT_TRUE(loop.Step().ok);
  ASSERT_EQ(loop.controller()->state(), control::FsmState::kWalk);
  const long long written_before = loop.log().written_rows();
  const int shapes_before = loop.controller()->mpc().shape_allocations();
  std::int64_t allocations = 0;
  int mpc_updates = 0;
  {
    test::AllocCounter counter;
    for (int k = 0; k < 3000; ++k) {
      const TickInfo info = loop.Step();
      if (!info.ok) break;
      mpc_updates += info.mpc_updated ? 1 : 0;
    }
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0) << "heap allocations in 3000 closed-loop ticks while walking";
  EXPECT_EQ(loop.controller()->mpc().shape_allocations(), shapes_before);
  EXPECT_EQ(loop.tick(), 6000);
  EXPECT_GT(loop.log().written_rows(), written_before + 200) << "no flush in the counted ticks";
  EXPECT_EQ(loop.controller()->state(), control::FsmState::kWalk);
  // every MPC update was seen by the loop and timed
  const MpcStats stats = loop.ComputeMpcStats();
  EXPECT_GT(mpc_updates, 550);  // 200 Hz plus the re-solves at contact changes
  EXPECT_EQ(stats.updates, loop.controller()->telemetry().mpc_updates);
  EXPECT_GE(stats.updates, mpc_updates);
  EXPECT_EQ(stats.failures, 0);
  EXPECT_GT(stats.median_us, 0.0);
  EXPECT_LE(stats.median_us, stats.p99_us);
  EXPECT_LE(stats.p99_us, stats.max_us);
  loop.CloseLog();
  fs::remove(options.log_path);
}

TEST(ClosedLoopTest, LogRowsAreTheGroundTruthOfTheirTick) {
  // PD fixture, one row per tick: each row holds the state the tick reached
  ClosedLoopOptions options;
  options.log_path = TempLog("rows");
  ClosedLoop loop(Load("fixtures/stand_pd.yaml", {"log_decimation=1", "duration_s=0.2"}),
                  options);
  const model::RobotModel& robot = loop.robot();
  std::vector<double> t, com_x, knee_q, knee_tau_cmd, left_my, right_mx;
  const int knee = robot::LegJointIndex(kLeft, model::kKnee);
  for (int k = 0; k < 100; ++k) {
    ASSERT_TRUE(loop.Step().ok);
    t.push_back(loop.time());
    com_x.push_back(loop.plant().ground_truth().p_WC.x());
    knee_q.push_back(loop.plant().true_q()(knee));
    knee_tau_cmd.push_back(loop.plant().torque_record().commanded(knee));
    left_my.push_back(loop.plant().ground_truth().contact_moment_W[kLeft].y());
    right_mx.push_back(loop.plant().ground_truth().contact_moment_W[kRight].x());
  }
  loop.CloseLog();
  std::string error;
  const std::vector<std::string> header = ReadCsvHeader(options.log_path, &error);
  ASSERT_FALSE(header.empty()) << error;
  // 77 state, command, MPC, external-force and leg-momentum columns, 6 of the measured contact
  // moments, 5 of the ground plane and the feet's pitch, 6 of the footholds, the MPC's
  // friction coefficients (along and across the soles), 16 of the state the controller ran on
  // (estimate, true trunk velocity, VIO, slip), plus 4 per
  // joint, names from the model, 2 of the stepping recovery, 8 of the payload the controller
  // used and the plant's (mass, offset) and 8 of the online estimate (estimated mass and
  // centre, the estimate's pick detection, the true centre in B), 14 of the payload figure
  // and the pick's ground force (the scheduled mass, both hands and their targets in B, the
  // scene's support of the held payload)
  EXPECT_EQ(header.size(), 144u + 4u * static_cast<size_t>(robot.num_joints()));
  EXPECT_EQ(header.front(), "t_s");
  for (int j = 0; j < robot.num_joints(); ++j) {
    const std::string& name = model::JointOf(robot, j).joint_name;
    for (const std::string& column :
         {"q_" + name + "_rad", "qd_" + name + "_radps", "tau_cmd_" + name + "_Nm",
          "tau_" + name + "_Nm"}) {
      EXPECT_NE(std::find(header.begin(), header.end(), column), header.end()) << column;
    }
  }
  const std::vector<std::vector<double>> rows = ReadRows(options.log_path);
  ASSERT_EQ(rows.size(), 100u);
  const int c_t = IndexOf(header, "t_s");
  const int c_com = IndexOf(header, "com_x_m");
  const int c_q = IndexOf(header, "q_left_knee_rad");
  const int c_tau = IndexOf(header, "tau_cmd_left_knee_Nm");
  const int c_mpc = IndexOf(header, "mpc_left_Fz_N");
  const int c_cmd = IndexOf(header, "cmd_vx_mps");
  const int c_left_my = IndexOf(header, "left_grm_y_Nm");
  const int c_right_mx = IndexOf(header, "right_grm_x_Nm");
  double max_abs_my = 0.0;
  for (size_t k = 0; k < rows.size(); ++k) {
    ASSERT_EQ(rows[k].size(), header.size());
    EXPECT_NEAR(rows[k][c_t], t[k], 1e-9);
    EXPECT_NEAR(rows[k][c_com], com_x[k], 1e-8);
    EXPECT_NEAR(rows[k][c_q], knee_q[k], 1e-8);
    EXPECT_NEAR(rows[k][c_tau], knee_tau_cmd[k], 1e-6 * (1.0 + std::abs(knee_tau_cmd[k])));
    EXPECT_TRUE(std::isnan(rows[k][c_mpc])) << "the fixture has no MPC";
    EXPECT_EQ(rows[k][c_cmd], 0.0);
    EXPECT_NEAR(rows[k][c_left_my], left_my[k], 1e-6 * (1.0 + std::abs(left_my[k])));
    EXPECT_NEAR(rows[k][c_right_mx], right_mx[k], 1e-6 * (1.0 + std::abs(right_mx[k])));
    max_abs_my = std::max(max_abs_my, std::abs(left_my[k]));
  }
  // standing on the foot: the contact moment about the foot point is not identically zero
  EXPECT_GT(max_abs_my, 0.0);
  // the metrics recorder saw the same ticks
  ASSERT_EQ(loop.recorder().num_samples(), 100);
  EXPECT_NEAR(loop.recorder().sample(99).t, t.back(), 1e-12);
  EXPECT_NEAR(loop.recorder().sample(99).p_WC.x(), com_x.back(), 1e-12);
  fs::remove(options.log_path);
}

TEST(ClosedLoopTest, LogDecimationKeepsEveryNthTickFromTheFirst) {
  ClosedLoopOptions options;
  options.log_path = TempLog("decimation");
  ClosedLoop loop(Load("fixtures/stand_pd.yaml", {"log_decimation=10"}), options);
  for (int k = 0; k < 95; ++k) ASSERT_TRUE(loop.Step().ok);
  loop.CloseLog();
  const std::vector<std::vector<double>> rows = ReadRows(options.log_path);
  ASSERT_EQ(rows.size(), 10u);  // ticks 0, 10, ..., 90
  for (size_t k = 0; k < rows.size(); ++k) EXPECT_NEAR(rows[k][0], 0.001 * (10 * k + 1), 1e-9);
  fs::remove(options.log_path);
}

TEST(ClosedLoopTest, ExternalCommandReplacesTheScript) {
  // walk.yaml's script asks for 0.6 m/s from t = 1.5 s; an external command wins from the
  // tick it is set, in the controller's input, the metrics and the log
  ClosedLoop loop(Load("walk.yaml"));
  for (int k = 0; k < 10; ++k) ASSERT_TRUE(loop.Step().ok);
  EXPECT_EQ(loop.recorder().sample(9).cmd_vx, 0.0);
  control::OperatorCommand command;
  command.vx = 0.3;
  command.yaw_rate = -0.5;
  command.gait = gait::GaitId::kWalk;
  loop.SetOperatorCommand(command);
  for (int k = 0; k < 10; ++k) ASSERT_TRUE(loop.Step().ok);
  EXPECT_EQ(loop.recorder().sample(19).cmd_vx, 0.3);
  EXPECT_EQ(loop.recorder().sample(19).cmd_yaw_rate, -0.5);
  EXPECT_EQ(loop.operator_command().gait, gait::GaitId::kWalk);

  // the script alone: at t = 2 s it is halfway up its ramp
  ClosedLoop scripted(Load("walk.yaml"));
  for (int k = 0; k < 2000; ++k) ASSERT_TRUE(scripted.Step().ok);
  EXPECT_NEAR(scripted.recorder().sample(1999).cmd_vx, 0.3, 1e-3);
}

TEST(ClosedLoopTest, NoRecordsWhenRecordIsOff) {
  ClosedLoopOptions options;
  options.record = false;
  options.log_path = TempLog("off");
  ClosedLoop loop(Load("fixtures/stand_pd.yaml"), options);
  for (int k = 0; k < 20; ++k) ASSERT_TRUE(loop.Step().ok);
  EXPECT_EQ(loop.recorder().num_samples(), 0);
  EXPECT_FALSE(loop.log().is_open());
  EXPECT_FALSE(fs::exists(options.log_path));
}

TEST(ClosedLoopTest, GroundTruthSourceNeedsASimulator) {
  robot::GroundTruth truth;
  truth.valid = false;  // no simulator behind it
  estimation::GroundTruthSource source(&truth);
  const robot::Sensors sensors;
  estimation::BaseState base;
  EXPECT_FALSE(source.Update(sensors, {}, &base));
  EXPECT_NE(std::string(source.failure()).find("ground truth"), std::string::npos);
  truth.valid = true;
  truth.p_WB = Vec3(1.0, 2.0, 0.6);
  truth.w_B = Vec3(0.0, 0.0, 0.5);
  EXPECT_TRUE(source.Update(sensors, {}, &base));
  EXPECT_EQ(base.p_WB, Vec3(1.0, 2.0, 0.6));
  EXPECT_EQ(base.w_W, Vec3(0.0, 0.0, 0.5));
}

TEST(ClosedLoopTest, TheScenariosRunOnTheEstimatorByDefault) {
  RunConfig config = Load("stand.yaml");
  EXPECT_EQ(config.scenario.control.state_source, estimation::StateSourceKind::kEstimator);
  ClosedLoop loop(config);
  EXPECT_NE(dynamic_cast<estimation::EstimatorSource*>(&loop.state_source()), nullptr);
  config.scenario.control.state_source = estimation::StateSourceKind::kGroundTruth;
  ClosedLoop truth_loop(config);
  EXPECT_NE(dynamic_cast<estimation::GroundTruthSource*>(&truth_loop.state_source()), nullptr);
}

TEST(ClosedLoopTest, BadDumpFolderIsAConfigError) {
  ClosedLoopOptions options;
  options.dump_qp_dir = "/proc/hector_cannot_create_this";
  EXPECT_THROW(ClosedLoop(Load("stand.yaml"), options), ConfigError);
}

// the hand site of arm `arm` in the trunk frame B, from the plant's ground truth
Vec3 TrueHandInTrunk(const sim::MujocoPlant& plant, int arm) {
  const mjModel* m = plant.model();
  const mjData* d = plant.data();
  const int site = mj_name2id(m, mjOBJ_SITE, arm == kLeft ? "left_hand" : "right_hand");
  const int trunk = mj_name2id(m, mjOBJ_BODY, "trunk");
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R_WB(d->xmat + 9 * trunk);
  const Vec3 p_WE(d->site_xpos[3 * site], d->site_xpos[3 * site + 1], d->site_xpos[3 * site + 2]);
  const Vec3 p_WB(d->xpos[3 * trunk], d->xpos[3 * trunk + 1], d->xpos[3 * trunk + 2]);
  return R_WB.transpose() * (p_WE - p_WB);
}

TEST(ClosedLoopTest, HandsTrackScriptedTargetsInTheTrunkFrameWithinTorqueLimits) {
  // balancing on the MPC, the left hand reaches forward and up over 0.6 s, the right one
  // forward and in; judged on the plant's hand sites
  RunConfig config = Load("stand.yaml");
  ClosedLoop probe(config);
  const control::ArmController* arms = probe.controller()->arms();
  ASSERT_NE(arms, nullptr);
  std::array<Vec3, kNumArms> nominal;
  for (int arm = 0; arm < kNumArms; ++arm) {
    nominal[arm] = arms->HandPosition(arm, model::ArmJointsOf(probe.robot().q_nominal, arm));
  }
  const std::array<Vec3, kNumArms> goal = {nominal[kLeft] + Vec3(0.15, 0.0, 0.10),
                                           nominal[kRight] + Vec3(0.12, 0.04, 0.05)};
  for (int arm = 0; arm < kNumArms; ++arm) {
    ASSERT_LT((goal[arm] - arms->ShoulderPosition(arm)).norm(), arms->max_reach(arm));
  }
  CommandEntry entry;
  entry.t = 1.5;
  entry.ramp_s = 0.6;
  entry.hands.left = goal[kLeft];
  entry.hands.right = goal[kRight];
  config.scenario.control.commands.push_back(entry);
  ClosedLoop loop(config);
  const model::RobotModel& m = loop.robot();
  // the arm joints' dofs in the plant
  std::vector<int> arm_dofs;
  for (int j = kLegJointsTotal; j < m.num_joints(); ++j) {
    const model::ChainLink& link = m.arms[(j - kLegJointsTotal) / kArmJoints]
                                       .links[(j - kLegJointsTotal) % kArmJoints];
    const int jnt = mj_name2id(loop.plant().model(), mjOBJ_JOINT, link.joint_name.c_str());
    ASSERT_GE(jnt, 0);
    arm_dofs.push_back(loop.plant().model()->jnt_dofadr[jnt]);
  }
  double max_ramp_error = 0.0;
  double max_arm_torque_ratio = 0.0;
  std::int64_t ramp_allocations = 0;  // heap allocations of the ticks of the ramp
  for (int k = 0; k < 2700; ++k) {
    const bool in_ramp = loop.time() > 1.5 && loop.time() < 2.1;
    {
      test::AllocCounter counter;
      ASSERT_TRUE(loop.Step().ok);
      if (in_ramp) ramp_allocations += counter.count();
    }
    const double t = loop.time();
    // torque limits: the arm motors' torque in the plant never exceeds the peak torque
    for (int i = 0; i < static_cast<int>(arm_dofs.size()); ++i) {
      const double tau_max = model::JointLimitsOf(m, kLegJointsTotal + i).tau_max;
      const double tau = loop.plant().data()->qfrc_actuator[arm_dofs[i]];
      ASSERT_LE(std::abs(tau), tau_max * (1.0 + 1e-9)) << "arm joint " << i << " t " << t;
      max_arm_torque_ratio = std::max(max_arm_torque_ratio, std::abs(tau) / tau_max);
    }
    if (t > 1.5 && t < 2.1) {
      for (int arm = 0; arm < kNumArms; ++arm) {
        const HandTarget target = HandTargetAt(config.scenario.control.commands, arm,
                                               nominal[arm], t);
        max_ramp_error =
            std::max(max_ramp_error, (TrueHandInTrunk(loop.plant(), arm) - target.p_BE).norm());
      }
    }
  }
  for (int arm = 0; arm < kNumArms; ++arm) {
    const double final_error = (TrueHandInTrunk(loop.plant(), arm) - goal[arm]).norm();
    RecordProperty(arm == kLeft ? "final_error_left_m" : "final_error_right_m",
                   std::to_string(final_error));
    EXPECT_LT(final_error, 0.01) << "arm " << arm;
  }
  RecordProperty("max_ramp_error_m", std::to_string(max_ramp_error));
  RecordProperty("max_arm_torque_ratio", std::to_string(max_arm_torque_ratio));
  EXPECT_LT(max_ramp_error, 0.03);
  EXPECT_EQ(ramp_allocations, 0) << "heap allocations while the hands follow their ramps";
  EXPECT_EQ(loop.controller()->telemetry().hand_target_clamps, 0);
  EXPECT_GT(max_arm_torque_ratio, 0.0);  // the arms did work
  EXPECT_FALSE(loop.recorder().fell());
}

TEST(ClosedLoopTest, HandTargetsBeyondReachAreClampedOrRejected) {
  // a little beyond reach: clamped and counted, the hand ends on the reach sphere
  RunConfig config = Load("stand.yaml");
  ClosedLoop probe(config);
  const control::ArmController* arms = probe.controller()->arms();
  const Vec3 shoulder = arms->ShoulderPosition(kLeft);
  CommandEntry entry;
  entry.t = 1.2;
  entry.ramp_s = 0.5;
  entry.hands.left = shoulder + Vec3(arms->max_reach(kLeft) + 0.05, 0.0, 0.0);
  config.scenario.control.commands.push_back(entry);
  ClosedLoop loop(config);
  for (int k = 0; k < 2500; ++k) ASSERT_TRUE(loop.Step().ok);
  const control::ControllerTelemetry& tm = loop.controller()->telemetry();
  EXPECT_GT(tm.hand_target_clamps, 0);
  EXPECT_EQ(loop.ComputeMetrics().hand_target_clamps, tm.hand_target_clamps);
  EXPECT_NEAR((tm.p_BE_des[kLeft] - shoulder).norm(), arms->max_reach(kLeft), 1e-9);
  EXPECT_LT((TrueHandInTrunk(loop.plant(), kLeft) - tm.p_BE_des[kLeft]).norm(), 0.02);

  // far beyond: a ConfigError at setup naming the entry
  config.scenario.control.commands.back().hands.left =
      shoulder + Vec3(arms->max_reach(kLeft) + kMaxReachExcess + 0.1, 0.0, 0.0);
  try {
    ClosedLoop rejected(config);
    FAIL() << "no ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("hands.left"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hector::scenario

// One closed-loop control tick (SPEC sections 2, 10, 12; STYLE.md section 11: "the same tick
// or log row written in three places: one closed-loop step, used everywhere"). `hector run`
// and `hector suite` (through RunScenario), `hector drive`, bench/loop_bench.cc and, later,
// the viewer all step the robot through this class, so they run the same tick and write the
// same log.
//
// A ClosedLoop owns, for one run:
//   plant          sim::MujocoPlant at the scenario's initial state (terrain, disturbances)
//   state source   what the controller is given as the robot's state (estimation::StateSource:
//                  the estimator, or the plant's ground truth with control.state_source
//                  ground_truth)
//   controller     control::HectorController, or the PD stand fixture with use_fixture
//   command input  the scenario's command script, or an external operator command
//                  (SetOperatorCommand: hector drive's keyboard)
//   records        the metrics sample of every tick (MetricsRecorder, ground truth), the MPC
//                  update times, and the CSV log row every log_decimation ticks
// One Step() is: ReadSensors -> state source -> command -> controller Compute ->
// WriteCommand -> Advance -> metrics sample and log row of the state reached. Nothing in
// Step() allocates once the MPC has met its QP shapes (tested); the log is flushed when its
// buffer is half full and on every exit path (CloseLog).
//
// The log's columns are declared once, in closed_loop.cc (DeclareColumns), each name with its
// unit and frame (STYLE.md section 3), e.g. t_s, com_x_m, wz_B_radps, left_grf_z_N,
// left_grm_y_Nm (the measured contact moment about the foot point), mpc_left_Fz_N, push_fx_W_N, and per joint, by the model's joint names (model::JointOf),
// q_left_knee_rad, tau_cmd_left_knee_Nm (before saturation), tau_left_knee_Nm (applied).
// Controller columns (MPC, reference, FSM, external-force estimate) are NaN with the fixture.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "hector/control/stand_pd_controller.h"
#include "hector/control/hector_controller.h"
#include "hector/estimation/estimator_source.h"
#include "hector/estimation/state_source.h"
#include "hector/robot/ground_truth.h"
#include "hector/io/csv_log.h"
#include "hector/model/robot_model.h"
#include "hector/robot/robot_interface.h"
#include "hector/scenario/metrics.h"
#include "hector/scenario/run_config.h"
#include "hector/sim/mujoco_plant.h"

namespace hector::scenario {

/// Options of a closed loop.
struct ClosedLoopOptions {
  bool record = true;           // metrics sample every tick and the CSV log (with log_path)
  std::string log_path;         // CSV log file (log.csv); empty: no log
  int log_capacity_rows = io::CsvLog::kDefaultCapacityRows;  // rows buffered between flushes
  double max_duration_s = 0.0;  // s, capacity of the per-tick records; 0: scenario.duration_s
  std::string dump_qp_dir;      // --dump-qp: every MPC QP as qp_<tick>.txt; empty: none
};

/// What one tick did.
struct TickInfo {
  bool ok = true;            // false: the plant stopped or the state source gave no state
  double control_s = 0.0;    // s, wall time of the controller's (or fixture's) Compute()
  bool mpc_updated = false;  // the MPC ran an update in this tick
  double mpc_s = 0.0;        // s, that update's time (build + condense + solve)
};

/// The MPC updates of a run (product controller only).
struct MpcStats {
  std::int64_t updates = 0;   // update attempts
  std::int64_t failures = 0;  // failed solves (the controller held the shifted plan)
  double median_us = 0.0;     // time per update (build + condense + solve) [us]
  double p99_us = 0.0;
  double max_us = 0.0;
};

/// The MJCF file of a scenario's robot: model_file, or hector_<robot>.xml (a name in the
/// repository's models/ folder, sim::ModelPath).
std::string RobotModelFile(const ScenarioConfig& scenario);

/// Indices of the log's columns in a row (declared, with their names, in closed_loop.cc).
struct LogColumns;

/// One closed loop of a run (see the file comment). Not copyable.
class ClosedLoop {
 public:
  /// Builds the plant (robot form, terrain, disturbances, initial state, payload), the state
  /// source, the controller (or the PD fixture with use_fixture), the records and, with
  /// options.log_path, the log (header written). Throws ConfigError on bad input.
  explicit ClosedLoop(const RunConfig& config, const ClosedLoopOptions& options = {});
  ~ClosedLoop();
  ClosedLoop(const ClosedLoop&) = delete;
  ClosedLoop& operator=(const ClosedLoop&) = delete;

  /// From now on the operator command is `command` (until the next call) instead of the
  /// scenario's command script: the command input of `hector drive`. No heap allocation.
  void SetOperatorCommand(const control::OperatorCommand& command);

  /// One control tick (see the file comment). Returns ok false when the plant stopped or the
  /// state source gave no state (stop_reason() says which). Runtime errors of the plant
  /// (sim::MujocoError) propagate; the records keep everything up to the last whole tick.
  TickInfo Step();

  /// Writes the buffered log rows and closes the log (no-op without a log; idempotent). Call
  /// it on every exit path of a run; the destructor does it too.
  void CloseLog() noexcept;

  /// Metrics over the recorded ticks (MetricsRecorder::Finish).
  ScenarioMetrics ComputeMetrics() const { return recorder_.Finish(); }
  /// The MPC updates so far (zeros with the fixture); sorts a copy of the update times.
  MpcStats ComputeMpcStats() const;

  const RunConfig& config() const { return config_; }
  sim::MujocoPlant& plant() { return *plant_; }
  const sim::MujocoPlant& plant() const { return *plant_; }
  /// The robot model of the plant (and of the controller).
  const model::RobotModel& robot() const { return plant_->robot_model(); }
  /// The product controller; nullptr with use_fixture.
  control::HectorController* controller() { return controller_.get(); }
  const control::HectorController* controller() const { return controller_.get(); }
  estimation::StateSource& state_source() { return *state_source_; }
  /// The trunk state the controller was given in the last tick.
  const estimation::BaseState& base_state() const { return base_; }
  const MetricsRecorder& recorder() const { return recorder_; }
  /// The log (not open without a log path).
  const io::CsvLog& log() const { return log_; }
  /// The operator command of the last tick.
  const control::OperatorCommand& operator_command() const { return command_in_; }
  /// Control ticks stepped, simulated time [s] and the control period [s].
  std::int64_t tick() const { return tick_; }
  double time() const { return plant_->time(); }
  double dt() const { return plant_->control_period(); }
  /// Why the last Step() returned ok false (empty otherwise).
  const char* stop_reason() const { return stop_reason_; }

 private:
  // the command of the script at time t, as the controller takes it
  control::OperatorCommand ScriptCommand(double t) const;
  // metrics sample and log row of the state reached by this tick
  void Record();

  RunConfig config_;
  ClosedLoopOptions options_;
  std::unique_ptr<sim::MujocoPlant> plant_;
  std::unique_ptr<estimation::StateSource> state_source_;
  const estimation::EstimatorSource* estimator_ = nullptr;  // the source, when the estimator
  robot::GroundTruth truth_at_read_;  // the truth of this tick's sensors
  std::unique_ptr<control::StandPdController> fixture_;
  std::unique_ptr<control::HectorController> controller_;  // null with use_fixture
  JointVector peak_torque_ = JointVector::Ones();  // N m, the model's, for the metrics
  MetricsRecorder recorder_;
  io::CsvLog log_;
  std::unique_ptr<LogColumns> columns_;  // the log's column indices; null without a log
  std::vector<float> mpc_us_;         // us per MPC update, capacity fixed at setup

  robot::Sensors sensors_;
  estimation::BaseState base_;
  robot::JointCommand command_;
  control::OperatorCommand command_in_;
  bool external_command_ = false;
  std::int64_t tick_ = 0;
  std::int64_t mpc_updates_seen_ = 0;
  const char* stop_reason_ = "";
};

}  // namespace hector::scenario

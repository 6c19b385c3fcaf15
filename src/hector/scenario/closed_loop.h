// One closed-loop control tick (SPEC sections 2, 10, 12; STYLE.md section 11: "the same tick
// or log row written in three places: one closed-loop step, used everywhere"). `hector run`
// and `hector suite` (through RunScenario), `hector drive`, bench/loop_bench.cc and, later,
// the viewer all step the robot through this class, so they run the same tick and write the
// same log.
//
// A ClosedLoop is a PlantSide (plant, ground-truth metrics, log) and a ControlSide (state
// source, command input, controller) in one process; `hector robot-sim` and `hector control`
// run the same two halves on either side of the hardware link (docs/hw_link.md). It owns, for
// one run:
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
#include <span>
#include <string>
#include <vector>

#include "hector/control/stand_pd_controller.h"
#include "hector/control/hector_controller.h"
#include "hector/estimation/estimator_source.h"
#include "hector/gait/load_schedule.h"
#include "hector/estimation/state_source.h"
#include "hector/robot/ground_truth.h"
#include "hector/io/csv_log.h"
#include "hector/model/robot_model.h"
#include "hector/robot/robot_interface.h"
#include "hector/scenario/metrics.h"
#include "hector/scenario/run_config.h"
#include "hector/sim/mujoco_plant.h"

namespace hector::scenario {

/// Receives the log rows as they are written, e.g. live telemetry (hw/telemetry.h). Begin()
/// is called once at setup with the column names; OnRow() in the control tick with every
/// logged row (every scenario.log_decimation ticks) and must not allocate.
class LogRowSink {
 public:
  virtual ~LogRowSink() = default;
  virtual void Begin(const std::vector<std::string>& columns) = 0;
  virtual void OnRow(double t_s, std::span<const double> row) = 0;
};

/// Options of a closed loop.
struct ClosedLoopOptions {
  bool record = true;           // metrics sample every tick and the CSV log (with log_path)
  std::string log_path;         // CSV log file (log.csv); empty: no log
  int log_capacity_rows = io::CsvLog::kDefaultCapacityRows;  // rows buffered between flushes
  double max_duration_s = 0.0;  // s, capacity of the per-tick records; 0: scenario.duration_s
  std::string dump_qp_dir;      // --dump-qp: every MPC QP as qp_<tick>.txt; empty: none
  LogRowSink* row_sink = nullptr;  // also gets every log row (needs the log); not owned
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

/// The robot's pose at the start of a run, as the state source starts from it (the start
/// frame on hardware): the scenario's keyframe, offset and heading.
struct InitialPose {
  double time = 0.0;                // s
  Vec3 p_WB = Vec3::Zero();         // m, trunk origin in W
  Vec4 quat_WB = Vec4(1, 0, 0, 0);  // (w, x, y, z)
  JointVector q = JointVector::Zero();  // rad
};

/// The scenario's plant at its initial state: robot form, terrain, disturbances, keyframe,
/// offset and heading (the plant of ClosedLoop and of `hector robot-sim`). Throws ConfigError.
std::unique_ptr<sim::MujocoPlant> BuildScenarioPlant(const RunConfig& config);
/// The pose a plant is in now, as an InitialPose (the plant's ground truth).
InitialPose PoseOf(const sim::MujocoPlant& plant);
/// The scenario's command script at time t [s], as the controller takes it.
control::OperatorCommand ScriptCommand(const ScenarioConfig& scenario, double t);

/// The script's hand targets at time t [s] (command_script.h) as the controller takes them,
/// a hand not named yet at p_nominal_B (the nominal hand positions, B).
control::ArmCommand ScriptArmCommand(const ScenarioConfig& scenario,
                                     const std::array<Vec3, kNumArms>& p_nominal_B, double t);
/// Throws ConfigError(file, "control.commands[i].hands.<side>") when a scripted hand target
/// is clearly out of reach (more than kMaxReachExcess beyond `arms`' reach sphere) or names
/// hands on a robot without arms (`arms` null).
void ValidateHandTargets(const std::vector<CommandEntry>& entries,
                         const control::ArmController* arms, const std::string& file);
/// Distance [m] beyond the reach sphere at which a hand target is a ConfigError (closer ones
/// are clamped onto it at run time and counted).
inline constexpr double kMaxReachExcess = 0.15;

/// The controller's half of a tick (SPEC section 2): state source -> command input ->
/// controller (or the PD fixture) -> joint command. The same object runs in ClosedLoop
/// (in-process, next to the plant) and in `hector control` (across the hardware link, no
/// ground truth). Compute() does not allocate once the MPC has met its QP shapes.
class ControlSide {
 public:
  /// Builds the state source (starting at `pose`), the controller on `robot` and the MPC
  /// records. truth: the plant's ground truth, read by control.state_source ground_truth
  /// (nullptr across a link: that source is then a ConfigError). Throws ConfigError.
  ControlSide(const RunConfig& config, const model::RobotModel& robot, double control_period,
              const InitialPose& pose, const robot::GroundTruth* truth,
              const ClosedLoopOptions& options);
  ~ControlSide();
  ControlSide(const ControlSide&) = delete;
  ControlSide& operator=(const ControlSide&) = delete;

  /// From now on the operator command is `command` instead of the scenario's script.
  void SetOperatorCommand(const control::OperatorCommand& command);
  /// One controller tick on `sensors`: fills *command and the control fields of *info;
  /// returns false when the state source gave no state (stop_reason() says why).
  bool Compute(const robot::Sensors& sensors, robot::JointCommand* command, TickInfo* info);
  /// Restarts the state source at `pose` (a robot put back at its start pose).
  void ResetStateSource(const InitialPose& pose);

  /// The MPC updates so far (zeros with the fixture).
  MpcStats ComputeMpcStats() const;
  control::HectorController* controller() { return controller_.get(); }
  const control::HectorController* controller() const { return controller_.get(); }
  estimation::StateSource& state_source() { return *state_source_; }
  /// The estimator, when it is the state source (nullptr otherwise).
  const estimation::EstimatorSource* estimator() const { return estimator_; }
  const estimation::BaseState& base_state() const { return base_; }
  const control::OperatorCommand& operator_command() const { return command_in_; }
  const char* stop_reason() const { return stop_reason_; }

 private:
  RunConfig config_;
  std::unique_ptr<estimation::StateSource> state_source_;
  estimation::EstimatorSource* estimator_ = nullptr;
  std::unique_ptr<control::StandPdController> fixture_;
  std::unique_ptr<control::HectorController> controller_;  // null with use_fixture
  std::vector<float> mpc_us_;  // us per MPC update, capacity fixed at setup
  estimation::BaseState base_;
  control::OperatorCommand command_in_;
  bool external_command_ = false;
  std::array<Vec3, kNumArms> hand_nominal_B_{Vec3::Zero(), Vec3::Zero()};  // m, B
  std::int64_t mpc_updates_seen_ = 0;
  const char* stop_reason_ = "";
};

/// The plant's half of a tick: command in -> plant Advance -> metrics sample and log row of
/// the state reached (ground truth). The same object runs in ClosedLoop and in
/// `hector robot-sim`, so both judge and log a run alike.
class PlantSide {
 public:
  /// Builds the scenario's plant (BuildScenarioPlant), the records and, with
  /// options.log_path, the log (header written). Throws ConfigError.
  PlantSide(const RunConfig& config, const ClosedLoopOptions& options);
  ~PlantSide();
  PlantSide(const PlantSide&) = delete;
  PlantSide& operator=(const PlantSide&) = delete;

  /// Reads the sensors of this tick and keeps the truth they were read at.
  void ReadSensors(robot::Sensors* sensors);
  /// Applies `command`, advances one tick and records the state reached. command_in: the
  /// operator command of the tick (metrics); control: the controller side when in the same
  /// process (its telemetry and estimate in the log and metrics), else nullptr (NaN
  /// columns). Returns false when the plant stopped.
  bool Advance(const robot::JointCommand& command, const control::OperatorCommand& command_in,
               const ControlSide* control);
  /// Writes the buffered log rows and closes the log (idempotent).
  void CloseLog() noexcept;

  /// The recorder's metrics plus the payloads' outcomes (sim/payload.h) read from the plant,
  /// with each picked payload's grasp offset and ground force rise
  /// (MetricsRecorder::GroundForceRise at its entry's t_pick and t_drop).
  ScenarioMetrics ComputeMetrics() const;
  const RunConfig& config() const { return config_; }
  sim::MujocoPlant& plant() { return *plant_; }
  const sim::MujocoPlant& plant() const { return *plant_; }
  const MetricsRecorder& recorder() const { return recorder_; }
  const io::CsvLog& log() const { return log_; }
  /// The sensors of the last ReadSensors().
  const robot::Sensors& sensors() const { return sensors_; }
  std::int64_t tick() const { return tick_; }

 private:
  void Record(const control::OperatorCommand& command_in, const ControlSide* control);

  RunConfig config_;
  ClosedLoopOptions options_;
  std::unique_ptr<sim::MujocoPlant> plant_;
  robot::GroundTruth truth_at_read_;  // the truth of this tick's sensors
  robot::Sensors sensors_;
  JointVector peak_torque_ = JointVector::Ones();  // N m, the model's, for the metrics
  MetricsRecorder recorder_;
  io::CsvLog log_;
  std::unique_ptr<LogColumns> columns_;  // the log's column indices; null without a log
  // the scenario's load schedule (payloads[]) as the controller uses it in scenario mode,
  // logged beside the plant's and the estimated mass; the hand sites (-1: no arms)
  gait::LoadSchedule load_schedule_;
  std::array<int, kNumArms> hand_sites_{-1, -1};
  std::int64_t tick_ = 0;
};

/// One closed loop of a run (see the file comment): a PlantSide and a ControlSide in one
/// process. Not copyable.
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
  void SetOperatorCommand(const control::OperatorCommand& command) {
    control_->SetOperatorCommand(command);
  }

  /// One control tick (see the file comment). Returns ok false when the plant stopped or the
  /// state source gave no state (stop_reason() says which). Runtime errors of the plant
  /// (sim::MujocoError) propagate; the records keep everything up to the last whole tick.
  TickInfo Step();

  /// Writes the buffered log rows and closes the log (no-op without a log; idempotent). Call
  /// it on every exit path of a run; the destructor does it too.
  void CloseLog() noexcept { plant_side_->CloseLog(); }

  /// Metrics over the recorded ticks (MetricsRecorder::Finish), the payloads' outcomes and
  /// the controller's hand target clamps.
  ScenarioMetrics ComputeMetrics() const {
    ScenarioMetrics metrics = plant_side_->ComputeMetrics();
    if (controller() != nullptr) {
      metrics.hand_target_clamps = controller()->telemetry().hand_target_clamps;
    }
    return metrics;
  }
  /// The MPC updates so far (zeros with the fixture); sorts a copy of the update times.
  MpcStats ComputeMpcStats() const { return control_->ComputeMpcStats(); }

  const RunConfig& config() const { return config_; }
  sim::MujocoPlant& plant() { return plant_side_->plant(); }
  const sim::MujocoPlant& plant() const { return plant_side_->plant(); }
  /// The robot model of the plant (and of the controller).
  const model::RobotModel& robot() const { return plant().robot_model(); }
  /// The product controller; nullptr with use_fixture.
  control::HectorController* controller() { return control_->controller(); }
  const control::HectorController* controller() const { return control_->controller(); }
  estimation::StateSource& state_source() { return control_->state_source(); }
  /// The trunk state the controller was given in the last tick.
  const estimation::BaseState& base_state() const { return control_->base_state(); }
  const MetricsRecorder& recorder() const { return plant_side_->recorder(); }
  /// The log (not open without a log path).
  const io::CsvLog& log() const { return plant_side_->log(); }
  /// The operator command of the last tick.
  const control::OperatorCommand& operator_command() const {
    return control_->operator_command();
  }
  /// Control ticks stepped, simulated time [s] and the control period [s].
  std::int64_t tick() const { return plant_side_->tick(); }
  double time() const { return plant().time(); }
  double dt() const { return plant().control_period(); }
  /// Why the last Step() returned ok false (empty otherwise).
  const char* stop_reason() const { return stop_reason_; }

 private:
  RunConfig config_;
  std::unique_ptr<PlantSide> plant_side_;
  std::unique_ptr<ControlSide> control_;
  robot::Sensors sensors_;
  robot::JointCommand command_;
  const char* stop_reason_ = "";
};

}  // namespace hector::scenario

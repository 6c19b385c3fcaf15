#include "hector/scenario/runner.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "hector/common/error.h"
#include "hector/common/rotation.h"
#include "hector/control/stand_pd_controller.h"
#include "hector/control/hector_controller.h"
#include "hector/gait/gait_scheduler.h"
#include "hector/io/config_io.h"
#include "hector/io/csv_log.h"
#include "hector/io/json_writer.h"
#include "hector/model/robot_model.h"
#include "hector/scenario/command_script.h"
#include "hector/scenario/plots.h"
#include "hector/sim/model_loader.h"
#include "hector/sim/mujoco_plant.h"
#include "hector/sim/terrain.h"

namespace hector::scenario {
namespace fs = std::filesystem;
namespace {

// Set by SIGINT/SIGTERM while a run is active. A signal handler can reach nothing else, so
// this is the one piece of file-scope mutable state here.
std::atomic<bool> g_stop_requested{false};

void OnSignal(int) { g_stop_requested.store(true); }

// Installs the handlers for the lifetime of a run and restores the previous ones.
class SignalScope {
 public:
  SignalScope() {
    g_stop_requested.store(false);
    struct sigaction sa {};
    sa.sa_handler = OnSignal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
  }
  ~SignalScope() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
};

std::vector<sim::Disturbance> ToPlantDisturbances(const std::vector<DisturbanceConfig>& in) {
  std::vector<sim::Disturbance> out;
  for (const DisturbanceConfig& d : in) {
    sim::Disturbance p;
    p.start = d.t;
    p.duration = d.duration;
    p.body = d.body;
    p.force_W = d.force;
    p.torque_W = d.torque;
    out.push_back(p);
  }
  return out;
}

std::string DefaultConfigDir() { return (fs::path(HECTOR_SOURCE_DIR) / "config").string(); }

// one file per section: a missing file is an error, never silently the built-in values
template <typename T>
void LoadDefaults(const fs::path& dir, const char* file, T* section) {
  const fs::path path = dir / file;
  if (!fs::is_regular_file(path)) {
    throw ConfigError(path.string(), 0, "",
                      "default config file missing (a config folder holds sim.yaml, "
                      "fixture.yaml, controller.yaml, mpc.yaml, gains.yaml and gaits.yaml)");
  }
  io::ReadOptions options;
  options.check_required = false;
  io::LoadYamlFile(path.string(), section, options);
}

// Log columns, declared once; indices kept for the loop.
struct LogColumns {
  int t, com, com_v, trunk, rpy, w_B, foot[kNumLegs], contact[kNumLegs], grf[kNumLegs], cmd;
  int q, qd, tau_cmd, tau;
  int com_ref, com_ref_v, yaw_ref, yaw_rate_W, mpc_F[kNumLegs], mpc_M[kNumLegs], mpc_us, fsm,
      stance[kNumLegs], saturated, f_ext, m_ext, f_ext_used, push, L_legs, L_plan, m_legs;
};

LogColumns DeclareColumns(io::CsvLog* log, int num_joints) {
  LogColumns c{};
  c.t = log->AddColumn("t_s");
  c.com = log->AddColumns({"com_x_m", "com_y_m", "com_z_m"});
  c.com_v = log->AddColumns({"com_vx_mps", "com_vy_mps", "com_vz_mps"});
  c.trunk = log->AddColumns({"trunk_x_m", "trunk_y_m", "trunk_z_m"});
  c.rpy = log->AddColumns({"roll_rad", "pitch_rad", "yaw_rad"});
  c.w_B = log->AddColumns({"wx_B_radps", "wy_B_radps", "wz_B_radps"});
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const std::string s = leg == kLeft ? "left" : "right";
    c.foot[leg] = log->AddColumns({s + "_foot_x_m", s + "_foot_y_m", s + "_foot_z_m"});
    c.contact[leg] = log->AddColumn(s + "_contact");
    c.grf[leg] = log->AddColumns({s + "_grf_x_N", s + "_grf_y_N", s + "_grf_z_N"});
  }
  c.cmd = log->AddColumns({"cmd_vx_mps", "cmd_vy_mps", "cmd_yaw_rate_radps"});
  c.com_ref = log->AddColumns({"com_ref_x_m", "com_ref_y_m", "com_ref_z_m"});
  c.com_ref_v = log->AddColumns({"com_ref_vx_mps", "com_ref_vy_mps", "com_ref_vz_mps"});
  c.yaw_ref = log->AddColumn("yaw_ref_rad");
  c.yaw_rate_W = log->AddColumn("yaw_rate_W_radps");
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const std::string s = leg == kLeft ? "mpc_left_" : "mpc_right_";
    c.mpc_F[leg] = log->AddColumns({s + "Fx_N", s + "Fy_N", s + "Fz_N"});
    c.mpc_M[leg] = log->AddColumns({s + "Mx_Nm", s + "My_Nm", s + "Mz_Nm"});
    c.stance[leg] = log->AddColumn(leg == kLeft ? "left_stance" : "right_stance");
  }
  c.mpc_us = log->AddColumn("mpc_solve_us");
  c.fsm = log->AddColumn("fsm_state");
  c.saturated = log->AddColumn("saturated_joints");
  c.push = log->AddColumns({"push_fx_W_N", "push_fy_W_N", "push_fz_W_N"});
  c.f_ext = log->AddColumns({"ext_fx_W_N", "ext_fy_W_N", "ext_fz_W_N"});
  c.m_ext = log->AddColumns({"ext_mx_W_Nm", "ext_my_W_Nm", "ext_mz_W_Nm"});
  c.f_ext_used = log->AddColumn("ext_wrench_used");
  c.L_legs = log->AddColumns({"legs_Lx_W_Nms", "legs_Ly_W_Nms", "legs_Lz_W_Nms"});
  c.L_plan = log->AddColumns({"legs_plan_Lx_W_Nms", "legs_plan_Ly_W_Nms", "legs_plan_Lz_W_Nms"});
  c.m_legs = log->AddColumns({"legs_mx_W_Nm", "legs_my_W_Nm", "legs_mz_W_Nm"});
  std::vector<std::string> names;
  for (int j = 0; j < num_joints; ++j) names.push_back(std::string("q_") + sim::kJointNames[j] + "_rad");
  c.q = log->AddColumns(names);
  names.clear();
  for (int j = 0; j < num_joints; ++j) names.push_back(std::string("qd_") + sim::kJointNames[j] + "_radps");
  c.qd = log->AddColumns(names);
  names.clear();
  for (int j = 0; j < num_joints; ++j) names.push_back(std::string("tau_cmd_") + sim::kJointNames[j] + "_Nm");
  c.tau_cmd = log->AddColumns(names);
  names.clear();
  for (int j = 0; j < num_joints; ++j) names.push_back(std::string("tau_") + sim::kJointNames[j] + "_Nm");
  c.tau = log->AddColumns(names);
  return c;
}

void Put3(std::span<double> row, int at, const Vec3& v) {
  row[at] = v.x();
  row[at + 1] = v.y();
  row[at + 2] = v.z();
}

void WriteMetricsJson(const RunConfig& config, const RunResult& r, const std::string& path) {
  io::JsonWriter json;
  json.BeginObject();
  json.Key("scenario").Value(config.scenario.name);
  json.Key("description").Value(config.scenario.description);
  json.Key("robot").Value(EnumToName(config.scenario.robot));
  json.Key("passed").Value(r.passed);
  json.Key("interrupted").Value(r.interrupted);
  json.Key("error").Value(r.error);
  if (r.error) json.Key("error_message").Value(r.error_message);
  const ScenarioMetrics& m = r.metrics;
  json.Key("metrics").BeginObject();
  json.Key("duration_s").Value(m.duration);
  json.Key("fell").Value(m.fell);
  json.Key("fall_time_s").Value(m.fall_time);
  json.Key("fall_reason").Value(m.fall_reason);
  json.Key("max_com_drift_m").Value(m.max_com_drift);
  json.Key("max_recovery_error_m").Value(m.max_recovery_error);
  json.Key("max_foot_slip_m").Value(m.max_foot_slip);
  json.Key("mean_speed_mps").Value(m.mean_speed);
  json.Key("mean_commanded_speed_mps").Value(m.mean_commanded_speed);
  json.Key("max_lateral_drift_m").Value(m.max_lateral_drift);
  json.Key("max_heading_error_rad").Value(m.max_heading_error);
  json.Key("max_yaw_rate_rmse_radps").Value(m.max_yaw_rate_rmse);
  json.Key("yaw_rate_rmse_per_hold_radps").Value(std::span<const double>(m.yaw_rate_rmse_per_hold));
  json.Key("max_torque_fraction").Value(m.max_torque_fraction);
  json.Key("saturation_fraction").Value(m.saturation_fraction);
  json.Key("max_trunk_x_m").Value(m.max_x);
  json.Key("final_trunk_height_m").Value(m.final_height);
  json.EndObject();
  json.Key("criteria").BeginArray();
  for (const CriterionResult& c : r.verdict.criteria) {
    json.BeginObject();
    json.Key("name").Value(c.name);
    json.Key("value").Value(c.value);
    json.Key("threshold").Value(c.threshold);
    json.Key("passed").Value(c.passed);
    json.EndObject();
  }
  json.EndArray();
  json.Key("mpc").BeginObject();
  json.Key("updates").Value(static_cast<double>(r.mpc_updates));
  json.Key("failures").Value(static_cast<double>(r.mpc_failures));
  json.Key("median_us").Value(r.mpc_median_us);
  json.Key("p99_us").Value(r.mpc_p99_us);
  json.Key("max_us").Value(r.mpc_max_us);
  json.EndObject();
  json.Key("wall_time_s").Value(r.wall_time_s);
  json.Key("realtime_factor").Value(r.realtime_factor);
  json.Key("log").Value(r.log_path);
  json.EndObject();
  json.WriteFile(path);
}

}  // namespace

MetricsSample GroundTruthSample(const sim::MujocoPlant& plant, const JointVector& peak_torque) {
  const robot::GroundTruth& truth = plant.ground_truth();
  const sim::TorqueRecord& torques = plant.torque_record();
  const Mat3 R_WB = RotationFromQuat(truth.quat_WB(0), truth.quat_WB(1), truth.quat_WB(2),
                                     truth.quat_WB(3));
  const Vec3 rpy = EulerZyxFromRotation(R_WB);
  MetricsSample s;
  s.t = plant.time();
  s.p_WC = truth.p_WC;
  s.p_WB = truth.p_WB;
  s.roll = rpy.x();
  s.pitch = rpy.y();
  s.yaw = rpy.z();
  s.yaw_rate_W = (R_WB * truth.w_B).z();
  s.p_WF = truth.p_WF;
  s.contact = truth.foot_contact;
  for (int j = 0; j < plant.num_joints(); ++j) {
    s.max_torque_fraction =
        std::max(s.max_torque_fraction, torques.commanded_max_abs(j) / peak_torque(j));
  }
  s.saturated = torques.num_saturated() > 0;
  return s;
}

RunConfig LoadDefaultConfig(const std::string& config_dir) {
  RunConfig config;
  const fs::path dir = config_dir.empty() ? DefaultConfigDir() : config_dir;
  if (!fs::is_directory(dir)) {
    throw ConfigError(dir.string(), 0, "--config-dir", "no such folder");
  }
  LoadDefaults(dir, "sim.yaml", &config.sim);
  LoadDefaults(dir, "fixture.yaml", &config.fixture);
  LoadDefaults(dir, "controller.yaml", &config.controller);
  LoadDefaults(dir, "mpc.yaml", &config.mpc);
  LoadDefaults(dir, "gains.yaml", &config.gains);
  LoadDefaults(dir, "gaits.yaml", &config.gaits);
  return config;
}

RunConfig LoadRunConfig(const std::string& scenario_path, const LoadOptions& options) {
  RunConfig config = LoadDefaultConfig(options.config_dir);
  io::LoadYamlFile(scenario_path, &config);
  io::ApplyOverrides(options.overrides, &config);
  ValidateCommandScript(config.scenario.control.commands, scenario_path);
  return config;
}

ClosedLoop BuildClosedLoop(const RunConfig& config) {
  const ScenarioConfig& sc = config.scenario;
  ClosedLoop loop;
  // plant: robot form + terrain scene; the scenario seed drives noise when it is set
  sim::SimConfig sim_config = config.sim;
  if (sc.seed != 0) sim_config.seed = sc.seed;
  const std::string robot_file =
      sc.model_file.empty() ? "hector_" + std::string(EnumToName(sc.robot)) + ".xml"
                            : sc.model_file;
  loop.plant = std::make_unique<sim::MujocoPlant>(sim::BuildScene(sc.terrain, robot_file),
                                                  sim_config);
  sim::MujocoPlant& plant = *loop.plant;
  // the controller's model comes from the robot MJCF itself (the scene adds terrain only)
  const std::string robot_path = fs::path(robot_file).is_absolute()
                                     ? robot_file
                                     : sim::ModelPath(robot_file);
  loop.robot = sim::LoadRobotModel(robot_path);
  plant.SetDisturbances(ToPlantDisturbances(sc.disturbances));

  // initial state: keyframe, then the offset and heading
  plant.Reset(std::string(EnumToName(sc.initial.keyframe)));
  if (sc.initial.position.norm() > 0.0 || sc.initial.yaw != 0.0) {
    const robot::GroundTruth& t0 = plant.ground_truth();
    const Quat q_yaw(Eigen::AngleAxisd(sc.initial.yaw, Vec3::UnitZ()));
    const Quat q0(t0.quat_WB(0), t0.quat_WB(1), t0.quat_WB(2), t0.quat_WB(3));
    const Quat q = q_yaw * q0;
    plant.Reset(plant.true_q(), t0.p_WB + sc.initial.position, Vec4(q.w(), q.x(), q.y(), q.z()));
  }
  loop.fixture = std::make_unique<control::StandPdController>(loop.robot.q_nominal,
                                                              plant.num_joints(), config.fixture);
  if (!config.use_fixture) {
    control::ControllerConfig controller_config = config.controller;
    controller_config.state_source = sc.control.state_source;
    loop.controller = std::make_unique<control::HectorController>();
    loop.controller->Setup(loop.robot, controller_config, config.mpc, config.gains,
                           config.gaits, plant.control_period());
    if (!sc.payloads.empty()) {
      const PayloadConfig& p = sc.payloads.front();
      control::PayloadState payload;
      payload.schedule.pick_time = p.t_pick;
      payload.schedule.drop_time = p.t_drop;
      payload.schedule.mass = p.mass;
      payload.r_o_B = p.r_o;
      loop.controller->SetPayload(payload);
    }
  }
  return loop;
}

RunResult RunScenario(const RunConfig& config, const RunOptions& options) {
  const ScenarioConfig& sc = config.scenario;
  RunResult result;
  const fs::path out = options.out_dir.empty() ? fs::path("out") / sc.name : fs::path(options.out_dir);
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw ConfigError(out.string(), 0, "--out", "cannot create folder: " + ec.message());
  result.log_path = (out / "log.csv").string();
  result.metrics_path = (out / "metrics.json").string();
  io::SaveYamlFile((out / "config.yaml").string(), config);

  ClosedLoop loop = BuildClosedLoop(config);
  sim::MujocoPlant& plant = *loop.plant;
  const model::RobotModel& robot = loop.robot;
  control::StandPdController& fixture = *loop.fixture;
  control::HectorController* controller = loop.controller.get();
  if (controller != nullptr && !options.dump_qp_dir.empty()) {
    fs::create_directories(options.dump_qp_dir, ec);
    if (ec) {
      throw ConfigError(options.dump_qp_dir, 0, "--dump-qp", "cannot create: " + ec.message());
    }
    controller->SetQpDumpFolder(options.dump_qp_dir);
  }
  const int nj = plant.num_joints();
  JointVector peak_torque = JointVector::Ones();
  for (int j = 0; j < nj; ++j) peak_torque(j) = model::JointLimitsOf(robot, j).tau_max;

  const double dt = plant.control_period();
  const auto ticks = static_cast<std::int64_t>(std::llround(sc.duration_s / dt));
  MetricsRecorder recorder(sc, static_cast<int>(ticks) + 1);
  io::CsvLog log;
  const LogColumns col = DeclareColumns(&log, nj);
  log.Open(result.log_path, 4096);

  robot::Sensors sensors;
  robot::JointCommand command;
  // MPC update times, one entry per update (at most one per tick)
  std::vector<float> mpc_us;
  if (controller != nullptr) mpc_us.reserve(static_cast<size_t>(ticks) + 1);
  std::int64_t mpc_updates_seen = 0;
  const auto wall_start = std::chrono::steady_clock::now();
  SignalScope signals;
  std::int64_t fall_tick = -1;
  try {
    for (std::int64_t tick = 0; tick < ticks; ++tick) {
      if (g_stop_requested.load()) {
        result.interrupted = true;
        break;
      }
      plant.ReadSensors(&sensors);
      const Command cmd = CommandAt(sc.control.commands, sensors.time);
      if (config.use_fixture) {
        fixture.Compute(sensors, &command);
      } else {
        control::OperatorCommand op;
        op.vx = cmd.vx;
        op.vy = cmd.vy;
        op.yaw_rate = cmd.yaw_rate;
        op.height = cmd.height;
        if (cmd.gait) op.gait = *cmd.gait;
        controller->SetCommand(op);
        controller->Compute(sensors, &command);
        const control::ControllerTelemetry& tm = controller->telemetry();
        if (tm.mpc_updates != mpc_updates_seen) {
          mpc_updates_seen = tm.mpc_updates;
          if (mpc_us.size() < mpc_us.capacity()) {
            mpc_us.push_back(static_cast<float>(tm.mpc_solve_s * 1e6));
          }
        }
      }
      plant.WriteCommand(command);
      if (!plant.Advance()) throw std::runtime_error("the plant stopped (simulation error)");

      // judge the state reached at the end of this tick, on ground truth
      const robot::GroundTruth& truth = plant.ground_truth();
      const sim::TorqueRecord& torques = plant.torque_record();
      MetricsSample s = GroundTruthSample(plant, peak_torque);
      const Vec3 rpy(s.roll, s.pitch, s.yaw);
      s.cmd_vx = cmd.vx;
      s.cmd_vy = cmd.vy;
      s.cmd_yaw_rate = cmd.yaw_rate;
      recorder.Record(s, truth);

      if (tick % sc.log_decimation == 0) {
        std::span<double> row = log.AppendRow();
        row[col.t] = s.t;
        Put3(row, col.com, truth.p_WC);
        Put3(row, col.com_v, truth.v_WC);
        Put3(row, col.trunk, truth.p_WB);
        Put3(row, col.rpy, rpy);
        Put3(row, col.w_B, truth.w_B);
        for (int leg = 0; leg < kNumLegs; ++leg) {
          Put3(row, col.foot[leg], truth.p_WF[leg]);
          row[col.contact[leg]] = truth.foot_contact[leg] ? 1.0 : 0.0;
          Put3(row, col.grf[leg], truth.contact_force_W[leg]);
        }
        row[col.cmd] = cmd.vx;
        row[col.cmd + 1] = cmd.vy;
        row[col.cmd + 2] = cmd.yaw_rate;
        if (!config.use_fixture) {
          const control::ControllerTelemetry& tm = controller->telemetry();
          Put3(row, col.com_ref, tm.p_ref_W);
          Put3(row, col.com_ref_v, tm.v_ref_W);
          row[col.yaw_ref] = tm.yaw_ref;
          for (int leg = 0; leg < kNumLegs; ++leg) {
            Put3(row, col.mpc_F[leg], tm.wrench_W.segment<3>(3 * leg));
            Put3(row, col.mpc_M[leg], tm.wrench_W.segment<3>(6 + 3 * leg));
            row[col.stance[leg]] = tm.stance[leg] ? 1.0 : 0.0;
          }
          row[col.mpc_us] = tm.mpc_solve_s * 1e6;
          row[col.fsm] = static_cast<double>(tm.state);
          Put3(row, col.f_ext, tm.f_ext_W);
          Put3(row, col.m_ext, tm.m_ext_W);
          row[col.f_ext_used] = tm.f_ext_used ? 1.0 : 0.0;
          Put3(row, col.L_legs, tm.L_legs_W);
          Put3(row, col.L_plan, tm.L_legs_plan_W);
          Put3(row, col.m_legs, tm.m_legs_W);
        }
        row[col.yaw_rate_W] = s.yaw_rate_W;
        row[col.saturated] = torques.num_saturated();
        Put3(row, col.push, plant.disturbance_force_W());
        const JointVector q = plant.true_q();
        const JointVector qd = plant.true_qd();
        for (int j = 0; j < nj; ++j) {
          row[col.q + j] = q(j);
          row[col.qd + j] = qd(j);
          row[col.tau_cmd + j] = torques.commanded(j);
          row[col.tau + j] = torques.applied(j);
        }
      }
      // keep file I/O out of the ticks: flush between them when half full
      if (log.buffered_rows() * 2 > log.capacity_rows()) log.Flush();

      // after a fall, record half a second more (to see it in the log), then stop
      if (recorder.fell() && fall_tick < 0) fall_tick = tick;
      if (fall_tick >= 0 && tick - fall_tick > static_cast<std::int64_t>(0.5 / dt)) break;
    }
  } catch (const std::exception& e) {
    result.error = true;
    result.error_message = e.what();
  }
  log.Flush();
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  result.wall_time_s = wall;
  result.realtime_factor = wall > 0 ? plant.time() / wall : 0.0;
  result.metrics = recorder.Finish();
  if (controller != nullptr) {
    result.mpc_updates = controller->telemetry().mpc_updates;
    result.mpc_failures = controller->telemetry().mpc_failures;
    if (!mpc_us.empty()) {
      std::sort(mpc_us.begin(), mpc_us.end());
      const auto at = [&](double q) {
        return static_cast<double>(mpc_us[static_cast<size_t>(q * (mpc_us.size() - 1) + 0.5)]);
      };
      result.mpc_median_us = at(0.5);
      result.mpc_p99_us = at(0.99);
      result.mpc_max_us = mpc_us.back();
    }
  }
  result.verdict = Judge(result.metrics, sc.pass);
  result.passed = result.verdict.passed && !result.error && !result.interrupted;
  log.Close();
  WriteMetricsJson(config, result, result.metrics_path);
  if (options.plots) {
    std::string plot_error;
    result.plots = WritePlots(out.string(), &plot_error);
    if (!plot_error.empty()) std::fprintf(stderr, "warning: plots: %s\n", plot_error.c_str());
  }
  return result;
}

}  // namespace hector::scenario

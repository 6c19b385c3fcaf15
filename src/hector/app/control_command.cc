#include "hector/app/control_command.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "hector/app/exit_code.h"
#include "hector/app/telemetry_sink.h"
#include "hector/common/error.h"
#include "hector/hw/robot_server.h"
#include "hector/hw/rt_loop.h"
#include "hector/hw/udp_robot.h"
#include "hector/io/json_writer.h"
#include "hector/scenario/closed_loop.h"
#include "hector/scenario/control_log.h"
#include "hector/scenario/runner.h"

namespace hector::app {
namespace {
namespace fs = std::filesystem;

struct ControlArgs {
  std::string robot;
  std::string scenario = std::string(HECTOR_SOURCE_DIR) + "/scenarios/stand.yaml";
  std::vector<std::string> overrides;
  std::string out_dir;
  bool lockstep = false;
  bool sched_fifo = false;
  bool lock_memory = false;
  double connect_timeout_s = 20.0;
  double state_timeout_s = 0.25;
  bool no_log = false;
  std::string telemetry;  // --telemetry udp://HOST:PORT; empty: none
  int telemetry_decimation = 1;
};


void Control(const ControlArgs& args) {
  scenario::LoadOptions load;
  load.overrides = args.overrides;
  const scenario::RunConfig config = scenario::LoadRunConfig(args.scenario, load);
  const scenario::ScenarioConfig& sc = config.scenario;
  const hw::UdpAddress address = hw::ParseUdpAddress(args.robot, "--robot");
  const fs::path out = args.out_dir.empty() ? fs::path("out") / (sc.name + "_control")
                                            : fs::path(args.out_dir);
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw ConfigError(out.string(), 0, "--out", "cannot create folder: " + ec.message());

  // the robot model from the scenario's MJCF and its start pose (the estimator's start
  // frame); the plant is loaded for these only and never stepped: no ground truth here
  model::RobotModel model;
  scenario::InitialPose pose;
  double dt = config.sim.control_period;
  {
    const std::unique_ptr<sim::MujocoPlant> description = scenario::BuildScenarioPlant(config);
    model = description->robot_model();
    pose = scenario::PoseOf(*description);
    dt = description->control_period();
  }
  scenario::ClosedLoopOptions options;
  options.max_duration_s = sc.duration_s;
  scenario::ControlSide control(config, model, dt, pose, nullptr, options);

  // the controller's log (log.csv in the output folder) and live telemetry of its rows
  std::unique_ptr<TelemetrySink> telemetry;
  if (!args.telemetry.empty()) {
    const hw::UdpAddress to = hw::ParseUdpAddress(args.telemetry, "--telemetry");
    if (args.telemetry_decimation < 1) {
      throw ConfigError("", 0, "--telemetry-decimation", "must be at least 1");
    }
    hw::TelemetryConfig tc;
    tc.enabled = true;
    tc.host = to.host;
    tc.port = to.port;
    tc.decimation = args.telemetry_decimation;
    telemetry = std::make_unique<TelemetrySink>(tc);
  }
  const std::string log_path = args.no_log ? std::string() : (out / "log.csv").string();
  std::unique_ptr<scenario::ControlLog> log;
  if (!log_path.empty() || telemetry != nullptr) {
    log = std::make_unique<scenario::ControlLog>(model, log_path, telemetry.get(),
                                                 std::max(1, sc.log_decimation));
  }

  hw::UdpRobotOptions robot_options;
  robot_options.lockstep = args.lockstep;
  robot_options.control_period = dt;
  robot_options.connect_timeout_s = args.connect_timeout_s;
  robot_options.state_timeout_s = args.state_timeout_s;
  robot_options.lost_after_s = std::max(5.0, 2.0 * args.state_timeout_s);
  hw::UdpRobot robot(address, robot_options);
  const auto ticks = static_cast<std::int64_t>(std::llround(sc.duration_s / dt));
  hw::RealTimeOptions rt;
  rt.period_s = dt;
  rt.sched_fifo = args.sched_fifo;
  rt.lock_memory = args.lock_memory;
  hw::RealTimeLoop loop(rt, args.lockstep ? 0 : ticks);
  for (const std::string& w : loop.Prepare()) std::fprintf(stderr, "warning: %s\n", w.c_str());
  if (!robot.Connect()) {
    throw ConfigError(args.robot, 0, "--robot", "no state from the robot within the timeout");
  }
  if (robot.num_joints() != model.num_joints()) {
    throw ConfigError(args.robot, 0, "--robot",
                      "the robot has " + std::to_string(robot.num_joints()) +
                          " joints, the scenario's model " + std::to_string(model.num_joints()));
  }
  std::printf("control: %s, %s, robot %s:%d, %d joints\n", sc.name.c_str(),
              args.lockstep ? "lockstep" : "real time", address.host.c_str(), address.port,
              robot.num_joints());
  std::fflush(stdout);

  // the controller's ticks: sensors -> ControlSide -> command, paced or in lockstep
  robot::Sensors sensors;
  robot::JointCommand command;
  std::int64_t done = 0, damping_ticks = 0;
  bool lost = false;
  const char* stop = "";
  const auto wall_start = std::chrono::steady_clock::now();
  if (!args.lockstep) loop.Start();
  for (std::int64_t tick = 0; tick < ticks; ++tick) {
    if (!args.lockstep) loop.WaitNextTick();
    robot.ReadSensors(&sensors);
    scenario::TickInfo info;
    if (!control.Compute(sensors, &command, &info)) {
      stop = control.stop_reason();
      break;
    }
    robot.WriteCommand(command);
    ++done;
    if (log != nullptr) {
      log->Append(sensors, control, command);
      // file writes right after the command went out, long before the buffer fills
      if (tick % 1000 == 999) log->Flush();
    }
    if (control.controller() != nullptr &&
        control.controller()->state() == control::FsmState::kDamping) {
      ++damping_ticks;
    }
    if (tick + 1 < ticks && !robot.Advance()) {
      lost = true;
      stop = "the robot went silent";
      break;
    }
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  if (log != nullptr) log->Flush();
  const hw::LoopTimingStats timing = loop.Stats();
  const scenario::MpcStats mpc = control.ComputeMpcStats();

  io::JsonWriter json;
  json.BeginObject();
  json.Key("scenario").Value(sc.name);
  json.Key("lockstep").Value(args.lockstep);
  json.Key("ticks").Value(done);
  json.Key("completed").Value(done == ticks);
  json.Key("stop_reason").Value(stop);
  json.Key("damping_ticks").Value(damping_ticks);
  json.Key("final_state")
      .Value(control.controller() != nullptr
                 ? std::string(control::FsmStateName(control.controller()->state()))
                 : std::string("fixture"));
  json.Key("wall_time_s").Value(wall);
  json.Key("loop_timing");
  hw::WriteLoopTimingJson(timing, &json);
  json.Key("state_link");
  hw::WriteLinkStatsJson(robot.stats(), &json);
  json.Key("robot_status");
  hw::WriteRobotStatusJson(robot.state().status, &json);
  json.Key("mpc");
  scenario::WriteMpcStatsJson(mpc, &json);
  json.EndObject();
  const std::string path = (out / "control_metrics.json").string();
  json.WriteFile(path);

  const hw::LinkStats& s = robot.stats();
  std::printf("control %s: %s after %lld of %lld ticks (%.2f s wall)%s%s\n", sc.name.c_str(),
              done == ticks ? "DONE" : "STOPPED", static_cast<long long>(done),
              static_cast<long long>(ticks), wall, *stop ? ": " : "", stop);
  std::printf("  states:  %llu accepted, %llu lost, %llu duplicated, %llu reordered, %llu late, "
              "%llu corrupted, %llu malformed\n",
              static_cast<unsigned long long>(s.accepted), static_cast<unsigned long long>(s.lost),
              static_cast<unsigned long long>(s.duplicated),
              static_cast<unsigned long long>(s.reordered),
              static_cast<unsigned long long>(s.late),
              static_cast<unsigned long long>(s.corrupted),
              static_cast<unsigned long long>(s.malformed));
  if (!args.lockstep) {
    std::printf("  loop:    period jitter median %.1f us, p99 %.1f us, max %.1f us; %lld "
                "overruns (%lld deadlines missed); SCHED_FIFO %s, mlockall %s\n",
                timing.jitter_median_us, timing.jitter_p99_us, timing.jitter_max_us,
                static_cast<long long>(timing.overruns),
                static_cast<long long>(timing.missed_deadlines), timing.sched_fifo ? "on" : "off",
                timing.memory_locked ? "on" : "off");
  }
  if (mpc.updates > 0) {
    std::printf("  mpc:     %lld updates, %lld failed, median %.0f us, p99 %.0f us, max %.0f us\n",
                static_cast<long long>(mpc.updates), static_cast<long long>(mpc.failures),
                mpc.median_us, mpc.p99_us, mpc.max_us);
  }
  std::printf("  metrics: %s\n", path.c_str());
  if (!log_path.empty()) std::printf("  log:     %s\n", log_path.c_str());
  std::fflush(stdout);
  SetExitCode(done == ticks && !lost ? 0 : 1);
}

}  // namespace

void AddControlCommand(CLI::App* app) {
  auto args = std::make_shared<ControlArgs>();
  CLI::App* cmd = app->add_subcommand(
      "control", "The controller (state estimator, state machine, MPC) against a robot over "
                 "the UDP link (docs/hw_link.md); the command script comes from the scenario; "
                 "writes log.csv (what the controller saw and sent) and control_metrics.json "
                 "(loop timing, packet statistics, MPC)");
  cmd->add_option("--robot", args->robot, "The robot: udp://HOST:PORT")->required();
  cmd->add_option("scenario", args->scenario, "Scenario YAML (default scenarios/stand.yaml)");
  cmd->add_flag("--lockstep", args->lockstep,
                "Wait for each state (with robot-sim --lockstep); default real time at 1 kHz");
  cmd->add_flag("--sched-fifo", args->sched_fifo,
                "Ask for SCHED_FIFO (a warning and the default scheduler when refused)");
  cmd->add_flag("--mlockall", args->lock_memory,
                "Lock the process memory (a warning when refused)");
  cmd->add_option("--connect-timeout-s", args->connect_timeout_s,
                  "Wall time to wait for the robot's first state (default 20)");
  cmd->add_option("--state-timeout-s", args->state_timeout_s,
                  "Lockstep: wall time to wait for each state before going on (default 0.25)");
  cmd->add_option("--set", args->overrides, "Override a key (repeatable)");
  cmd->add_option("--out", args->out_dir, "Output folder (default out/<scenario>_control)");
  cmd->add_flag("--no-log", args->no_log, "Do not write the controller's log.csv");
  cmd->add_option("--telemetry", args->telemetry,
                  "Stream the log's rows as JSON over UDP to udp://HOST:PORT (PlotJuggler)");
  cmd->add_option("--telemetry-decimation", args->telemetry_decimation,
                  "Stream every N-th row (default 1)");
  cmd->callback([args] { Control(*args); });
}

}  // namespace hector::app

#include "hector/app/robot_sim_command.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "hector/app/exit_code.h"
#include "hector/app/run_command.h"
#include "hector/common/error.h"
#include "hector/hw/robot_server.h"
#include "hector/hw/rt_loop.h"
#include "hector/io/config_io.h"
#include "hector/io/json_writer.h"
#include "hector/scenario/runner.h"

namespace hector::app {
namespace {
namespace fs = std::filesystem;

struct RobotSimArgs {
  std::string scenario = std::string(HECTOR_SOURCE_DIR) + "/scenarios/stand.yaml";
  std::vector<std::string> overrides;
  std::string out_dir;
  std::string host = "0.0.0.0";
  int port = 0;
  bool lockstep = false;
  double watchdog_s = 0.010;
  double command_timeout_s = 0.05;
  double connect_timeout_s = 60.0;
  bool quiet = false;
  bool sched_fifo = false;
  bool lock_memory = false;
};

void RobotSim(const RobotSimArgs& args) {
  scenario::LoadOptions load;
  load.overrides = args.overrides;
  const scenario::RunConfig config = scenario::LoadRunConfig(args.scenario, load);
  const scenario::ScenarioConfig& sc = config.scenario;
  if (args.watchdog_s < 0.001 || args.watchdog_s > 10.0) {
    throw ConfigError("--watchdog-s", 0, "watchdog-s", "must be in [0.001, 10] s");
  }
  const fs::path out = args.out_dir.empty() ? fs::path("out") / (sc.name + "_robot_sim")
                                            : fs::path(args.out_dir);
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw ConfigError(out.string(), 0, "--out", "cannot create folder: " + ec.message());
  scenario::RunResult result;
  result.log_path = (out / "log.csv").string();
  result.metrics_path = (out / "metrics.json").string();
  io::SaveYamlFile((out / "config.yaml").string(), config);

  scenario::ClosedLoopOptions loop_options;
  loop_options.log_path = result.log_path;
  scenario::PlantSide plant_side(config, loop_options);
  hw::UdpSocket socket(args.host, args.port);
  hw::RobotServerOptions options;
  options.lockstep = args.lockstep;
  options.command_timeout_s = args.command_timeout_s;
  options.safety.watchdog_s = args.watchdog_s;
  hw::RobotServer server(&plant_side, &socket, options);
  std::printf("robot-sim: %s, %s, listening on udp://%s:%d\n", sc.name.c_str(),
              args.lockstep ? "lockstep" : "real time", args.host.c_str(), socket.local_port());
  std::fflush(stdout);
  if (!server.WaitForController(args.connect_timeout_s)) {
    throw ConfigError("--robot", 0, "robot-sim", "no controller within the connect timeout");
  }

  // the scenario's ticks, paced at 1 kHz in real time; half a second more after a fall
  const double dt = plant_side.plant().control_period();
  const auto ticks = static_cast<std::int64_t>(std::llround(sc.duration_s / dt));
  const auto fall_ticks = static_cast<std::int64_t>(0.5 / dt);
  hw::RealTimeOptions rt;
  rt.period_s = dt;
  rt.sched_fifo = args.sched_fifo;
  rt.lock_memory = args.lock_memory;
  hw::RealTimeLoop loop(rt, args.lockstep ? 0 : ticks);
  for (const std::string& w : loop.Prepare()) std::fprintf(stderr, "warning: %s\n", w.c_str());
  std::int64_t fall_tick = -1;
  const auto wall_start = std::chrono::steady_clock::now();
  if (!args.lockstep) loop.Start();
  try {
    for (std::int64_t tick = 0; tick < ticks; ++tick) {
      if (!args.lockstep) loop.WaitNextTick();
      if (!server.Step()) {
        result.error = true;
        result.error_message = "the controller went silent (lockstep) or the plant stopped";
        break;
      }
      if (plant_side.recorder().fell() && fall_tick < 0) fall_tick = tick;
      if (fall_tick >= 0 && tick - fall_tick > fall_ticks) break;
    }
  } catch (const std::exception& e) {
    result.error = true;
    result.error_message = e.what();
  }
  plant_side.CloseLog();
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  result.wall_time_s = wall;
  result.realtime_factor = wall > 0 ? plant_side.plant().time() / wall : 0.0;
  result.metrics = plant_side.ComputeMetrics();
  result.verdict = scenario::Judge(result.metrics, sc.pass);
  result.passed = result.verdict.passed && !result.error;
  scenario::WriteMetricsJson(config, result, result.metrics_path);

  // the link and the robot-side safety, next to the metrics
  io::JsonWriter json;
  json.BeginObject();
  json.Key("lockstep").Value(args.lockstep);
  json.Key("robot_ticks").Value(server.ticks());
  json.Key("ticks_without_command").Value(server.ticks_without_command());
  json.Key("unsafe_reaching_plant").Value(server.unsafe_applied());
  json.Key("command_link");
  hw::WriteLinkStatsJson(server.command_stats(), &json);
  json.Key("safety");
  hw::WriteRobotStatusJson(server.safety().status(), &json);
  if (!args.lockstep) {
    // the robot's own 1 kHz loop: a late plant tick is a stale state for the controller
    const hw::LoopTimingStats timing = loop.Stats();
    json.Key("loop_timing");
    hw::WriteLoopTimingJson(timing, &json);
    if (!args.quiet) std::printf("  loop:    real-time factor %.2f, period jitter median %.1f us, p99 %.1f us, "
                "max %.1f us; %lld overruns; SCHED_FIFO %s, mlockall %s\n",
                result.realtime_factor, timing.jitter_median_us, timing.jitter_p99_us,
                timing.jitter_max_us, static_cast<long long>(timing.overruns),
                timing.sched_fifo ? "on" : "off", timing.memory_locked ? "on" : "off");
  }
  json.EndObject();
  const std::string link_path = (out / "link.json").string();
  json.WriteFile(link_path);

  PrintRunResult(config, result, args.quiet);
  const hw::LinkStats& s = server.command_stats();
  const hw::RobotStatus& st = server.safety().status();
  std::printf("  link:    %llu commands accepted, %llu lost, %llu duplicated, %llu reordered, "
              "%llu corrupted; %llu ticks without a command\n"
              "  safety:  %u rejected, %u clamped, %u watchdog trips; %llu unsafe at the "
              "plant\n  link stats: %s\n",
              static_cast<unsigned long long>(s.accepted), static_cast<unsigned long long>(s.lost),
              static_cast<unsigned long long>(s.duplicated),
              static_cast<unsigned long long>(s.reordered),
              static_cast<unsigned long long>(s.corrupted),
              static_cast<unsigned long long>(server.ticks_without_command()),
              st.rejected_commands, st.clamped_commands, st.watchdog_trips,
              static_cast<unsigned long long>(server.unsafe_applied()), link_path.c_str());
}

}  // namespace

void AddRobotSimCommand(CLI::App* app) {
  auto args = std::make_shared<RobotSimArgs>();
  CLI::App* cmd = app->add_subcommand(
      "robot-sim", "The MuJoCo plant as a robot behind the UDP link (docs/hw_link.md): "
                   "applies the scenario's disturbances, enforces the robot-side safety, "
                   "writes log.csv, metrics.json (ground truth) and link.json");
  cmd->add_option("scenario", args->scenario, "Scenario YAML (default scenarios/stand.yaml)");
  cmd->add_option("--port", args->port, "UDP port to listen on (0: any, printed)");
  cmd->add_option("--host", args->host, "Address to bind (default 0.0.0.0)");
  cmd->add_flag("--lockstep", args->lockstep,
                "One plant tick per state/command exchange (deterministic); default real time");
  cmd->add_option("--watchdog-s", args->watchdog_s,
                  "Damping when no valid command arrived this long [s] (default 0.010)");
  cmd->add_option("--command-timeout-s", args->command_timeout_s,
                  "Lockstep: wall time to wait for each command before going on (default 0.05)");
  cmd->add_option("--connect-timeout-s", args->connect_timeout_s,
                  "Wall time to wait for the controller (default 60)");
  cmd->add_option("--set", args->overrides, "Override a key (repeatable)");
  cmd->add_option("--out", args->out_dir, "Output folder (default out/<scenario>_robot_sim)");
  cmd->add_flag("--quiet", args->quiet, "Print only the verdict line");
  cmd->add_flag("--sched-fifo", args->sched_fifo,
                "Real time: ask for SCHED_FIFO (a warning and the default scheduler when refused)");
  cmd->add_flag("--mlockall", args->lock_memory,
                "Real time: lock the process memory (a warning when refused)");
  cmd->callback([args] { RobotSim(*args); });
}

}  // namespace hector::app

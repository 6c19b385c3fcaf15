#include "hector/app/drive_command.h"

#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "hector/app/exit_code.h"
#include "hector/app/run_command.h"
#include "hector/common/rotation.h"
#include "hector/control/fsm/fsm.h"
#include "hector/scenario/runner.h"
#include "hector/viewer/operator_input.h"

namespace hector::app {
namespace {

struct DriveArgs {
  std::string scenario = std::string(HECTOR_SOURCE_DIR) + "/scenarios/stand.yaml";
  std::vector<std::string> overrides;
  std::string out_dir = "out/drive";
  double speed = 1.0;       // wall-clock pacing: 1 = real time
  double max_time = 300.0;  // s simulated (the per-tick metrics of the session are held:
                            // 184 B per tick, 55 MB for 300 s)
  bool no_plots = false;
};

// Puts the terminal in non-canonical, no-echo, non-blocking mode for the lifetime of the
// object (only when stdin is a terminal).
class RawTerminal {
 public:
  RawTerminal() {
    active_ = isatty(STDIN_FILENO) && tcgetattr(STDIN_FILENO, &old_) == 0;
    if (!active_) return;
    termios raw = old_;
    raw.c_lflag &= ~static_cast<tcflag_t>(ICANON | ECHO);
    raw.c_cc[VMIN] = 0;
    raw.c_cc[VTIME] = 0;
    tcsetattr(STDIN_FILENO, TCSANOW, &raw);
  }
  ~RawTerminal() {
    if (active_) tcsetattr(STDIN_FILENO, TCSANOW, &old_);
  }
  RawTerminal(const RawTerminal&) = delete;
  RawTerminal& operator=(const RawTerminal&) = delete;

 private:
  bool active_ = false;
  termios old_{};
};

// One line of state, rewritten in place.
void PrintState(scenario::ClosedLoop& loop, const control::OperatorCommand& cmd) {
  const robot::GroundTruth& t = loop.plant().ground_truth();
  const Vec3 rpy = EulerZyxFromRotation(
      RotationFromQuat(t.quat_WB(0), t.quat_WB(1), t.quat_WB(2), t.quat_WB(3)));
  std::printf("\rt %7.2f s  %-8s  cmd vx %+.2f vy %+.2f yaw rate %+.2f  |  CoM (%+.2f, %+.2f, "
              "%.2f) m  yaw %+.2f rad   ",
              loop.time(), std::string(control::FsmStateName(loop.controller()->state())).c_str(),
              cmd.vx, cmd.vy, cmd.yaw_rate, t.p_WC.x(), t.p_WC.y(), t.p_WC.z(), rpy.z());
  std::fflush(stdout);
}

void Drive(const DriveArgs& args) {
  scenario::LoadOptions load;
  load.overrides = args.overrides;
  scenario::RunConfig config = scenario::LoadRunConfig(args.scenario, load);
  // the keyboard replaces the script; the session runs until Q or max_time, and is judged
  // only on not falling (the scenario's own criteria are for its script)
  config.use_fixture = false;
  config.scenario.duration_s = args.max_time;
  config.scenario.pass = scenario::PassCriteria{};
  config.scenario.description = "driven from the keyboard (hector drive) on the terrain, "
                                "robot and configs of scenario " + config.scenario.name;
  std::printf("hector drive: %s\n", viewer::DriveKeyHelp());
  RawTerminal terminal;
  control::OperatorCommand cmd;
  const double dt = config.sim.control_period;
  const auto period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(dt / std::max(args.speed, 1e-3)));
  std::chrono::steady_clock::time_point next;

  scenario::RunOptions options;
  options.out_dir = args.out_dir;
  options.plots = !args.no_plots;
  options.before_tick = [&](scenario::ClosedLoop& loop) {
    // keys typed since the last tick, then the state line, then the pacing
    char key = 0;
    while (read(STDIN_FILENO, &key, 1) == 1) {
      // the one drive key map (viewer/operator_input.h), shared with hector view
      if (viewer::ApplyDriveKey(key, config.controller, &cmd) == viewer::KeyEffect::kQuit) {
        return false;
      }
    }
    loop.SetOperatorCommand(cmd);
    cmd.reset = false;  // a reset request lasts one tick
    if (loop.tick() % 100 == 0) PrintState(loop, cmd);
    // real-time pacing from the first tick on (the setup before it takes a while)
    if (loop.tick() == 0) next = std::chrono::steady_clock::now();
    next += period;
    std::this_thread::sleep_until(next);
    return true;
  };
  const scenario::RunResult r = scenario::RunScenario(config, options);
  std::printf("\n");
  PrintRunResult(config, r);
  SetExitCode(r.exit_code());
}

}  // namespace

void AddDriveCommand(CLI::App* app) {
  auto args = std::make_shared<DriveArgs>();
  CLI::App* cmd = app->add_subcommand(
      "drive", "Drive HECTOR from the terminal in real time (W/S forward, A/D turn, J/L "
               "lateral, space stop, X damping, R reset from damping, Q quit); headless, "
               "prints the state; writes "
               "log.csv, metrics.json and config.yaml like run");
  cmd->add_option("scenario", args->scenario,
                  "Scenario YAML for robot form, terrain and configs (default: stand)");
  cmd->add_option("--set", args->overrides, "Override a key (repeatable)");
  cmd->add_option("--out", args->out_dir, "Output folder (default out/drive)");
  cmd->add_option("--speed", args->speed, "Pacing relative to real time (default 1)");
  cmd->add_option("--max-time", args->max_time,
                  "Stop after this simulated time [s] (default 300)");
  cmd->add_flag("--no-plots", args->no_plots, "Do not write PNG plots");
  cmd->callback([args] { Drive(*args); });
}

}  // namespace hector::app

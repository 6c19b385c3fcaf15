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
#include "hector/common/rotation.h"
#include "hector/control/fsm/fsm.h"
#include "hector/scenario/runner.h"

namespace hector::app {
namespace {

struct DriveArgs {
  std::string scenario = std::string(HECTOR_SOURCE_DIR) + "/scenarios/stand.yaml";
  std::vector<std::string> overrides;
  double speed = 1.0;       // wall-clock pacing: 1 = real time
  double max_time = 3600.0; // s simulated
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

// Applies one key to the command; returns false on quit.
bool ApplyKey(char key, control::OperatorCommand* cmd) {
  switch (key) {
    case 'w': case 'W': cmd->vx += 0.1; break;
    case 's': case 'S': cmd->vx -= 0.1; break;
    case 'a': case 'A': cmd->yaw_rate += 0.25; break;
    case 'd': case 'D': cmd->yaw_rate -= 0.25; break;
    case 'j': case 'J': cmd->vy += 0.05; break;
    case 'l': case 'L': cmd->vy -= 0.05; break;
    case ' ': *cmd = control::OperatorCommand{}; break;
    case 'x': case 'X': cmd->damp = true; break;
    case 'q': case 'Q': return false;
    default: break;
  }
  cmd->vx = std::clamp(cmd->vx, -0.8, 0.8);
  cmd->vy = std::clamp(cmd->vy, -0.3, 0.3);
  cmd->yaw_rate = std::clamp(cmd->yaw_rate, -2.5, 2.5);
  const bool moving = cmd->vx != 0.0 || cmd->vy != 0.0 || cmd->yaw_rate != 0.0;
  cmd->gait = moving ? gait::GaitId::kWalk : gait::GaitId::kStanding;
  return true;
}

void Drive(const DriveArgs& args) {
  scenario::LoadOptions load;
  load.overrides = args.overrides;
  scenario::RunConfig config = scenario::LoadRunConfig(args.scenario, load);
  config.use_fixture = false;
  scenario::ClosedLoop loop = scenario::BuildClosedLoop(config);
  sim::MujocoPlant& plant = *loop.plant;
  control::HectorController& controller = *loop.controller;
  std::printf("hector drive: W/S forward speed, A/D turn, J/L lateral, space stop, X damping, "
              "Q quit\n");
  RawTerminal terminal;
  control::OperatorCommand cmd;
  robot::Sensors sensors;
  robot::JointCommand command;
  const double dt = plant.control_period();
  auto next = std::chrono::steady_clock::now();
  const auto period = std::chrono::duration<double>(dt / std::max(args.speed, 1e-3));
  for (std::int64_t tick = 0; plant.time() < args.max_time; ++tick) {
    char key = 0;
    bool quit = false;
    while (read(STDIN_FILENO, &key, 1) == 1) {
      if (!ApplyKey(key, &cmd)) quit = true;
    }
    if (quit) break;
    plant.ReadSensors(&sensors);
    controller.SetCommand(cmd);
    controller.Compute(sensors, &command);
    plant.WriteCommand(command);
    if (!plant.Advance()) {
      std::printf("\nthe simulation stopped\n");
      break;
    }
    if (tick % 100 == 0) {
      const robot::GroundTruth& t = plant.ground_truth();
      const Vec3 rpy = EulerZyxFromRotation(
          RotationFromQuat(t.quat_WB(0), t.quat_WB(1), t.quat_WB(2), t.quat_WB(3)));
      std::printf("\rt %7.2f s  %-8s  cmd vx %+.2f vy %+.2f yaw rate %+.2f  |  CoM (%+.2f, %+.2f, "
                  "%.2f) m  yaw %+.2f rad   ",
                  plant.time(), std::string(control::FsmStateName(controller.state())).c_str(),
                  cmd.vx, cmd.vy, cmd.yaw_rate, t.p_WC.x(), t.p_WC.y(), t.p_WC.z(), rpy.z());
      std::fflush(stdout);
    }
    next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(period);
    std::this_thread::sleep_until(next);
  }
  std::printf("\n");
  SetExitCode(0);
}

}  // namespace

void AddDriveCommand(CLI::App* app) {
  auto args = std::make_shared<DriveArgs>();
  CLI::App* cmd = app->add_subcommand(
      "drive", "Drive HECTOR from the terminal in real time (W/S forward, A/D turn, J/L "
               "lateral, space stop, X damping, Q quit); headless, prints the state");
  cmd->add_option("scenario", args->scenario,
                  "Scenario YAML for robot form, terrain and configs (default: stand)");
  cmd->add_option("--set", args->overrides, "Override a key (repeatable)");
  cmd->add_option("--speed", args->speed, "Pacing relative to real time (default 1)");
  cmd->add_option("--max-time", args->max_time, "Stop after this simulated time [s]");
  cmd->callback([args] { Drive(*args); });
}

}  // namespace hector::app

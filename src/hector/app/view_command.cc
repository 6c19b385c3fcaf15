#include "hector/app/view_command.h"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hector/app/exit_code.h"
#include "hector/common/error.h"
#include "hector/scenario/closed_loop.h"
#include "hector/scenario/runner.h"
#include "hector/sim/disturbance_config.h"
#include "hector/viewer/operator_input.h"
#include "hector/viewer/overlay_source.h"
#include "hector/viewer/overlays.h"
#include "hector/viewer/viewer_window.h"

namespace hector::app {
namespace {

using Clock = std::chrono::steady_clock;

// slow-motion factors of [ and ] (simulated seconds per wall second)
constexpr std::array<double, 5> kSpeeds = {0.1, 0.2, 0.25, 0.5, 1.0};
constexpr double kMaxFrameWall = 0.1;      // s, a stalled frame adds at most this much time
constexpr double kStepBudgetWall = 0.05;   // s, stepping per frame before the frame is drawn
constexpr double kRtfWindowWall = 0.5;     // s, real-time factor averaging window

struct ViewArgs {
  std::string scenario;  // empty: the stand scenario, driven by the operator
  std::vector<std::string> overrides;
  std::string config_dir;
  std::string gamepad_file = std::string(HECTOR_SOURCE_DIR) + "/config/gamepad.yaml";
  double speed = 1.0;           // initial slow-motion factor
  double push_force = 40.0;     // N, the F key's push
  double push_duration = 0.1;   // s
  int width = 1280;
  int height = 720;
  bool free_camera = false;
  std::string screenshot;       // PNG written at --exit-after
  std::vector<std::string> presses;  // --press KEY@T: key presses at simulated times
  std::optional<double> exit_after;  // s simulated
};

std::string Format(const char* format, double a, double b = 0.0, double c = 0.0) {
  char buffer[160];
  std::snprintf(buffer, sizeof(buffer), format, a, b, c);
  return buffer;
}

// A key pressed by --press at a simulated time (demos and tests of the key handling).
struct ScriptedKey {
  int key = 0;    // GLFW key code
  double t = 0.0; // s simulated
};

// "KEY@T": KEY a single character (GLFW's code of a printable key is its upper-case ASCII
// code) or one of SPACE, BACKSPACE, RIGHT, ESCAPE
std::vector<ScriptedKey> ParsePresses(const std::vector<std::string>& presses) {
  std::vector<ScriptedKey> keys;
  for (const std::string& p : presses) {
    const std::size_t at = p.rfind('@');
    const std::string name = at == std::string::npos ? "" : p.substr(0, at);
    ScriptedKey k;
    if (name.size() == 1) {
      k.key = std::toupper(static_cast<unsigned char>(name[0]));
    } else if (name == "SPACE") {
      k.key = GLFW_KEY_SPACE;
    } else if (name == "BACKSPACE") {
      k.key = GLFW_KEY_BACKSPACE;
    } else if (name == "RIGHT") {
      k.key = GLFW_KEY_RIGHT;
    } else if (name == "ESCAPE") {
      k.key = GLFW_KEY_ESCAPE;
    } else {
      throw ConfigError("", 0, "--press " + p,
                        "expected KEY@T with KEY one character or SPACE, BACKSPACE, RIGHT, "
                        "ESCAPE and T the simulated time [s], e.g. F@1.5");
    }
    char* end = nullptr;
    const std::string time = p.substr(at + 1);
    k.t = std::strtod(time.c_str(), &end);
    if (time.empty() || *end != '\0' || !(k.t >= 0.0)) {
      throw ConfigError("", 0, "--press " + p, "the time after '@' must be a number >= 0 [s]");
    }
    keys.push_back(k);
  }
  std::stable_sort(keys.begin(), keys.end(),
                   [](const ScriptedKey& a, const ScriptedKey& b) { return a.t < b.t; });
  return keys;
}

// One viewer session: the closed loop, the window, the operator input and the pacing.
class ViewSession {
 public:
  ViewSession(const ViewArgs& args, scenario::RunConfig config, viewer::GamepadConfig gamepad,
              bool operator_from_start)
      : args_(args),
        presses_(ParsePresses(args.presses)),
        config_(std::move(config)),
        operator_from_start_(operator_from_start),
        mapper_(gamepad, config_.controller) {
    speed_index_ = static_cast<int>(kSpeeds.size()) - 1;
    for (int i = 0; i < static_cast<int>(kSpeeds.size()); ++i) {
      if (std::abs(kSpeeds[i] - args.speed) < 1e-9) speed_index_ = i;
    }
    BuildLoop();
    viewer::ViewerWindowOptions window_options;
    window_options.width = args.width;
    window_options.height = args.height;
    window_options.title = "hector view: " + config_.scenario.name;
    if (args.free_camera) window_options.track_body.clear();
    window_ = std::make_unique<viewer::ViewerWindow>(loop_->plant().model(), window_options);
  }

  // runs until the window closes, Esc/Q, or --exit-after; returns the exit code
  int Run() {
    std::printf("hector view: %s\n  P pause, right arrow step, [ ] slow motion, backspace reset, "
                "C camera, F push, H help, Esc quit; mouse: left rotate, right move, scroll zoom\n",
                viewer::DriveKeyHelp());
    Clock::time_point last = Clock::now();
    Clock::time_point rtf_start = last;
    double rtf_sim = 0.0;
    while (!window_->ShouldClose()) {
      HandleKeys(window_->PollEvents());
      HandleKeys(DuePresses());
      HandleGamepad();
      if (operator_driving_) loop_->SetOperatorCommand(command_);
      command_.reset = false;  // a reset request is given once

      // real-time pacing: the wall time since the last frame times the slow-motion factor
      const Clock::time_point now = Clock::now();
      const double wall_dt =
          std::min(std::chrono::duration<double>(now - last).count(), kMaxFrameWall);
      last = now;
      if (!paused_ && halted_.empty()) sim_budget_ += wall_dt * kSpeeds[speed_index_];
      const double before = loop_->time();
      while (sim_budget_ >= loop_->dt() && halted_.empty() && !ReachedExit() && !PressDue() &&
             std::chrono::duration<double>(Clock::now() - now).count() < kStepBudgetWall) {
        StepOnce();
        sim_budget_ -= loop_->dt();
      }
      // behind real time (a slow machine): drop the rest; the real-time factor shows it
      sim_budget_ = std::min(sim_budget_, loop_->dt());
      rtf_sim += loop_->time() - before;
      const double rtf_wall = std::chrono::duration<double>(Clock::now() - rtf_start).count();
      if (rtf_wall >= kRtfWindowWall) {
        realtime_factor_ = rtf_sim / rtf_wall;
        rtf_sim = 0.0;
        rtf_start = Clock::now();
      }

      DrawFrame();
      if (ReachedExit() || (args_.exit_after && !halted_.empty())) return Finish();
      window_->Present();
    }
    return 0;
  }

 private:
  void BuildLoop() {
    scenario::ClosedLoopOptions options;
    options.record = false;  // no log or metrics: a viewer session runs open-ended
    loop_ = std::make_unique<scenario::ClosedLoop>(config_, options);
    pushes_ = config_.scenario.disturbances;
    command_ = control::OperatorCommand{};
    operator_driving_ = operator_from_start_;
    mapper_.Reset();
    sim_budget_ = 0.0;
    halted_.clear();
    status_.clear();
  }

  void Reset() {
    Status("reset");
    BuildLoop();
    window_->SetModel(loop_->plant().model());
    status_ = "reset";
  }

  // a --press key is due: the frame ends there, so the key acts at its time
  bool PressDue() const {
    // half a tick of tolerance: t = 0.2 s is tick 200 whatever the rounding of 200 * dt
    return next_press_ < presses_.size() &&
           presses_[next_press_].t <= loop_->time() + 0.5 * loop_->dt();
  }

  // the --press keys due at the current simulated time (each once, also across a reset)
  std::vector<viewer::KeyPress> DuePresses() {
    std::vector<viewer::KeyPress> due;
    while (PressDue()) {
      due.push_back({presses_[next_press_].key, 0});
      ++next_press_;
    }
    return due;
  }

  // a message in the panel and on stdout
  void Status(const std::string& message) {
    status_ = message;
    std::printf("t = %.3f s: %s\n", loop_->time(), message.c_str());
    std::fflush(stdout);
  }

  bool ReachedExit() const {
    return args_.exit_after && loop_->time() + 0.5 * loop_->dt() >= *args_.exit_after;
  }

  void StepOnce() {
    try {
      if (!loop_->Step().ok) halted_ = loop_->stop_reason();
    } catch (const std::exception& e) {
      halted_ = e.what();
    }
  }

  void HandleKeys(const std::vector<viewer::KeyPress>& keys) {
    for (const viewer::KeyPress& k : keys) {
      switch (k.key) {
        case GLFW_KEY_ESCAPE: window_->RequestClose(); break;
        case GLFW_KEY_P: paused_ = !paused_; break;
        case GLFW_KEY_RIGHT:
          paused_ = true;
          if (halted_.empty()) StepOnce();
          break;
        case GLFW_KEY_LEFT_BRACKET: speed_index_ = std::max(speed_index_ - 1, 0); break;
        case GLFW_KEY_RIGHT_BRACKET:
          speed_index_ = std::min(speed_index_ + 1, static_cast<int>(kSpeeds.size()) - 1);
          break;
        case GLFW_KEY_BACKSPACE: Reset(); break;
        case GLFW_KEY_C: window_->ToggleTracking(); break;
        case GLFW_KEY_F: Push(); break;
        case GLFW_KEY_H: show_help_ = !show_help_; break;
        default:
          // the drive keys, shared with hector drive
          switch (viewer::ApplyDriveKey(k.key, config_.controller, &command_)) {
            case viewer::KeyEffect::kQuit: window_->RequestClose(); break;
            case viewer::KeyEffect::kCommand:
              Status(Format("keyboard: vx %+.2f  vy %+.2f  yaw rate %+.2f", command_.vx,
                            command_.vy, command_.yaw_rate) +
                     (command_.damp ? "  damping" : ""));
              operator_driving_ = true;
              input_ = "keyboard";
              break;
            case viewer::KeyEffect::kNone: break;
          }
      }
    }
  }

  void HandleGamepad() {
    viewer::GamepadState state;
    std::string name;
    if (!window_->ReadGamepad(&state, &name)) return;
    const viewer::GamepadEvents events = mapper_.Update(state, &command_);
    if (events.changed) {
      operator_driving_ = true;
      input_ = "gamepad " + name;
    }
    if (events.leave_damping) RequestLeaveDamping();
    if (events.reset) Reset();
  }

  // The way back from damping (the leave_damping button, key R): the controller's reset
  // input, damping -> passive -> stand up -> balance, for one tick.
  void RequestLeaveDamping() {
    command_.damp = false;
    command_.reset = true;
    operator_driving_ = true;
    Status("leave damping: passive -> stand up -> balance");
  }

  // a push on the trunk, horizontal, in the direction the camera looks, from now on
  void Push() {
    sim::Disturbance push;
    push.t = loop_->time();
    push.duration = args_.push_duration;
    push.body = "trunk";
    const Vec3 direction_W = window_->LookDirection_W();
    push.force_W = args_.push_force * direction_W;
    pushes_.push_back(push);
    loop_->plant().SetDisturbances(pushes_);
    Status(Format("push %.0f N for %.2f s along W (%+.2f, ", args_.push_force,
                  args_.push_duration, direction_W.x()) +
           Format("%+.2f, 0)", direction_W.y()));
  }

  // the overlays of the loop's state (overlay_source.h: forces, CoM path, footholds, support
  // polygon, payload, panel with state, command, MPC solve time, real-time factor and the
  // estimator's error), plus the viewer's own lines
  void DrawFrame() {
    window_->UpdateScene(loop_->plant().data());
    viewer::OverlayContext context;
    context.realtime_factor = realtime_factor_;
    context.title = config_.scenario.name;
    viewer::FillOverlayFrame(*loop_, context, &overlay_);
    overlay_.panel.push_back(
        {"input", operator_driving_ ? input_ : std::string("scenario script")});
    std::string speed = Format("x%.2f", kSpeeds[speed_index_]);
    if (paused_) speed += "  paused";
    overlay_.panel.push_back({"speed", speed});
    if (loop_->operator_command().damp) overlay_.panel.push_back({"damping", "requested (X)"});
    if (!halted_.empty()) {
      overlay_.panel.push_back({"stopped", halted_});
    } else if (!status_.empty()) {
      overlay_.panel.push_back({"", status_});
    }
    viewer::AddOverlayGeoms(overlay_, style_, window_->scene());
    window_->Draw(overlay_, style_,
                  show_help_ ? "P pause  -> step  [ ] speed\nBksp reset  C camera  F push\n"
                               "W/S A/D J/L drive  space stop\nX damping  Esc quit  H help"
                             : "H help");
  }

  // --exit-after: the screenshot of the last frame, then close (exit 0, 1 if the loop stopped)
  int Finish() {
    if (!args_.screenshot.empty()) {
      window_->WriteScreenshotPng(args_.screenshot);
      std::printf("wrote %s (%dx%d, t = %.3f s)\n", args_.screenshot.c_str(), window_->width(),
                  window_->height(), loop_->time());
    }
    window_->Present();
    if (!halted_.empty()) {
      std::fprintf(stderr, "view: the simulation stopped at t = %.3f s: %s\n", loop_->time(),
                   halted_.c_str());
      return 1;
    }
    return 0;
  }

  ViewArgs args_;
  std::vector<ScriptedKey> presses_;  // --press, by time
  std::size_t next_press_ = 0;
  scenario::RunConfig config_;
  bool operator_from_start_;
  viewer::GamepadMapper mapper_;
  std::unique_ptr<scenario::ClosedLoop> loop_;
  std::unique_ptr<viewer::ViewerWindow> window_;
  std::vector<sim::Disturbance> pushes_;  // the scenario's and the F key's
  control::OperatorCommand command_;
  bool operator_driving_ = false;
  std::string input_ = "keyboard";
  bool paused_ = false;
  bool show_help_ = false;  // the key list at the top right (H)
  int speed_index_ = 0;
  double sim_budget_ = 0.0;       // s, simulated time owed to the wall clock
  double realtime_factor_ = 0.0;  // simulated s per wall s, over kRtfWindowWall
  viewer::OverlayFrame overlay_;  // reused every frame
  viewer::OverlayStyle style_;
  std::string halted_;  // why the loop stopped (empty while it runs)
  std::string status_;
};

void View(const ViewArgs& args) {
  // bad input first, then the display, before anything is simulated
  if (std::find(kSpeeds.begin(), kSpeeds.end(), args.speed) == kSpeeds.end()) {
    throw ConfigError("", 0, "--speed", "must be one of 0.1, 0.2, 0.25, 0.5, 1");
  }
  if (!(args.push_duration > 0.0)) throw ConfigError("", 0, "--push-duration", "must be > 0 s");
  if (args.exit_after && !(*args.exit_after > 0.0)) {
    throw ConfigError("", 0, "--exit-after", "must be > 0 s");
  }
  if (!args.screenshot.empty() && !args.exit_after) {
    throw ConfigError("", 0, "--screenshot", "needs --exit-after S (the frame at S seconds)");
  }
  ParsePresses(args.presses);
  std::vector<std::string> gamepad_overrides;
  std::vector<std::string> run_overrides;
  viewer::SplitGamepadOverrides(args.overrides, &gamepad_overrides, &run_overrides);
  const viewer::GamepadConfig gamepad = viewer::LoadGamepadConfig(args.gamepad_file, gamepad_overrides);
  const bool operator_from_start = args.scenario.empty();
  const std::string scenario_path =
      operator_from_start ? std::string(HECTOR_SOURCE_DIR) + "/scenarios/stand.yaml" : args.scenario;
  scenario::LoadOptions load;
  load.overrides = run_overrides;
  load.config_dir = args.config_dir;
  scenario::RunConfig config = scenario::LoadRunConfig(scenario_path, load);
  viewer::RequireDisplay("view");
  ViewSession session(args, std::move(config), gamepad, operator_from_start);
  SetExitCode(session.Run());
}

}  // namespace

void AddViewCommand(CLI::App* app) {
  auto args = std::make_shared<ViewArgs>();
  CLI::App* cmd = app->add_subcommand(
      "view", "Interactive viewer: the MuJoCo scene in a window while the controller runs in "
              "real time; drive with the keyboard (W/S A/D J/L, space, X) or a gamepad");
  cmd->add_option("scenario", args->scenario,
                  "Scenario YAML (its script, pushes and payload run until you drive); "
                  "default: stand, driven by you");
  cmd->add_option("--set", args->overrides,
                  "Override a key (repeatable); gamepad.* keys set the gamepad mapping, e.g. "
                  "--set gamepad.deadzone=0.2");
  cmd->add_option("--config-dir", args->config_dir,
                  "Folder with the default config YAML files (default: the repo's config/)");
  cmd->add_option("--gamepad", args->gamepad_file, "Gamepad mapping YAML")->capture_default_str();
  cmd->add_option("--speed", args->speed, "Initial slow motion: 0.1, 0.2, 0.25, 0.5 or 1")
      ->capture_default_str();
  cmd->add_option("--push-force", args->push_force, "Force of the F key's push [N]")
      ->capture_default_str();
  cmd->add_option("--push-duration", args->push_duration, "Length of the F key's push [s]")
      ->capture_default_str();
  cmd->add_option("--width", args->width, "Window width [pixels]")->capture_default_str();
  cmd->add_option("--height", args->height, "Window height [pixels]")->capture_default_str();
  cmd->add_flag("--free-camera", args->free_camera, "Start with a free camera (C toggles)");
  cmd->add_option("--screenshot", args->screenshot,
                  "PNG of the window written at --exit-after (for tests)");
  cmd->add_option("--press", args->presses,
                  "KEY@T: press KEY at simulated time T [s] (repeatable; demos and tests), "
                  "e.g. --press W@1.5 --press F@2");
  cmd->add_option("--exit-after", args->exit_after,
                  "Close after this simulated time [s] (with --screenshot: write the frame)");
  cmd->callback([args] { View(*args); });
}

}  // namespace hector::app

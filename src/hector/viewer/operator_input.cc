#include "hector/viewer/operator_input.h"

#include <algorithm>
#include <cmath>

#include "hector/io/config_io.h"

namespace hector::viewer {
namespace {

constexpr double kVxStep = 0.1;        // m/s per W/S press
constexpr double kYawRateStep = 0.25;  // rad/s per A/D press
constexpr double kVyStep = 0.05;       // m/s per J/L press
constexpr const char* kGamepadPrefix = "gamepad.";

bool Moving(const control::OperatorCommand& cmd) {
  return cmd.vx != 0.0 || cmd.vy != 0.0 || cmd.yaw_rate != 0.0;
}

}  // namespace

// ---------------------------------------------------------------- keyboard

KeyEffect ApplyDriveKey(int key, const control::ControllerConfig& limits,
                        control::OperatorCommand* cmd) {
  // letters in either case
  if (key >= 'a' && key <= 'z') key = key - 'a' + 'A';
  switch (key) {
    case 'W': cmd->vx += kVxStep; break;
    case 'S': cmd->vx -= kVxStep; break;
    case 'A': cmd->yaw_rate += kYawRateStep; break;
    case 'D': cmd->yaw_rate -= kYawRateStep; break;
    case 'J': cmd->vy += kVyStep; break;
    case 'L': cmd->vy -= kVyStep; break;
    case ' ': *cmd = control::OperatorCommand{}; break;
    case 'X': cmd->damp = true; break;
    case 'R':
      // the way back from damping (a one-tick request; the caller clears it): releases the
      // e-stop too
      cmd->damp = false;
      cmd->reset = true;
      break;
    case 'Q': return KeyEffect::kQuit;
    default: return KeyEffect::kNone;
  }
  // the controller's command limits, and the gait that goes with the velocities
  cmd->vx = std::clamp(cmd->vx, -limits.max_vx, limits.max_vx);
  cmd->vy = std::clamp(cmd->vy, -limits.max_vy, limits.max_vy);
  cmd->yaw_rate = std::clamp(cmd->yaw_rate, -limits.max_yaw_rate, limits.max_yaw_rate);
  cmd->gait = Moving(*cmd) ? gait::GaitId::kWalk : gait::GaitId::kStanding;
  return KeyEffect::kCommand;
}

const char* DriveKeyHelp() {
  return "W/S forward speed, A/D turn, J/L lateral, space stop, X damping, R reset (damping -> "
         "stand up -> balance), Q quit";
}

// ---------------------------------------------------------------- gamepad config

void SplitGamepadOverrides(const std::vector<std::string>& overrides,
                           std::vector<std::string>* gamepad, std::vector<std::string>* run) {
  for (const std::string& o : overrides) {
    if (o.rfind(kGamepadPrefix, 0) == 0) {
      gamepad->push_back(o);
    } else {
      run->push_back(o);
    }
  }
}

GamepadConfig LoadGamepadConfig(const std::string& path,
                                const std::vector<std::string>& overrides) {
  GamepadOverrideRoot root;
  if (!path.empty()) io::LoadYamlFile(path, &root.gamepad);
  std::vector<std::string> gamepad;
  std::vector<std::string> rest;
  SplitGamepadOverrides(overrides, &gamepad, &rest);
  io::ApplyOverrides(gamepad, &root);
  return root.gamepad;
}

double ApplyDeadzone(double a, double deadzone) {
  a = std::clamp(a, -1.0, 1.0);
  const double magnitude = std::abs(a);
  if (magnitude <= deadzone) return 0.0;
  return std::copysign((magnitude - deadzone) / (1.0 - deadzone), a);
}

// ---------------------------------------------------------------- gamepad mapping

GamepadMapper::GamepadMapper(const GamepadConfig& config, const control::ControllerConfig& limits)
    : config_(config),
      max_vx_(limits.max_vx),
      max_vy_(limits.max_vy),
      max_yaw_rate_(limits.max_yaw_rate) {}

void GamepadMapper::Reset() {
  have_previous_ = false;
  sticks_were_active_ = false;
  walk_latched_ = false;
}

bool GamepadMapper::Pressed(const GamepadState& state, GamepadButton b) const {
  // a press edge: down now, up in the previous reading (none before the first reading)
  return have_previous_ && state.pressed(b) && !previous_.pressed(b);
}

GamepadEvents GamepadMapper::Update(const GamepadState& state, control::OperatorCommand* cmd) {
  GamepadEvents events;
  const GamepadButtons& b = config_.buttons;

  // buttons (press edges): stand, walk, damping, and the two events
  if (Pressed(state, b.stand)) {
    cmd->vx = cmd->vy = cmd->yaw_rate = 0.0;
    cmd->gait = gait::GaitId::kStanding;
    walk_latched_ = false;
    events.changed = true;
  }
  if (Pressed(state, b.walk)) {
    cmd->gait = gait::GaitId::kWalk;
    walk_latched_ = true;
    events.changed = true;
  }
  if (Pressed(state, b.damping)) {
    cmd->damp = true;
    events.changed = true;
  }
  events.leave_damping = Pressed(state, b.leave_damping);
  events.reset = Pressed(state, b.reset);

  // sticks: outside the deadzone the velocities follow them, saturated to the limits
  const double dz = config_.deadzone;
  const double vx = config_.vx.full_scale * ApplyDeadzone(state.axis(config_.vx.axis), dz);
  const double vy = config_.vy.full_scale * ApplyDeadzone(state.axis(config_.vy.axis), dz);
  const double yaw_rate =
      config_.yaw_rate.full_scale * ApplyDeadzone(state.axis(config_.yaw_rate.axis), dz);
  events.sticks_active = vx != 0.0 || vy != 0.0 || yaw_rate != 0.0;
  if (events.sticks_active) {
    cmd->vx = std::clamp(vx, -max_vx_, max_vx_);
    cmd->vy = std::clamp(vy, -max_vy_, max_vy_);
    cmd->yaw_rate = std::clamp(yaw_rate, -max_yaw_rate_, max_yaw_rate_);
    cmd->gait = gait::GaitId::kWalk;
    events.changed = true;
  } else if (sticks_were_active_) {
    // released: stop, and stand unless walking was asked for with the button
    cmd->vx = cmd->vy = cmd->yaw_rate = 0.0;
    cmd->gait = walk_latched_ ? gait::GaitId::kWalk : gait::GaitId::kStanding;
    events.changed = true;
  }
  sticks_were_active_ = events.sticks_active;
  previous_ = state;
  have_previous_ = true;
  return events;
}

}  // namespace hector::viewer

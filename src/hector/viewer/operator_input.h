// Operator input of the interactive programs (SPEC section 12: "keyboard (W/S forward speed,
// A/D turning, J/L lateral, like the original) and gamepad (GLFW's gamepad API, e.g. Logitech
// F710)"): the one keyboard map, shared by `hector drive` (terminal) and `hector view` (GLFW
// window), and the gamepad mapping, as pure functions from input to control::OperatorCommand.
// Nothing here includes GLFW or MuJoCo: the window code reads glfwGetGamepadState into a
// GamepadState (the same axis and button order as GLFW's gamepad API) and the tests feed
// GamepadStates directly.
//
// Keyboard (ApplyDriveKey): W/S forward speed +-0.1 m/s, A/D yaw rate +-0.25 rad/s (A turns
// left), J/L lateral speed +-0.05 m/s (J goes left), space stop (zero command, standing),
// X damping (e-stop), Q quit.
//
// Gamepad (GamepadMapper, mapping in config/gamepad.yaml; default: the Logitech F710 in XInput
// mode, switch on the back at X): left stick forward/back and left/right, right stick
// left/right the yaw rate, with a deadzone; A stand (zero velocity, standing gait), X walk
// (stepping gait, also at zero velocity), B damping, START the way back from damping (a hook:
// GamepadEvents::leave_damping), BACK resets the simulation (the viewer's backspace).
#pragma once

#include <array>
#include <span>
#include <string>
#include <vector>

#include "hector/common/visit.h"
#include "hector/control/hector_controller.h"

namespace hector::viewer {

// ---------------------------------------------------------------- keyboard

/// What a key did.
enum class KeyEffect { kNone, kCommand, kQuit };

/// Applies one key of the drive map (file comment; letters in either case) to *cmd, then
/// clamps the velocities to the controller's limits (limits.max_vx, max_vy, max_yaw_rate) and
/// sets the gait: walk while any velocity is nonzero, standing otherwise. Returns kCommand
/// when the key belongs to the driving map, kQuit for Q, kNone for other keys (cmd
/// unchanged). GLFW's key codes of letters and space are their upper-case ASCII codes, so the
/// viewer passes them as they come.
KeyEffect ApplyDriveKey(int key, const control::ControllerConfig& limits,
                        control::OperatorCommand* cmd);

/// One line naming the drive keys, for help texts.
const char* DriveKeyHelp();

// ---------------------------------------------------------------- gamepad

/// Axes of a gamepad, in the order of GLFW's gamepad API (GLFW_GAMEPAD_AXIS_*). Sticks are in
/// [-1, 1] with +x right and +y DOWN (GLFW's convention); triggers in [-1, 1], -1 released.
enum class GamepadAxis : int {
  kLeftX = 0, kLeftY = 1, kRightX = 2, kRightY = 3, kLeftTrigger = 4, kRightTrigger = 5,
};
inline constexpr int kNumGamepadAxes = 6;
inline constexpr EnumName<GamepadAxis> kGamepadAxisNames[] = {
    {GamepadAxis::kLeftX, "left_x"},   {GamepadAxis::kLeftY, "left_y"},
    {GamepadAxis::kRightX, "right_x"}, {GamepadAxis::kRightY, "right_y"},
    {GamepadAxis::kLeftTrigger, "left_trigger"}, {GamepadAxis::kRightTrigger, "right_trigger"}};
/// Name table of GamepadAxis (common/visit.h): the axis names of config/gamepad.yaml.
constexpr std::span<const EnumName<GamepadAxis>> EnumNames(GamepadAxis) {
  return kGamepadAxisNames;
}

/// Buttons of a gamepad, in the order of GLFW's gamepad API (GLFW_GAMEPAD_BUTTON_*; Xbox
/// names, which the F710 carries in XInput mode). kNone: no button (an action left unmapped).
enum class GamepadButton : int {
  kA = 0, kB = 1, kX = 2, kY = 3, kLeftBumper = 4, kRightBumper = 5, kBack = 6, kStart = 7,
  kGuide = 8, kLeftThumb = 9, kRightThumb = 10, kDpadUp = 11, kDpadRight = 12, kDpadDown = 13,
  kDpadLeft = 14, kNone = -1,
};
inline constexpr int kNumGamepadButtons = 15;
inline constexpr EnumName<GamepadButton> kGamepadButtonNames[] = {
    {GamepadButton::kA, "a"},
    {GamepadButton::kB, "b"},
    {GamepadButton::kX, "x"},
    {GamepadButton::kY, "y"},
    {GamepadButton::kLeftBumper, "left_bumper"},
    {GamepadButton::kRightBumper, "right_bumper"},
    {GamepadButton::kBack, "back"},
    {GamepadButton::kStart, "start"},
    {GamepadButton::kGuide, "guide"},
    {GamepadButton::kLeftThumb, "left_thumb"},
    {GamepadButton::kRightThumb, "right_thumb"},
    {GamepadButton::kDpadUp, "dpad_up"},
    {GamepadButton::kDpadRight, "dpad_right"},
    {GamepadButton::kDpadDown, "dpad_down"},
    {GamepadButton::kDpadLeft, "dpad_left"},
    {GamepadButton::kNone, "none"}};
/// Name table of GamepadButton (common/visit.h): the button names of config/gamepad.yaml.
constexpr std::span<const EnumName<GamepadButton>> EnumNames(GamepadButton) {
  return kGamepadButtonNames;
}

/// One reading of a gamepad (GLFW's GLFWgamepadstate, copied without GLFW).
struct GamepadState {
  std::array<float, kNumGamepadAxes> axes{0, 0, 0, 0, -1, -1};  // GamepadAxis order
  std::array<bool, kNumGamepadButtons> buttons{};                // GamepadButton order

  float axis(GamepadAxis a) const { return axes[static_cast<int>(a)]; }
  /// False for kNone.
  bool pressed(GamepadButton b) const {
    return b != GamepadButton::kNone && buttons[static_cast<int>(b)];
  }
};

/// One commanded velocity read from one axis: full_scale * (deflection outside the deadzone,
/// rescaled to [-1, 1]). The sign of full_scale says the direction: GLFW's stick y is +1 down,
/// so forward speed from the left stick's y has a negative full_scale.
struct GamepadAxisMapping {
  GamepadAxis axis = GamepadAxis::kLeftY;
  double full_scale = 0.0;  // command at full deflection (+1) [m/s or rad/s]

  template <typename Archive>
  void Visit(Archive* a) {
    a->Visit("axis", &axis, "gamepad axis");
    a->Visit("full_scale", &full_scale,
             "command at full deflection +1 (m/s or rad/s; the sign sets the direction)",
             Range{-10, 10});
  }
};

/// Which button does what (press edges act, holding does nothing more).
struct GamepadButtons {
  GamepadButton stand = GamepadButton::kA;          // zero velocity, standing gait
  GamepadButton walk = GamepadButton::kX;           // stepping gait (also at zero velocity)
  GamepadButton damping = GamepadButton::kB;        // e-stop: latched joint damping
  GamepadButton leave_damping = GamepadButton::kStart;  // the way back from damping (hook)
  GamepadButton reset = GamepadButton::kBack;       // the viewer resets the simulation

  template <typename Archive>
  void Visit(Archive* a) {
    a->Visit("stand", &stand, "button: stand (zero velocity, standing gait)");
    a->Visit("walk", &walk, "button: walk (stepping gait, also at zero velocity)");
    a->Visit("damping", &damping, "button: damping (e-stop, latched)");
    a->Visit("leave_damping", &leave_damping, "button: the way back from damping");
    a->Visit("reset", &reset, "button: reset the simulation (hector view)");
  }
};

/// The gamepad mapping (config/gamepad.yaml). Defaults: Logitech F710 in XInput mode.
struct GamepadConfig {
  double deadzone = 0.12;  // stick deflection ignored around the centre (fraction of full)
  GamepadAxisMapping vx{GamepadAxis::kLeftY, -0.5};        // m/s forward, stick up
  GamepadAxisMapping vy{GamepadAxis::kLeftX, -0.2};        // m/s to the left, stick left
  GamepadAxisMapping yaw_rate{GamepadAxis::kRightX, -1.0};  // rad/s to the left, stick left
  GamepadButtons buttons;

  template <typename Archive>
  void Visit(Archive* a) {
    a->Visit("deadzone", &deadzone, "stick deflection ignored around the centre [0, 1)",
             Range{0.0, 0.95});
    a->Visit("vx", &vx, "forward speed Y frame [m/s] from an axis");
    a->Visit("vy", &vy, "lateral speed Y frame [m/s] from an axis (+ left)");
    a->Visit("yaw_rate", &yaw_rate, "yaw rate [rad/s] from an axis (+ left)");
    a->Visit("buttons", &buttons, "buttons of the actions");
  }
};

/// The root of the gamepad keys on the command line: `--set gamepad.deadzone=0.2`.
struct GamepadOverrideRoot {
  GamepadConfig gamepad;

  template <typename Archive>
  void Visit(Archive* a) {
    a->Visit("gamepad", &gamepad, "gamepad mapping (config/gamepad.yaml)");
  }
};

/// Loads the mapping from a YAML file (path; empty: the compiled-in defaults), then the
/// overrides whose key starts with "gamepad." (the others are left for the run config).
/// Throws ConfigError naming file, key and reason (unknown keys, unknown axis or button
/// names, values out of range).
GamepadConfig LoadGamepadConfig(const std::string& path, const std::vector<std::string>& overrides);

/// Splits --set values: those starting with "gamepad." into *gamepad, the rest into *run.
void SplitGamepadOverrides(const std::vector<std::string>& overrides,
                           std::vector<std::string>* gamepad, std::vector<std::string>* run);

/// Deflection a outside the deadzone, rescaled so that the edge of the deadzone is 0 and full
/// deflection is 1: sign(a) (|a| - deadzone) / (1 - deadzone); a saturated to [-1, 1] first.
double ApplyDeadzone(double a, double deadzone);

/// What one gamepad update asked for besides the command (press edges).
struct GamepadEvents {
  bool sticks_active = false;  // a mapped stick is outside the deadzone (the operator drives)
  bool changed = false;        // the command was changed (sticks, or a button edge)
  bool leave_damping = false;  // the way back from damping was asked for (hook)
  bool reset = false;          // reset the simulation
};

/// Maps gamepad states to the operator command (press edges and stick release need the
/// previous state, which the mapper keeps). Pure: no GLFW, no clock.
class GamepadMapper {
 public:
  /// config: the mapping; limits: the controller's command limits (max_vx, max_vy,
  /// max_yaw_rate), which saturate the stick commands.
  GamepadMapper(const GamepadConfig& config, const control::ControllerConfig& limits);

  /// One reading. While a mapped stick is outside the deadzone the velocities follow the
  /// sticks (scaled, saturated to the limits) and the gait is walk; when the sticks return to
  /// the centre the velocities drop to zero (release = stop), the gait stays walk only after
  /// the walk button. Button press edges: stand (zero velocity, standing, walk latch off),
  /// walk (walk gait, latched until stand), damping (cmd->damp), leave_damping and reset
  /// (events only). Buttons held from the first reading on do not count as presses.
  GamepadEvents Update(const GamepadState& state, control::OperatorCommand* cmd);

  /// Forgets the previous reading and the walk latch (a new gamepad, or a reset).
  void Reset();

  const GamepadConfig& config() const { return config_; }

 private:
  bool Pressed(const GamepadState& state, GamepadButton b) const;

  GamepadConfig config_;
  double max_vx_;
  double max_vy_;
  double max_yaw_rate_;
  GamepadState previous_;
  bool have_previous_ = false;
  bool sticks_were_active_ = false;
  bool walk_latched_ = false;
};

}  // namespace hector::viewer

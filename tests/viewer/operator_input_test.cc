// The keyboard map and the gamepad mapping (viewer/operator_input.h), fed key codes and
// gamepad states directly: deadzone, scaling, saturation to the controller limits, press
// edges, stick release, and the config file with its errors.
#include "hector/viewer/operator_input.h"

#include <gtest/gtest.h>

#include <string>

#include "common/config_test_util.h"
#include "hector/common/error.h"
#include "hector/io/config_io.h"

namespace hector::viewer {
namespace {

using control::ControllerConfig;
using control::OperatorCommand;
using gait::GaitId;

const std::string kGamepadYaml = std::string(HECTOR_SOURCE_DIR) + "/config/gamepad.yaml";

GamepadState Centred() { return GamepadState{}; }

GamepadState WithAxis(GamepadAxis axis, float value) {
  GamepadState s;
  s.axes[static_cast<int>(axis)] = value;
  return s;
}

GamepadState WithButton(GamepadButton b) {
  GamepadState s;
  s.buttons[static_cast<int>(b)] = true;
  return s;
}

// ---------------------------------------------------------------- keyboard

TEST(DriveKeyTest, KeysStepTheCommandAndSetTheGait) {
  const ControllerConfig limits;
  OperatorCommand cmd;
  EXPECT_EQ(ApplyDriveKey('W', limits, &cmd), KeyEffect::kCommand);
  EXPECT_DOUBLE_EQ(cmd.vx, 0.1);
  EXPECT_EQ(cmd.gait, GaitId::kWalk);
  EXPECT_EQ(ApplyDriveKey('a', limits, &cmd), KeyEffect::kCommand);  // lower case too
  EXPECT_DOUBLE_EQ(cmd.yaw_rate, 0.25);
  EXPECT_EQ(ApplyDriveKey('J', limits, &cmd), KeyEffect::kCommand);
  EXPECT_DOUBLE_EQ(cmd.vy, 0.05);
  ApplyDriveKey('L', limits, &cmd);
  ApplyDriveKey('D', limits, &cmd);
  ApplyDriveKey('S', limits, &cmd);
  EXPECT_DOUBLE_EQ(cmd.vx, 0.0);
  EXPECT_DOUBLE_EQ(cmd.vy, 0.0);
  EXPECT_DOUBLE_EQ(cmd.yaw_rate, 0.0);
  EXPECT_EQ(cmd.gait, GaitId::kStanding);  // back at zero: standing
}

TEST(DriveKeyTest, LimitsStopDampingAndQuit) {
  ControllerConfig limits;
  limits.max_vx = 0.25;
  OperatorCommand cmd;
  for (int i = 0; i < 10; ++i) ApplyDriveKey('W', limits, &cmd);
  EXPECT_DOUBLE_EQ(cmd.vx, 0.25);
  for (int i = 0; i < 100; ++i) ApplyDriveKey('A', limits, &cmd);
  EXPECT_DOUBLE_EQ(cmd.yaw_rate, limits.max_yaw_rate);
  EXPECT_EQ(ApplyDriveKey(' ', limits, &cmd), KeyEffect::kCommand);
  EXPECT_DOUBLE_EQ(cmd.vx, 0.0);
  EXPECT_DOUBLE_EQ(cmd.yaw_rate, 0.0);
  EXPECT_EQ(cmd.gait, GaitId::kStanding);
  EXPECT_FALSE(cmd.damp);
  EXPECT_EQ(ApplyDriveKey('x', limits, &cmd), KeyEffect::kCommand);
  EXPECT_TRUE(cmd.damp);
  EXPECT_EQ(ApplyDriveKey('Q', limits, &cmd), KeyEffect::kQuit);
  const OperatorCommand before = cmd;
  EXPECT_EQ(ApplyDriveKey('Z', limits, &cmd), KeyEffect::kNone);
  EXPECT_EQ(ApplyDriveKey(259, limits, &cmd), KeyEffect::kNone);  // GLFW backspace
  EXPECT_EQ(cmd.vx, before.vx);
  EXPECT_EQ(cmd.damp, before.damp);
}

// ---------------------------------------------------------------- deadzone

TEST(GamepadDeadzoneTest, RescalesOutsideAndSaturates) {
  EXPECT_EQ(ApplyDeadzone(0.0, 0.1), 0.0);
  EXPECT_EQ(ApplyDeadzone(0.1, 0.1), 0.0);
  EXPECT_EQ(ApplyDeadzone(-0.09, 0.1), 0.0);
  EXPECT_NEAR(ApplyDeadzone(0.55, 0.1), 0.5, 1e-12);
  EXPECT_NEAR(ApplyDeadzone(-0.55, 0.1), -0.5, 1e-12);
  EXPECT_DOUBLE_EQ(ApplyDeadzone(1.0, 0.1), 1.0);
  EXPECT_DOUBLE_EQ(ApplyDeadzone(1.7, 0.1), 1.0);    // a reading past full deflection
  EXPECT_DOUBLE_EQ(ApplyDeadzone(-3.0, 0.1), -1.0);
  EXPECT_DOUBLE_EQ(ApplyDeadzone(0.3, 0.0), 0.3);
}

// ---------------------------------------------------------------- sticks

TEST(GamepadMapperTest, SticksScaleWithTheF710Directions) {
  const ControllerConfig limits;
  const GamepadConfig config;  // F710 defaults
  GamepadMapper mapper(config, limits);
  OperatorCommand cmd;
  // left stick pushed up (GLFW y = -1): forward at full scale
  GamepadEvents e = mapper.Update(WithAxis(GamepadAxis::kLeftY, -1.0f), &cmd);
  EXPECT_TRUE(e.sticks_active);
  EXPECT_TRUE(e.changed);
  EXPECT_DOUBLE_EQ(cmd.vx, 0.5);
  EXPECT_EQ(cmd.gait, GaitId::kWalk);
  // half way outside the deadzone: half the speed
  const float half = static_cast<float>(config.deadzone + 0.5 * (1.0 - config.deadzone));
  mapper.Update(WithAxis(GamepadAxis::kLeftY, half), &cmd);
  EXPECT_NEAR(cmd.vx, -0.25, 1e-6);
  // left stick left: +vy (left); right stick left: +yaw rate (turn left)
  mapper.Update(WithAxis(GamepadAxis::kLeftX, -1.0f), &cmd);
  EXPECT_DOUBLE_EQ(cmd.vy, 0.2);
  EXPECT_DOUBLE_EQ(cmd.vx, 0.0);
  mapper.Update(WithAxis(GamepadAxis::kRightX, 1.0f), &cmd);
  EXPECT_DOUBLE_EQ(cmd.yaw_rate, -1.0);
  EXPECT_DOUBLE_EQ(cmd.vy, 0.0);
}

TEST(GamepadMapperTest, DeadzoneKeepsTheKeyboardCommand) {
  const ControllerConfig limits;
  GamepadMapper mapper(GamepadConfig{}, limits);
  OperatorCommand cmd;
  ApplyDriveKey('W', limits, &cmd);  // the keyboard set 0.1 m/s
  // a stick resting inside the deadzone neither drives nor stops
  GamepadState resting = WithAxis(GamepadAxis::kLeftY, 0.08f);
  resting.axes[static_cast<int>(GamepadAxis::kRightX)] = -0.1f;
  const GamepadEvents e = mapper.Update(resting, &cmd);
  EXPECT_FALSE(e.sticks_active);
  EXPECT_FALSE(e.changed);
  EXPECT_DOUBLE_EQ(cmd.vx, 0.1);
  EXPECT_DOUBLE_EQ(cmd.yaw_rate, 0.0);
}

TEST(GamepadMapperTest, SaturatesAtTheControllerLimits) {
  ControllerConfig limits;
  limits.max_vx = 0.3;
  limits.max_yaw_rate = 0.5;
  GamepadConfig config;
  config.vx.full_scale = -2.0;       // 2 m/s at full deflection: more than the limit
  config.yaw_rate.full_scale = -3.0;
  GamepadMapper mapper(config, limits);
  OperatorCommand cmd;
  GamepadState s = WithAxis(GamepadAxis::kLeftY, 1.0f);   // full back
  s.axes[static_cast<int>(GamepadAxis::kRightX)] = -1.0f;  // full left
  mapper.Update(s, &cmd);
  EXPECT_DOUBLE_EQ(cmd.vx, -0.3);
  EXPECT_DOUBLE_EQ(cmd.yaw_rate, 0.5);
}

TEST(GamepadMapperTest, ReleaseStopsAndStandsUnlessWalkWasPressed) {
  const ControllerConfig limits;
  GamepadMapper mapper(GamepadConfig{}, limits);
  OperatorCommand cmd;
  mapper.Update(WithAxis(GamepadAxis::kLeftY, -1.0f), &cmd);
  GamepadEvents e = mapper.Update(Centred(), &cmd);
  EXPECT_TRUE(e.changed);
  EXPECT_FALSE(e.sticks_active);
  EXPECT_DOUBLE_EQ(cmd.vx, 0.0);
  EXPECT_EQ(cmd.gait, GaitId::kStanding);
  // after the walk button, releasing the stick keeps stepping in place
  mapper.Update(WithButton(GamepadButton::kX), &cmd);
  EXPECT_EQ(cmd.gait, GaitId::kWalk);
  mapper.Update(WithAxis(GamepadAxis::kLeftY, -1.0f), &cmd);
  mapper.Update(Centred(), &cmd);
  EXPECT_DOUBLE_EQ(cmd.vx, 0.0);
  EXPECT_EQ(cmd.gait, GaitId::kWalk);
  // a second centred reading changes nothing
  EXPECT_FALSE(mapper.Update(Centred(), &cmd).changed);
}

// ---------------------------------------------------------------- buttons

TEST(GamepadMapperTest, ButtonsActOnPressEdgesOnly) {
  const ControllerConfig limits;
  GamepadMapper mapper(GamepadConfig{}, limits);
  OperatorCommand cmd;
  // a button held at the first reading is not a press
  GamepadEvents e = mapper.Update(WithButton(GamepadButton::kX), &cmd);
  EXPECT_FALSE(e.changed);
  EXPECT_EQ(cmd.gait, GaitId::kStanding);
  mapper.Update(Centred(), &cmd);
  // walk: press edge, then holding does nothing more
  e = mapper.Update(WithButton(GamepadButton::kX), &cmd);
  EXPECT_TRUE(e.changed);
  EXPECT_EQ(cmd.gait, GaitId::kWalk);
  e = mapper.Update(WithButton(GamepadButton::kX), &cmd);
  EXPECT_FALSE(e.changed);
  // stand: zero velocity, standing
  cmd.vx = 0.3;
  mapper.Update(Centred(), &cmd);
  e = mapper.Update(WithButton(GamepadButton::kA), &cmd);
  EXPECT_TRUE(e.changed);
  EXPECT_DOUBLE_EQ(cmd.vx, 0.0);
  EXPECT_EQ(cmd.gait, GaitId::kStanding);
  // damping, the way back from damping, reset
  EXPECT_FALSE(cmd.damp);
  mapper.Update(WithButton(GamepadButton::kB), &cmd);
  EXPECT_TRUE(cmd.damp);
  e = mapper.Update(WithButton(GamepadButton::kStart), &cmd);
  EXPECT_TRUE(e.leave_damping);
  EXPECT_FALSE(e.reset);
  e = mapper.Update(WithButton(GamepadButton::kStart), &cmd);
  EXPECT_FALSE(e.leave_damping);  // held
  e = mapper.Update(WithButton(GamepadButton::kBack), &cmd);
  EXPECT_TRUE(e.reset);
  EXPECT_FALSE(e.leave_damping);
  // Reset() forgets the previous reading: a held button is not a press afterwards
  mapper.Reset();
  e = mapper.Update(WithButton(GamepadButton::kBack), &cmd);
  EXPECT_FALSE(e.reset);
}

TEST(GamepadMapperTest, RemappedAndUnmappedButtons) {
  const ControllerConfig limits;
  GamepadConfig config;
  config.buttons.damping = GamepadButton::kRightBumper;
  config.buttons.walk = GamepadButton::kNone;
  GamepadMapper mapper(config, limits);
  OperatorCommand cmd;
  mapper.Update(Centred(), &cmd);
  mapper.Update(WithButton(GamepadButton::kB), &cmd);
  EXPECT_FALSE(cmd.damp);  // B no longer damps
  mapper.Update(WithButton(GamepadButton::kRightBumper), &cmd);
  EXPECT_TRUE(cmd.damp);
  mapper.Update(Centred(), &cmd);
  EXPECT_FALSE(mapper.Update(WithButton(GamepadButton::kX), &cmd).changed);
  EXPECT_EQ(cmd.gait, GaitId::kStanding);
}

// ---------------------------------------------------------------- config

TEST(GamepadConfigTest, FileListsEveryKeyAndHoldsTheDefaults) {
  test::ExpectEveryKeyPresent(GamepadConfig{}, kGamepadYaml);
  const GamepadConfig file = LoadGamepadConfig(kGamepadYaml, {});
  const GamepadConfig defaults;
  EXPECT_EQ(file.deadzone, defaults.deadzone);
  EXPECT_EQ(file.vx.axis, defaults.vx.axis);
  EXPECT_EQ(file.vx.full_scale, defaults.vx.full_scale);
  EXPECT_EQ(file.vy.axis, defaults.vy.axis);
  EXPECT_EQ(file.vy.full_scale, defaults.vy.full_scale);
  EXPECT_EQ(file.yaw_rate.axis, defaults.yaw_rate.axis);
  EXPECT_EQ(file.yaw_rate.full_scale, defaults.yaw_rate.full_scale);
  EXPECT_EQ(file.buttons.stand, defaults.buttons.stand);
  EXPECT_EQ(file.buttons.walk, defaults.buttons.walk);
  EXPECT_EQ(file.buttons.damping, defaults.buttons.damping);
  EXPECT_EQ(file.buttons.leave_damping, defaults.buttons.leave_damping);
  EXPECT_EQ(file.buttons.reset, defaults.buttons.reset);
}

TEST(GamepadConfigTest, OverridesApplyOnlyGamepadKeys) {
  const GamepadConfig c = LoadGamepadConfig(
      kGamepadYaml, {"gamepad.deadzone=0.2", "gamepad.buttons.damping=right_bumper",
                     "gamepad.vx.axis=right_y", "mpc.horizon=30"});
  EXPECT_DOUBLE_EQ(c.deadzone, 0.2);
  EXPECT_EQ(c.buttons.damping, GamepadButton::kRightBumper);
  EXPECT_EQ(c.vx.axis, GamepadAxis::kRightY);
  std::vector<std::string> gamepad;
  std::vector<std::string> run;
  SplitGamepadOverrides({"gamepad.deadzone=0.2", "mpc.horizon=30", "duration_s=2"}, &gamepad,
                        &run);
  EXPECT_EQ(gamepad, (std::vector<std::string>{"gamepad.deadzone=0.2"}));
  EXPECT_EQ(run, (std::vector<std::string>{"mpc.horizon=30", "duration_s=2"}));
}

// every bad input names the file (or --set), the key and the reason
void ExpectConfigError(const std::string& yaml, const std::string& key,
                       const std::string& reason) {
  GamepadConfig config;
  try {
    io::LoadYamlString(yaml, &config, "pad.yaml");
    FAIL() << "no error for: " << yaml;
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("pad.yaml"), std::string::npos) << what;
    EXPECT_NE(what.find(key), std::string::npos) << what;
    EXPECT_NE(what.find(reason), std::string::npos) << what;
  }
}

TEST(GamepadConfigTest, BadInputIsAConfigError) {
  ExpectConfigError("deadzon: 0.2\n", "deadzon", "did you mean 'deadzone'");
  ExpectConfigError("buttons:\n  jump: a\n", "buttons.jump", "unknown key");
  ExpectConfigError("buttons:\n  stand: triangle\n", "buttons.stand", "triangle");
  ExpectConfigError("vx:\n  axis: left_z\n", "vx.axis", "left_z");
  ExpectConfigError("deadzone: 1.5\n", "deadzone", "must be in");
  try {
    LoadGamepadConfig(kGamepadYaml, {"gamepad.buttons.stnad=a"});
    FAIL() << "no error for an unknown --set key";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("--set"), std::string::npos) << what;
    EXPECT_NE(what.find("stnad"), std::string::npos) << what;
  }
  EXPECT_THROW(LoadGamepadConfig("/nonexistent/gamepad.yaml", {}), ConfigError);
}

}  // namespace
}  // namespace hector::viewer

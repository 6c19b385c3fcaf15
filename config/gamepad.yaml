# Gamepad mapping of `hector view` (src/hector/viewer/operator_input.h, GamepadConfig).
# Default: Logitech F710 in XInput mode (switch on the back at X), which GLFW's gamepad API
# names with Xbox buttons. Axes: left_x left_y right_x right_y left_trigger right_trigger
# (sticks in [-1, 1], +x right, +y DOWN). Buttons: a b x y left_bumper right_bumper back
# start guide left_thumb right_thumb dpad_up dpad_right dpad_down dpad_left, or none.
# Any key can be set on the command line: hector view --set gamepad.deadzone=0.2
deadzone: 0.12             # stick deflection ignored around the centre [0, 1)
vx:                        # forward speed, yaw frame [m/s]: left stick up
  axis: left_y
  full_scale: -0.5         # m/s at full deflection (stick y is +1 down, so negative)
vy:                        # lateral speed, + left [m/s]: left stick left
  axis: left_x
  full_scale: -0.2
yaw_rate:                  # yaw rate, + left [rad/s]: right stick left
  axis: right_x
  full_scale: -1.0
buttons:
  stand: a                 # zero velocity, standing gait
  walk: x                  # stepping gait, also at zero velocity
  damping: b               # e-stop: latched joint damping
  leave_damping: start     # the way back from damping
  reset: back              # reset the simulation (like backspace)

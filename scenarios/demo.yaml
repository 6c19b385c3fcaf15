# Main demo (README, `./setup.sh --demo`): HECTOR stands, starts walking, walks forward at
# 0.6 m/s on its force-and-moment MPC in MuJoCo, then turns left, headless. Writes log.csv,
# metrics.json and PNG plots into out/demo.
name: demo
description: humanoid walking at 0.6 m/s, then turning at 1 rad/s, on the MPC
robot: humanoid
duration_s: 12.0
initial:
  keyframe: stand
control:
  state_source: estimator
  commands:
    - {t: 0.0}
    - {t: 1.5, vx: 0.6, gait: walk, ramp_s: 1.0}
    - {t: 9.0, vx: 0.3, yaw_rate: 1.0, ramp_s: 0.5}
pass:
  must_not_fall: true
  target_speed: 0.6
  speed_tolerance: 0.05
  speed_window: [3.0, 9.0]

# SPEC section 10 "walk": 0.6 m/s forward for 15 s on flat ground.
name: walk
description: humanoid walking forward at 0.6 m/s on flat ground
robot: humanoid
duration_s: 15.0
initial:
  keyframe: stand
control:
  state_source: estimator
  commands:
    - {t: 0.0}
    - {t: 1.5, vx: 0.6, gait: walk, ramp_s: 1.0}
pass:
  must_not_fall: true
  target_speed: 0.6
  speed_tolerance: 0.05
  speed_window: [3.0, 15.0]
  max_lateral_drift: 0.2
  max_heading_error: 0.15

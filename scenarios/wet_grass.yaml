# SPEC section 10 "wet grass": slippery (mu 0.4), slightly soft ground with loose random
# slats on it, walked over blind at 0.6 m/s; crosses the slat field + 0.5 m without a fall,
# for each of three layouts.
name: wet_grass
description: humanoid walking blind at 0.6 m/s on wet grass (mu 0.4, soft) with loose slats
robot: humanoid
duration_s: 10.0
initial:
  keyframe: stand
terrain:
  type: wet_grass
  friction: 0.4
control:
  state_source: estimator
  commands:
    - {t: 0.0}
    - {t: 1.5, vx: 0.6, gait: walk, ramp_s: 1.0}
pass:
  must_not_fall: true
  cross: true
trials:
  key: terrain.random_seed
  values: [0, 1, 2]
  min_pass_fraction: 1.0

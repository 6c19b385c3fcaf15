# SPEC section 10 "random slats": 12 loose slats (0.5 x 0.05 x 0.02 m, 0.3 kg) dropped at
# random over x in [0.5, 3] m, some on top of each other, walked over blind at 0.6 m/s; one
# trial per layout seed, at least 90 % of the seeds must cross (the end of the slat field +
# 0.5 m) without a fall.
name: random_slats
description: humanoid walking blind at 0.6 m/s over randomly placed loose slats, 10 layouts
robot: humanoid
duration_s: 10.0
initial:
  keyframe: stand
terrain:
  type: random_slats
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
  values: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
  min_pass_fraction: 0.9

# SPEC section 10 "carry 2.5 kg" (P Figs. "walking over random and unstable wood slats with
# 2.5 kg payload" and "dynamic turning with 2.5 kg payload"): holding 2.5 kg (two batteries)
# from t = 1 s, the humanoid walks blind at 0.6 m/s over 12 randomly placed loose slats (as
# random_slats.yaml), then turns at 1.5 rad/s while walking slowly. One trial per slat layout;
# pass: at least 90 % of the layouts cross (the end of the slat field + 0.5 m) without a fall.
name: carry_2p5kg
description: humanoid with 2.5 kg walking over random loose slats at 0.6 m/s, then turning
robot: humanoid
duration_s: 12.0
initial:
  keyframe: stand
terrain:
  type: random_slats
control:
  state_source: estimator
  commands:
    - {t: 0.0}
    - {t: 1.5, vx: 0.6, gait: walk, ramp_s: 1.0}
    - {t: 8.0, vx: 0.2, yaw_rate: 1.5, ramp_s: 1.0}
payloads:
  - {t_pick: 1.0, mass: 2.5, size: [0.2, 0.1, 0.1]}
pass:
  must_not_fall: true
  cross: true
trials:
  key: terrain.random_seed
  values: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
  min_pass_fraction: 0.9

# SPEC section 10 "slats": stacked loose wooden slats 2, 4 and 6 cm high (1, 2 and 3 loose
# boards) across the path, walked over blind at 0.6 m/s; crosses = the trunk passes the back
# edge of the last slat + 0.5 m without a fall.
name: biped_slats
description: biped walking blind at 0.6 m/s over stacked loose slats 2, 4 and 6 cm high
robot: biped
duration_s: 10.0
initial:
  keyframe: stand
terrain:
  type: slats
  slat_heights: [0.02, 0.04, 0.06]
control:
  state_source: estimator
  commands:
    - {t: 0.0}
    - {t: 1.5, vx: 0.6, gait: walk, ramp_s: 1.0}
pass:
  must_not_fall: true
  cross: true

# SPEC section 10 "slope": up and down an 18 deg slope (mu 0.7), walking blind at 0.4 m/s:
# up ramp from x = 0.8 m, 1 m plateau, down ramp to x = 4.65 m; crosses = the trunk passes the
# bottom of the down ramp + 0.5 m without a fall.
name: biped_slope
description: biped walking up and down an 18 deg slope (mu 0.7) at 0.4 m/s, blind
robot: biped
duration_s: 20.0
initial:
  keyframe: stand
terrain:
  type: slope
  slope_deg: 18.0
  friction: 0.7
control:
  state_source: estimator
  commands:
    - {t: 0.0}
    - {t: 1.5, vx: 0.4, gait: walk, ramp_s: 1.0}
pass:
  must_not_fall: true
  cross: true                # past the bottom of the down ramp (4.65 m) + 0.5 m

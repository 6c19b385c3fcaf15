# SPEC section 10 "biped" (turn part): yaw-rate steps reaching +2.0 and -1.75 rad/s while stepping in
# place, each held for 4 s; pass: yaw-rate RMSE per hold (first 1 s excluded) < 0.25 rad/s.
name: biped_turn
description: biped form (no arms) turning in place at +2.0 rad/s, then -1.75 rad/s
robot: biped
duration_s: 16.0
initial:
  keyframe: stand
control:
  state_source: estimator
  commands:
    - {t: 0.0}
    - {t: 1.5, gait: step_in_place}
    - {t: 2.0, yaw_rate: 2.0, ramp_s: 1.0}
    - {t: 7.0, yaw_rate: -1.75, ramp_s: 1.5}
    - {t: 12.5, yaw_rate: 0.0, ramp_s: 1.0}
pass:
  must_not_fall: true
  yaw_rate_rmse: 0.25
  yaw_rate_settle_s: 1.0

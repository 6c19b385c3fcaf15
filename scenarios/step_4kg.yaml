# SPEC section 10 "step 4 kg" (P Fig. "stepping in-place while carrying 4 kg"): the hands are
# given a 4 kg box at t = 1.5 s in double stance, the robot steps in place from t = 2 s for
# 10 s with it. Pass: no fall.
name: step_4kg
description: humanoid stepping in place 10 s holding a 4 kg box
robot: humanoid
duration_s: 12.0
initial:
  keyframe: stand
control:
  state_source: estimator
  commands:
    - {t: 0.0}
    - {t: 2.0, gait: step_in_place}
payloads:
  - {t_pick: 1.5, mass: 4.0, size: [0.15, 0.15, 0.15]}
pass:
  must_not_fall: true

# SPEC section 10 "carry 8 kg" (P Fig. "balancing in-place while carrying 8 kg", 50 % of the
# robot's mass): in double stance the hands are given an 8 kg box at t = 2 s (a real MuJoCo
# body welded to both forearms, sim/payload.h) and hold it for 10 s. Pass: no fall, and the
# torques within limits as SPEC defines it (commanded |tau| before saturation <= 90 % of
# peak, saturated in under 1 % of ticks).
name: carry_8kg
description: humanoid standing 10 s holding an 8 kg box in both hands
robot: humanoid
duration_s: 12.0
initial:
  keyframe: stand
control:
  state_source: estimator
payloads:
  - {t_pick: 2.0, mass: 8.0, size: [0.2, 0.2, 0.2]}
pass:
  must_not_fall: true
  torque_fraction: 0.9
  saturation_fraction: 0.01

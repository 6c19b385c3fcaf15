# SPEC section 10 "stand": 20 s of double stance on the MPC; CoM drift < 1 cm, no fall.
name: stand
description: humanoid balancing in double stance on the force-and-moment MPC for 20 s
robot: humanoid
duration_s: 20.0
initial:
  keyframe: stand
control:
  state_source: estimator
pass:
  must_not_fall: true
  max_com_drift: 0.01
  drift_start_time: 1.5   # after the 1 s stand-up blend

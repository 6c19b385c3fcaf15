# SPEC section 10 "push": pushes at the trunk CoM while balancing in double stance on the MPC:
# 30 N x 0.1 s in +x and -x, 40 N x 0.1 s in +y and -y, then sustained 20 N for 1 s in +x;
# one trial each, 4 s apart (the sustained 20 N +-y and 10 N -x pushes are in
# push_sustained.yaml). Pass: the CoM is back within 2 cm within 2 s of each push's end, no
# stance foot slips more than 1 cm, no fall.
name: push
description: impulsive and sustained pushes at the trunk CoM in double stance
robot: humanoid
duration_s: 22.0
initial:
  keyframe: stand
control:
  state_source: estimator
disturbances:
  - {t: 2.0, duration: 0.1, force: [30, 0, 0]}
  - {t: 6.0, duration: 0.1, force: [-30, 0, 0]}
  - {t: 10.0, duration: 0.1, force: [0, 40, 0]}
  - {t: 14.0, duration: 0.1, force: [0, -40, 0]}
  - {t: 18.0, duration: 1.0, force: [20, 0, 0]}
pass:
  must_not_fall: true
  max_recovery_error: 0.02
  recovery_time: 2
  max_foot_slip: 0.01

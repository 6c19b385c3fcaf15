# SPEC section 10 "push", sustained part: 20 N for 1 s at the trunk CoM in +y, in -y, and
# 10 N for 1 s in -x, in double stance on the MPC, 4 s apart. Pass as push.yaml.
name: push_sustained
description: sustained 20 N lateral and 10 N backward pushes at the trunk CoM in double stance
robot: humanoid
duration_s: 14.0
initial:
  keyframe: stand
control:
  state_source: estimator
disturbances:
  - {t: 2.0, duration: 1.0, force: [0, 20, 0]}
  - {t: 6.0, duration: 1.0, force: [0, -20, 0]}
  - {t: 10.0, duration: 1.0, force: [-10, 0, 0]}
pass:
  must_not_fall: true
  max_recovery_error: 0.02
  recovery_time: 2
  max_foot_slip: 0.01

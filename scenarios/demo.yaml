# Main demo (README). For now: HECTOR held in its stand pose by a joint-space PD in MuJoCo.
# It exercises the plant, the logs and the pass checks; it is not the product controller.
name: demo
description: humanoid held standing by the joint PD fixture for 5 s
robot: humanoid
duration_s: 5.0
initial:
  keyframe: stand
control:
  state_source: ground_truth
pass:
  must_not_fall: true
  max_com_drift: 0.02

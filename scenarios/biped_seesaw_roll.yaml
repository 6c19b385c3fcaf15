# SPEC section 10 "seesaw": double stance while the plate under the left foot tilts +-5 deg
# (roll) at 0.5 Hz for 20 s: no fall, CoM drift < 2 cm, stance feet slip < 1 cm.
name: biped_seesaw_roll
description: biped balancing while the plate under one foot tilts +-5 deg in roll at 0.5 Hz
robot: biped
duration_s: 20.0
initial:
  keyframe: stand
terrain:
  type: seesaw
  seesaw_axis: roll
  seesaw_amplitude_deg: 5.0
  seesaw_frequency_hz: 0.5
control:
  state_source: estimator
pass:
  must_not_fall: true
  max_com_drift: 0.02
  drift_start_time: 1.5
  max_foot_slip: 0.01

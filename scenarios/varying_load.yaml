# SPEC section 10 "varying load" (P Fig. "loco-manipulation with time-varying load"): the
# humanoid walks at 0.4 m/s for 20 s holding a container whose mass varies in [0.5, 4] kg
# (filled from 0.5 to 4 kg in 6 s, emptied in 6 s, filled again; the plant scales the body's
# mass and inertia, sim/payload.h). Pass: no fall over the whole run.
name: varying_load
description: humanoid walking 20 s at 0.4 m/s while the held mass varies in [0.5, 4] kg
robot: humanoid
duration_s: 22.0
initial:
  keyframe: stand
control:
  state_source: estimator
  commands:
    - {t: 0.0}
    - {t: 2.0, vx: 0.4, gait: walk, ramp_s: 1.0}
payloads:
  - t_pick: 1.5
    size: [0.15, 0.15, 0.2]
    mass_profile: [[2.0, 0.5], [8.0, 4.0], [14.0, 0.5], [20.0, 4.0]]
pass:
  must_not_fall: true

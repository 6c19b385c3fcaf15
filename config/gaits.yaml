# Gait library (SPEC section 8). Keys are the fields of gait::GaitLibrary and gait::GaitConfig
# (src/hector/gait/gait_scheduler.h, contact_schedule.h). A leg is in stance while its phase
# frac((t - t0) / period + phase_offset) < duty.
standing:
  period: 0.4
  duty: 1.0
  phase_offset: [0.0, 0.0]
  standing: true
  swing_height: 0.0             # m, unused (no swing)
walk:
  period: 0.4                   # s, walking periods must lie in [min_period, max_period]
  duty: 0.5
  phase_offset: [0.0, 0.5]      # left, right
  standing: false
  swing_height: 0.10            # m, apex above the higher of liftoff and touchdown (6 cm slats)
step_in_place:                  # 0.5 s, duty 0.6 (double support) turns more smoothly
  period: 0.5
  duty: 0.6
  phase_offset: [0.0, 0.5]
  standing: false
  swing_height: 0.08            # m
min_period: 0.3                 # s
max_period: 0.7                 # s
first_swing_leg: 0              # 0 left, 1 right: first leg to lift when walking starts
start_delay: 0.0                # s, from a walk request to the first liftoff

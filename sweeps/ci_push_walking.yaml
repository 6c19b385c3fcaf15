# CI push sweep, walking (issue #18 item 5, tests/sweep/ci_push_sweep_test.sh): walk.yaml (0.6 m/s
# forward, estimator) pushed once at the trunk CoM with SPEC section 10's impulses (3 and 4 N s,
# 0.1 s) in a random direction at a random gait phase, 2 s or more after the first liftoff.
# Pass: no fall until the end of the run (2.5 s or more after the push); the speed, lateral
# drift and heading criteria of walk.yaml are off, since a push moves the robot off its path.
name: ci_push_walking
base: ../scenarios/walk.yaml
trials: 40
seed: 18
timeout_s: 300
set:
  - duration_s=6.5
  - pass.target_speed=null
  - pass.speed_tolerance=null
  - pass.max_lateral_drift=null
  - pass.max_heading_error=null
push:
  direction_deg: {uniform: [0, 360]}
  impulse: {choice: [3, 4]}
  duration: 0.1
  phase: {uniform: [0, 1]}
  phase_after_s: 2.0
draws:
  - {key: sim.seed, integer: [1, 1000000]}
bins:
  - {value: push.direction_deg, edges: [0, 90, 180, 270, 360]}
  - {value: push.impulse}
  - {value: push.phase, edges: [0, 0.25, 0.5, 0.75, 1]}

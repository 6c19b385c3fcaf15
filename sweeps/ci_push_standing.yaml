# CI push sweep, standing (issue #18 item 5, tests/sweep/ci_push_sweep_test.sh): SPEC section 10's
# impulses (30 N x 0.1 s = 3 N s, 40 N x 0.1 s = 4 N s) at the trunk CoM in a random direction,
# in double stance on the MPC with the estimator. Pass: push.yaml's (CoM back within 2 cm
# within 2 s, no stance foot slip > 1 cm, no fall). Short runs: push at 2.0 to 2.4 s, 4.7 s.
name: ci_push_standing
base: ../scenarios/push.yaml
trials: 40
seed: 18
timeout_s: 300
set: [duration_s=4.7]
push:
  direction_deg: {uniform: [0, 360]}
  impulse: {choice: [3, 4]}
  duration: 0.1
  start: {uniform: [2.0, 2.4]}
draws:
  - {key: sim.seed, integer: [1, 1000000]}
bins:
  - {value: push.direction_deg, edges: [0, 90, 180, 270, 360]}
  - {value: push.impulse}

# Push sweep walking (issue #18 item 5, docs/sweeps.md): walk.yaml (0.6 m/s) pushed once at the
# trunk CoM, 0.1 s, in a random direction at a random gait phase (2 s or more after the first
# liftoff), with SPEC section 10's impulses (3 and 4 N s) and 1.5x them, a random forward
# speed and turn rate, sensor seed and the plant model errors of push_standing.yaml. Pass: no
# fall until the end (walk.yaml's speed, drift and heading criteria off: the push moves the
# robot off its path).
#   hector sweep sweeps/push_walking.yaml --out out/push_walking --jobs 2
name: push_walking
base: ../scenarios/walk.yaml
trials: 1000
seed: 1
timeout_s: 600
set:
  - duration_s=6.5
  - pass.target_speed=null
  - pass.speed_tolerance=null
  - pass.max_lateral_drift=null
  - pass.max_heading_error=null
push:
  direction_deg: {uniform: [0, 360]}
  impulse: {choice: [3, 4, 4.5, 6]}
  duration: 0.1
  phase: {uniform: [0, 1]}
  phase_after_s: 2.0
draws:
  - {key: "control.commands[1].vx", uniform: [0.3, 0.6]}
  - {key: "control.commands[1].yaw_rate", uniform: [-0.3, 0.3]}
  - {key: sim.seed, integer: [1, 1000000]}
  - {key: sim.model_error.trunk_mass_scale, uniform: [0.9, 1.1]}
  - {key: "sim.model_error.trunk_com_offset[0]", uniform: [-0.02, 0.02]}
  - {key: "sim.model_error.trunk_com_offset[1]", uniform: [-0.02, 0.02]}
  - {key: sim.model_error.trunk_inertia_scale, uniform: [0.8, 1.2]}
  - {key: sim.model_error.motor_strength, uniform: [0.9, 1.1]}
  - {key: terrain.friction, uniform: [0.6, 1.0]}
  - {key: sim.command_latency_ticks, integer: [1, 2]}
bins:
  - {value: push.direction_deg, edges: [0, 45, 90, 135, 180, 225, 270, 315, 360]}
  - {value: push.impulse}
  - {value: push.phase, edges: [0, 0.25, 0.5, 0.75, 1]}

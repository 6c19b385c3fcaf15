# Push sweep standing (issue #18 item 5, docs/sweeps.md): push.yaml's balance pushed once at the
# trunk CoM, 0.1 s, in a random direction (W, from +x forward towards +y left), with SPEC
# section 10's impulses (3 and 4 N s) and 1.5x them (4.5 and 6 N s), random start time and
# sensor-noise seed, and plant model errors (trunk mass +-10 %, CoM offset +-2 cm, inertia
# +-20 %, ground friction 0.6 to 1.0, motor strength +-10 %, one or two ticks of command
# latency). Pass: push.yaml's.
#   hector sweep sweeps/push_standing.yaml --out out/push_standing --jobs 2
name: push_standing
base: ../scenarios/push.yaml
trials: 1000
seed: 1
timeout_s: 600
set: [duration_s=4.7]
push:
  direction_deg: {uniform: [0, 360]}
  impulse: {choice: [3, 4, 4.5, 6]}
  duration: 0.1
  start: {uniform: [2.0, 2.4]}
draws:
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

# Push capacity standing (issue #18 item 3, docs/sweeps.md): per direction (every 15 deg, in W
# from +x forward towards +y left) the largest 0.1 s impulse at the trunk CoM that push.yaml's
# balance survives, by bisection on [0, 12] N s to 0.5 N s. Survival is push.yaml's pass: the
# CoM back within 2 cm within 2 s of the push's end, no stance foot slip > 1 cm, no fall.
#   hector sweep --capacity sweeps/capacity_standing.yaml --out out/capacity_standing --jobs 2
name: capacity_standing
base: ../scenarios/push.yaml
set: [duration_s=4.5]
timeout_s: 600
direction_step_deg: 15
duration: 0.1
start: 2.0
impulse_max: 12
tolerance: 0.5
marks: [3, 4]

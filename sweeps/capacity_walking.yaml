# Push capacity walking at 0.5 m/s (issue #18 item 3, docs/sweeps.md): walk.yaml with vx 0.5,
# pushed once at four gait phases (0: the first swing leg, the left, lifts off; phase -> time
# through the walk period of config/gaits.yaml, 2 s or more after the first liftoff), per
# direction every 15 deg the largest 0.1 s impulse survived, by bisection on [0, 24] N s to
# 1.5 N s. Survival: no fall until the end of the run (2 s or more after the push); the speed,
# drift and heading criteria of walk.yaml are off (a push moves the robot off its path).
#   hector sweep --capacity sweeps/capacity_walking.yaml --out out/capacity_walking --jobs 2
name: capacity_walking
base: ../scenarios/walk.yaml
set:
  - duration_s=6.5
  - control.commands[1].vx=0.5
  - pass.target_speed=null
  - pass.speed_tolerance=null
  - pass.max_lateral_drift=null
  - pass.max_heading_error=null
timeout_s: 600
direction_step_deg: 15
duration: 0.1
phases: [0, 0.25, 0.5, 0.75]
phase_after_s: 2.0
impulse_max: 24
tolerance: 1.5
marks: [3, 4]

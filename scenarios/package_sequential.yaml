# issue #15 "package", the same task as separate phases for the comparison with package.yaml:
# pick the 2 kg package from the table and lift it, then turn 90 deg to the left stepping in
# place, then stop, reach out and drop it on the conveyor. Same table, conveyor, payload, arm
# ramps (0.8 s a move) and yaw rate (0.8 rad/s, 0.5 s ramps) as package.yaml. Pass: no fall,
# the package ends resting on the conveyor; payloads[0].landing_time_s is the total time.
name: package_sequential
description: humanoid picks 2 kg from a table, then turns 90 deg, then drops it on a conveyor
robot: humanoid
duration_s: 11.5
initial:
  keyframe: stand
terrain:
  type: flat
  objects:
    - {type: table, position: [0.32, 0.0, 0.40], size: [0.40, 0.50, 0.40]}
    - {type: conveyor, position: [0.0, 0.37, 0.40], size: [3.0, 0.50, 0.40], speed: 0.1}
payloads:
  - {t_pick: 2.6, t_drop: 7.9, mass: 2.0, shape: box, size: [0.15, 0.18, 0.15],
     position: [0.22, 0.0, 0.475], r_o: [0.20, 0.0, -0.10]}
control:
  state_source: estimator
  commands:
    - {t: 0.0}
    # pick: reach, grasp at 2.6 s, lift to the carry pose
    - {t: 1.5, ramp_s: 1.0, hands: {left: [0.22, 0.10, -0.117], right: [0.22, -0.10, -0.117]}}
    - {t: 2.7, ramp_s: 0.8, hands: {left: [0.20, 0.10, -0.08], right: [0.20, -0.10, -0.08]}}
    # turn: step in place at 0.8 rad/s for 90 deg, then stand
    - {t: 3.6, gait: step_in_place, yaw_rate: 0.8, ramp_s: 0.5}
    - {t: 5.56, yaw_rate: 0.0, ramp_s: 0.5}
    - {t: 6.4, gait: standing}
    # drop: reach out over the conveyor, released at 7.9 s, hands back
    - {t: 7.0, ramp_s: 0.8, hands: {left: [0.35, 0.10, 0.05], right: [0.35, -0.10, 0.05]}}
    - {t: 8.1, ramp_s: 0.8,
       hands: {left: [0.096, 0.119, -0.203], right: [0.096, -0.119, -0.203]}}
pass:
  must_not_fall: true
  payload_rests_on: conveyor

# issue #15 "package": pick a 2 kg package from a table in front, turn 90 deg to the left while
# stepping in place with the package lifted, and drop it on a conveyor at the robot's left
# (W +y) that carries it away along W x. The arm moves and the turn overlap; the same task
# as three separate phases is package_sequential.yaml, with the same arm ramps (0.8 s a move)
# and the same yaw rate (0.8 rad/s, 0.5 s ramps). Pass: no fall, the package ends resting on
# the conveyor; metrics.json gives the package's release and touchdown times (payloads[0].
# landing_time_s is the task's total time).
name: package
description: humanoid picks 2 kg from a table, turns 90 deg while stepping, drops it on a conveyor
robot: humanoid
duration_s: 9.0
initial:
  keyframe: stand
terrain:
  type: flat
  objects:
    # table top 0.40 m high in front (x 0.12 .. 0.52 m); the robot's hands reach its near half
    - {type: table, position: [0.32, 0.0, 0.40], size: [0.40, 0.50, 0.40]}
    # conveyor on the left, y 0.12 .. 0.62 m, 3 m long, belt at 0.1 m/s along W x
    - {type: conveyor, position: [0.0, 0.37, 0.40], size: [3.0, 0.50, 0.40], speed: 0.1}
payloads:
  - {t_pick: 2.6, t_drop: 5.3, mass: 2.0, shape: box, size: [0.15, 0.18, 0.15],
     position: [0.22, 0.0, 0.475], r_o: [0.20, 0.0, -0.10]}
control:
  state_source: estimator
  commands:
    - {t: 0.0}
    # reach the package on the table (hands at its sides)
    - {t: 1.5, ramp_s: 1.0, hands: {left: [0.22, 0.10, -0.117], right: [0.22, -0.10, -0.117]}}
    # picked at 2.6 s: lift it to the carry pose while starting to step and turn
    - {t: 2.7, gait: step_in_place, yaw_rate: 0.8, ramp_s: 0.5,
       hands: {left: [0.20, 0.10, -0.08], right: [0.20, -0.10, -0.08], ramp_s: 0.8}}
    # reach out over the conveyor during the end of the turn
    - {t: 4.2, yaw_rate: 0.8,
       hands: {left: [0.35, 0.10, 0.05], right: [0.35, -0.10, 0.05], ramp_s: 0.8}}
    - {t: 4.66, yaw_rate: 0.0, ramp_s: 0.5}
    # released at 5.3 s; hands back, stepping ends
    - {t: 5.5, ramp_s: 0.8,
       hands: {left: [0.096, 0.119, -0.203], right: [0.096, -0.119, -0.203]}}
    - {t: 6.0, gait: standing}
pass:
  must_not_fall: true
  payload_rests_on: conveyor

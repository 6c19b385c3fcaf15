# issue #15 "throw": throw a 2 kg ball forward while stepping in place. The ball is handed
# over between the hands at 2 s, the arms wind up low and back, then swing forward and up in
# 0.4 s (quintic ramp, peak hand speed about 1.8 m/s) and the grip opens at 3.72 s, near the
# swing's peak speed, so the ball leaves with the hands' velocity. Pass: no fall up to 5 s
# after the release. metrics.json gives the release speed and the landing distance (first
# ground contact, horizontal, from the release point and from the trunk at the release).
name: throw
description: humanoid throws a 2 kg ball while stepping in place, balanced 5 s after
robot: humanoid
duration_s: 8.8
initial:
  keyframe: stand
payloads:
  - {t_pick: 2.0, t_drop: 3.72, mass: 2.0, shape: ball, size: [0.12, 0.12, 0.12],
     r_o: [0.15, 0.0, -0.15]}
control:
  state_source: estimator
  commands:
    - {t: 0.0}
    - {t: 1.5, gait: step_in_place}
    # wind up: hands low and back
    - {t: 2.5, ramp_s: 0.8, hands: {left: [0.0, 0.09, -0.20], right: [0.0, -0.09, -0.20]}}
    # swing forward and up; released at 3.72 s
    - {t: 3.5, ramp_s: 0.4, hands: {left: [0.30, 0.09, 0.05], right: [0.30, -0.09, 0.05]}}
    # hands back to the nominal pose
    - {t: 4.0, ramp_s: 0.8,
       hands: {left: [0.096, 0.119, -0.203], right: [0.096, -0.119, -0.203]}}
pass:
  must_not_fall: true
  min_duration: 8.72

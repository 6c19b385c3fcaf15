# PD stand fixture (a joint-space PD hold of the stand pose, used with use_fixture: true).
# Keys are the fields of control::StandPdConfig (src/hector/control/fixtures/stand_pd.h).
kp_leg: 500.0               # N m/rad, leg joint stiffness
kd_leg: 8.0                 # N m s/rad, leg joint damping
kp_arm: 40.0                # N m/rad, arm joint stiffness
kd_arm: 1.0                 # N m s/rad, arm joint damping
ramp_time: 1.0              # s, blend from the measured pose to the stand pose

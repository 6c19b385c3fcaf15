# State estimation (SPEC section 9, issue #13): the seam between the sensors and the
# controller's state (StateSource), the ground-truth source of simulator runs, the attitude
# filter and the linear Kalman filter of trunk and feet with delayed VIO fusion, and the
# estimator as a state source (leg kinematics from the robot model). Reads robot/ types and
# the robot model only: no MuJoCo, sim or control.
hector_add_library(estimation SOURCES attitude_filter.cc imu_gate.cc state_estimator.cc estimator_source.cc
                   DEPS hector_common hector_robot hector_model)

# State estimation (SPEC section 9, issue #13): attitude filter and the linear Kalman filter of
# trunk and feet with delayed VIO fusion. Reads robot/ types only: no MuJoCo, sim or control.
hector_add_library(estimation SOURCES attitude_filter.cc state_estimator.cc
                   DEPS hector_common hector_robot)

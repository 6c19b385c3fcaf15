# State estimator (src/hector/estimation) on synthetic sensor streams (synthetic_walk.h).
hector_add_test(estimation_test SOURCES attitude_filter_test.cc state_estimator_test.cc imu_gate_test.cc
  DEPS hector_estimation hector_test_support)
# the estimator behind the StateSource seam, in closed loop with the plant and the controller
hector_add_test(estimation_closed_loop_test SOURCES estimator_source_test.cc
  DEPS hector_estimation hector_scenario hector_test_support LABELS sim)

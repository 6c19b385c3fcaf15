# State estimator (src/hector/estimation) on synthetic sensor streams (synthetic_walk.h).
hector_add_test(estimation_test SOURCES attitude_filter_test.cc state_estimator_test.cc
  DEPS hector_estimation hector_test_support)

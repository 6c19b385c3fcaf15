# Robot model, kinematics and SRBD parameters (src/hector/model), checked against MuJoCo on the
# project's MJCF (the test links hector_sim; the model library itself never does).
hector_add_test(model_test
  SOURCES robot_model_test.cc kinematics_test.cc srbd_params_test.cc leg_motion_test.cc
  DEPS hector_model hector_sim hector_test_support LABELS unit)

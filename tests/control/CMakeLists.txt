# Low-level control (src/hector/control): unit tests, and the quasi-static stance test in
# MuJoCo (SPEC section 7). The tests load the repository's MJCF models through hector_sim.
hector_add_test(control_test
  SOURCES chain_gravity_test.cc stance_leg_test.cc swing_leg_test.cc arm_control_test.cc
          joint_limits_test.cc gains_config_test.cc wrench_observer_test.cc
          stand_pd_controller_test.cc leg_momentum_plan_test.cc balance_setpoint_test.cc contact_estimator_test.cc
          ground_plane_test.cc friction_estimator_test.cc step_recovery_test.cc payload_estimator_test.cc
  DEPS hector_control hector_sim hector_io hector_test_support)
hector_add_test(control_sim_test SOURCES stance_sim_test.cc
  DEPS hector_control hector_sim hector_test_support LABELS sim)
# state machine transitions, and the product controller in closed loop with the plant
hector_add_test(control_fsm_test SOURCES fsm/fsm_test.cc DEPS hector_control)
hector_add_test(control_closed_loop_test SOURCES hector_controller_test.cc
  DEPS hector_control hector_sim hector_io hector_test_support LABELS sim)

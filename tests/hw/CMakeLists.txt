hector_add_test(hw_test
  SOURCES crc32_test.cc protocol_test.cc
  DEPS hector_hw hector_io hector_test_support)

# robot-side safety and the real-time loop driver
hector_add_test(hw_robot_test
  SOURCES robot_safety_test.cc rt_loop_test.cc udp_robot_test.cc
  DEPS hector_hw_robot hector_test_support)
# the simulated robot behind the link and a short soak (MuJoCo)
hector_add_test(hw_sim_test
  SOURCES robot_server_test.cc soak_test.cc
  DEPS hector_hw_sim hector_test_support LABELS sim)

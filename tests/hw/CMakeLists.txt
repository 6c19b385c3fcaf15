hector_add_test(hw_test
  SOURCES crc32_test.cc protocol_test.cc link_stats_test.cc udp_link_test.cc
          fault_injector_test.cc transmission_test.cc telemetry_test.cc
  DEPS hector_hw hector_io yaml-cpp hector_test_support)

# robot-side safety, the real-time loop driver and the robot interface over UDP
hector_add_test(hw_robot_test
  SOURCES robot_safety_test.cc rt_loop_test.cc udp_robot_test.cc
  DEPS hector_hw_robot hector_test_support)
# the simulated robot behind the link and a short soak (MuJoCo)
hector_add_test(hw_sim_test
  SOURCES robot_server_test.cc soak_test.cc
  DEPS hector_hw_sim hector_test_support LABELS sim)

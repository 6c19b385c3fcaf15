hector_add_test(hw_test
  SOURCES crc32_test.cc protocol_test.cc link_stats_test.cc udp_link_test.cc
          fault_injector_test.cc transmission_test.cc telemetry_test.cc
  DEPS hector_hw hector_io yaml-cpp hector_test_support)

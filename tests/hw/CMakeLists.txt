hector_add_test(hw_test
  SOURCES crc32_test.cc protocol_test.cc
  DEPS hector_hw hector_io hector_test_support)

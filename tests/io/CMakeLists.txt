hector_add_test(io_test
  SOURCES yaml_reader_test.cc yaml_writer_test.cc override_test.cc key_list_test.cc
          csv_log_test.cc json_writer_test.cc scenario_config_test.cc yaml_util_test.cc
          subprocess_test.cc
  DEPS hector_io hector_test_support)

hector_add_library(scenario SOURCES metrics.cc command_script.cc payloads.cc closed_loop.cc control_log.cc runner.cc log_reader.cc
                   plots.cc suite.cc trials.cc
                   DEPS hector_common hector_robot hector_io hector_sim hector_control hector_model
                        hector_estimation)

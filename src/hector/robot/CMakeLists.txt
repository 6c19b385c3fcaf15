hector_add_library(robot DEPS hector_common)

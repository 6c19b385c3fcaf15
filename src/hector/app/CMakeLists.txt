# The `hector` CLI: main.cc and one file per subcommand.
add_executable(hector main.cc exit_code.cc run_command.cc qp_command.cc suite_command.cc
               config_command.cc drive_command.cc)
target_sources(hector PRIVATE plot_command.cc)
target_link_libraries(hector PRIVATE hector_common hector_qp hector_io hector_control
                      hector_scenario hector_viewer_input CLI11::CLI11)
# the hardware link's processes and soak (docs/hw_link.md)
target_sources(hector PRIVATE robot_sim_command.cc control_command.cc soak_command.cc)
target_link_libraries(hector PRIVATE hector_hw_sim)
# randomized sweeps, shards, merge and push capacity (docs/sweeps.md)
target_sources(hector PRIVATE sweep_command.cc)
target_link_libraries(hector PRIVATE hector_sweep)
target_include_directories(hector PRIVATE ${HECTOR_SOURCE_DIR}/src)
# `hector render` draws a scene offscreen: only with the viewer module
if(HECTOR_BUILD_VIEWER)
  target_sources(hector PRIVATE render_command.cc)
  target_sources(hector PRIVATE view_command.cc)
  target_link_libraries(hector PRIVATE hector_viewer)
  target_compile_definitions(hector PRIVATE HECTOR_WITH_VIEWER=1)
endif()
hector_target_defaults(hector)
# put the binary at build/hector for the README commands
set_target_properties(hector PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

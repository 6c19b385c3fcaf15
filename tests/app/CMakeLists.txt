# End-to-end CLI checks (exit codes, error messages, logs on failure, qp solve --json).
add_test(NAME cli_test COMMAND ${HECTOR_SOURCE_DIR}/tests/app/cli_test.sh $<TARGET_FILE:hector>
         ${HECTOR_SOURCE_DIR} ${HECTOR_QP_DATA_DIR})
set_tests_properties(cli_test PROPERTIES LABELS "unit;scenario" TIMEOUT 300)
# `hector plot RUN_DIR`: redraws a short run's figures with its marks and window; bad folders
add_test(NAME plot_command_test COMMAND ${HECTOR_SOURCE_DIR}/tests/app/plot_command_test.sh
         $<TARGET_FILE:hector>)
set_tests_properties(plot_command_test PROPERTIES LABELS "unit;scenario" TIMEOUT 120)
# the hardware link end to end: robot-sim + control on loopback (walk, push) and the 60 s soak
add_test(NAME hw_link_test COMMAND ${HECTOR_SOURCE_DIR}/tests/app/hw_link_test.sh
         $<TARGET_FILE:hector> ${HECTOR_SOURCE_DIR})
set_tests_properties(hw_link_test PROPERTIES LABELS "scenario" TIMEOUT 400)
# hector run --telemetry: the log rows of a short run arrive as JSON on loopback
hector_add_test(telemetry_sink_test SOURCES telemetry_sink_test.cc
                DEPS hector_scenario hector_hw yaml-cpp LABELS sim)

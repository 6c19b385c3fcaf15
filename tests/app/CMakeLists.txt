# End-to-end CLI checks (exit codes, error messages, logs on failure, qp solve --json).
add_test(NAME cli_test COMMAND ${HECTOR_SOURCE_DIR}/tests/app/cli_test.sh $<TARGET_FILE:hector>
         ${HECTOR_SOURCE_DIR} ${HECTOR_QP_DATA_DIR})
set_tests_properties(cli_test PROPERTIES LABELS "unit;scenario" TIMEOUT 300)
# `hector plot RUN_DIR`: redraws a short run's figures with its marks and window; bad folders
add_test(NAME plot_command_test COMMAND ${HECTOR_SOURCE_DIR}/tests/app/plot_command_test.sh
         $<TARGET_FILE:hector>)
set_tests_properties(plot_command_test PROPERTIES LABELS "unit;scenario" TIMEOUT 120)

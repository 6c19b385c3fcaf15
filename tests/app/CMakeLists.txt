# End-to-end CLI checks (exit codes, error messages, logs on failure, qp solve --json).
add_test(NAME cli_test COMMAND ${HECTOR_SOURCE_DIR}/tests/app/cli_test.sh $<TARGET_FILE:hector>
         ${HECTOR_SOURCE_DIR} ${HECTOR_QP_DATA_DIR})
set_tests_properties(cli_test PROPERTIES LABELS "unit;scenario" TIMEOUT 300)

# Test support library: malloc counter (STYLE.md section 5).
add_library(hector_test_support STATIC common/alloc_counter.cc)
target_include_directories(hector_test_support PUBLIC ${HECTOR_SOURCE_DIR}/tests)
hector_target_defaults(hector_test_support)

hector_add_existing_subdirs(common model qp robot io mpc gait control estimation sim hw
                            scenario viewer app)

# STYLE.md section 1: the controller modules never include MuJoCo.
add_test(NAME layout_check COMMAND ${HECTOR_SOURCE_DIR}/tools/check_layout.sh)
set_tests_properties(layout_check PROPERTIES LABELS unit)

# tools/check_layout.sh on this repository (STYLE.md section 1, issue #11: test mirror, include
# rules, MuJoCo-free controller, nothing beside the checkout, no skips or scaffolding), and the
# checker's own test on synthetic trees with one violation each.
add_test(NAME layout_check COMMAND ${HECTOR_SOURCE_DIR}/tools/check_layout.sh ${HECTOR_SOURCE_DIR})
set_tests_properties(layout_check PROPERTIES LABELS unit TIMEOUT 120)
add_test(NAME check_layout_test
         COMMAND ${HECTOR_SOURCE_DIR}/tests/tools/check_layout_test.sh ${HECTOR_SOURCE_DIR})
set_tests_properties(check_layout_test PROPERTIES LABELS unit TIMEOUT 300)

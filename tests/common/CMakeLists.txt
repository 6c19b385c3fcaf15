hector_add_test(common_test SOURCES rotation_test.cc visit_test.cc error_test.cc
                DEPS hector_common hector_test_support)

hector_add_test(gait_test SOURCES contact_schedule_test.cc DEPS hector_gait)

# Gait module: contact schedules and the gait scheduler (SPEC section 8).
hector_add_library(gait SOURCES contact_schedule.cc gait_scheduler.cc load_schedule.cc
                   DEPS hector_common)

# Gait module: contact and load schedules (SPEC section 8). Other gait sources join this list.
set(HECTOR_GAIT_SOURCES contact_schedule.cc)
foreach(f gait_scheduler.cc load_schedule.cc)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${f})
    list(APPEND HECTOR_GAIT_SOURCES ${f})
  endif()
endforeach()
hector_add_library(gait SOURCES ${HECTOR_GAIT_SOURCES} DEPS hector_common)

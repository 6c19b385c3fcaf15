set(HECTOR_CONTROL_SOURCES fixtures/stand_pd.cc)
hector_add_library(control SOURCES ${HECTOR_CONTROL_SOURCES} DEPS hector_common hector_robot)

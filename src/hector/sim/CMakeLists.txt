# The only module (besides viewer/) that links MuJoCo. Add sources here as they land.
set(HECTOR_SIM_SOURCES mujoco_util.cc)
foreach(f model_loader.cc mujoco_plant.cc sensor_noise.cc disturbance.cc terrain.cc sim_config.cc)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${f})
    list(APPEND HECTOR_SIM_SOURCES ${f})
  endif()
endforeach()
hector_add_library(sim SOURCES ${HECTOR_SIM_SOURCES}
                   DEPS hector_common hector_robot hector_model mujoco::mujoco)

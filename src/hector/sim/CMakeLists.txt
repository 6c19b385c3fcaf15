# The only module (besides viewer/) that links MuJoCo.
hector_add_library(sim
  SOURCES mujoco_util.cc model_loader.cc mujoco_plant.cc sensor_noise.cc disturbance.cc payload.cc
          terrain.cc sim_config.cc
  DEPS hector_common hector_robot hector_model mujoco::mujoco)

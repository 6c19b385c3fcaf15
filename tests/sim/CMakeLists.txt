# MuJoCo plant, sensor models, disturbances, terrain (src/hector/sim).
hector_add_test(sim_plant_test
  SOURCES mujoco_plant_test.cc sensor_noise_test.cc disturbance_test.cc terrain_test.cc payload_test.cc
          sim_config_test.cc
  DEPS hector_sim hector_io hector_test_support LABELS sim)
hector_add_test(sim_model_loader_test SOURCES model_loader_test.cc mujoco_util_test.cc
                DEPS hector_sim LABELS sim)

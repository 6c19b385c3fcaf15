# State estimation (SPEC section 9): the seam between the sensors and the controller's state
# (StateSource), the ground-truth source of the simulator runs, the estimator. No MuJoCo.
hector_add_library(estimation DEPS hector_common hector_robot)

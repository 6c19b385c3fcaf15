# Robot model (const after FinalizeRobotModel), leg and arm kinematics, SRBD parameters, leg
# motion (inverse kinematics, joint rates, mass matrix, momentum).
hector_add_library(model SOURCES robot_model.cc kinematics.cc srbd_params.cc leg_motion.cc
                   DEPS hector_common)

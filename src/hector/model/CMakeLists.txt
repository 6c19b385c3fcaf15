# Robot model (const after FinalizeRobotModel), leg and arm kinematics, SRBD parameters.
hector_add_library(model SOURCES robot_model.cc kinematics.cc srbd_params.cc DEPS hector_common)

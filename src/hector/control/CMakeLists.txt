set(HECTOR_CONTROL_SOURCES fixtures/stand_pd.cc)
# Low-level control (SPEC section 7): stance J^T, swing, arms, limits. No MuJoCo here.
list(APPEND HECTOR_CONTROL_SOURCES chain_gravity.cc stance_leg.cc swing_leg.cc arm_control.cc
     joint_limits.cc)
# the product controller: state machine and the composition of MPC, gait and low level
list(APPEND HECTOR_CONTROL_SOURCES fsm/fsm.cc wrench_observer.cc leg_momentum_plan.cc hector_controller.cc)
hector_add_library(control SOURCES ${HECTOR_CONTROL_SOURCES}
                   DEPS hector_common hector_robot hector_model hector_mpc hector_gait)

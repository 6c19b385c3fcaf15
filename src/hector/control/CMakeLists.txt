# Low-level control (SPEC section 7): stance J^T, swing, arms, limits; the baseline PD stand
# controller; the product controller (state machine and the composition of MPC, gait, the
# legs' momentum plan and low level). No MuJoCo here.
hector_add_library(control
  SOURCES chain_gravity.cc stance_leg.cc swing_leg.cc arm_control.cc joint_limits.cc
          stand_pd_controller.cc fsm/fsm.cc wrench_observer.cc leg_momentum_plan.cc
          hector_controller.cc contact_estimator.cc balance_setpoint.cc ground_plane.cc
          friction_estimator.cc step_recovery.cc payload_estimator.cc
  DEPS hector_common hector_robot hector_model hector_mpc hector_gait hector_estimation)

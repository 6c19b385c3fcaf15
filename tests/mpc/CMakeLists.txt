hector_add_test(mpc_test
  SOURCES srbd_dynamics_test.cc contact_constraints_test.cc reference_test.cc
          condensed_qp_test.cc force_mpc_test.cc sparse_qp_test.cc mpc_horizon_test.cc
          mpc_config_test.cc paper_qp_test.cc
  DEPS hector_mpc hector_test_support)

# Force-and-moment MPC (SPEC sections 4-6). No MuJoCo here (STYLE.md section 1).
hector_add_library(mpc
  SOURCES mpc_config.cc srbd_dynamics.cc contact_constraints.cc reference.cc mpc_horizon.cc
          condensed_qp.cc sparse_qp.cc paper_qp.cc force_mpc.cc
  DEPS hector_common hector_qp hector_gait)
# sparse_qp.cc compiles the Riccati stage kernels for the MPC's stage shapes (OcpStageKernels):
# no FMA contraction, as qp/riccati_kernels.h requires (both SIMD clones round alike)
set_source_files_properties(sparse_qp.cc PROPERTIES COMPILE_OPTIONS -ffp-contract=off)

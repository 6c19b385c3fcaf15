# QP solvers (SPEC section 6). A new solver adds its source here and registers in registry.cc
# (STYLE.md section 10). Knows no robot: fixed stage sizes come from the caller
# (riccati_kernels.h).
hector_add_library(qp
  SOURCES qp_types.cc ocp_qp.cc dense_solver.cc riccati_solver.cc auto_solver.cc qp_dump.cc
          qps_reader.cc registry.cc
  DEPS hector_common Eigen3::Eigen)
# riccati_solver.cc and dense_solver.cc compile their hot loops for x86-64-v3 beside baseline
# x86-64 (function multiversioning, hector/common/simd_clones.h); no FMA contraction, so both
# clones round alike and give the same iterates. Every other file that instantiates the Riccati
# stage kernels (riccati_kernels.h) sets the same flag.
set_source_files_properties(riccati_solver.cc dense_solver.cc PROPERTIES
                            COMPILE_OPTIONS -ffp-contract=off)

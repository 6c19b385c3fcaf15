# QP module tests (STYLE.md section 9). Every test reads its data from the repository
# (HECTOR_QP_DATA_DIR = <build>/data/qp, unpacked from tests/data/qp at configure time).

# --- qp types, stage-wise QP, I/O (QPS, dense and OCP dumps) and the registry ---
hector_add_test(qp_io_test
  SOURCES qp_types_test.cc ocp_qp_test.cc qps_reader_test.cc qp_dump_test.cc registry_test.cc
  DEPS hector_qp LABELS unit TIMEOUT 60)
# the shared suite over every registered solver (random MPC-size QPs, degenerate, infeasible,
# unbounded, non-convex, the warm-start protocol, allocation count)
hector_add_test(qp_solver_suite_test SOURCES solver_suite_test.cc qp_examples.cc
                DEPS hector_qp hector_test_support LABELS unit TIMEOUT 120)
# Maros-Meszaros with n + m < 1000, the MPC set and the HECTOR samples, every solver
hector_add_test(qp_maros_test SOURCES maros_test.cc DEPS hector_qp LABELS unit TIMEOUT 120)
# the Maros-Meszaros problems with n + m >= 1000, every solver (seconds each; runs in CI too)
hector_add_test(qp_maros_large_test SOURCES maros_test.cc DEPS hector_qp LABELS large
                TIMEOUT 300)
target_compile_definitions(qp_maros_large_test PRIVATE HECTOR_MAROS_LARGE=1)

# --- dense dual active-set solver (DenseSolver) ---
hector_add_test(qp_dense_solver_test SOURCES dense_solver_test.cc
                DEPS hector_qp hector_test_support LABELS unit TIMEOUT 120)

# --- Riccati interior-point solver (RiccatiSolver) and its stage kernels ---
hector_add_test(riccati_solver_test SOURCES riccati_solver_test.cc riccati_kernels_test.cc
                DEPS hector_qp hector_test_support LABELS unit TIMEOUT 120)
# riccati_kernels_test.cc instantiates the stage kernels (qp/riccati_kernels.h requires this)
set_source_files_properties(riccati_kernels_test.cc PROPERTIES COMPILE_OPTIONS -ffp-contract=off)

# --- "auto": dense or riccati by structure, the other on failure (AutoSolver) ---
hector_add_test(qp_auto_solver_test SOURCES auto_solver_test.cc qp_examples.cc
                DEPS hector_qp hector_test_support LABELS unit TIMEOUT 60)

foreach(t qp_io_test qp_maros_test qp_maros_large_test qp_dense_solver_test)
  hector_use_qp_data(${t})
endforeach()

# QP module tests. Each solver helper appends its own block; never remove another's lines.

# --- qp I/O, registry, shared solver suite, Maros-Meszaros / MPC / HECTOR data sets ---
hector_add_test(qp_io_test SOURCES qps_reader_test.cc qp_dump_test.cc registry_test.cc
                DEPS hector_qp LABELS unit TIMEOUT 60)
# the shared suite over every registered solver (random MPC-size QPs, degenerate, infeasible,
# unbounded, non-convex, warm start, allocation count)
hector_add_test(qp_solver_suite_test SOURCES solver_suite_test.cc qp_examples.cc
                DEPS hector_qp hector_test_support LABELS unit TIMEOUT 120)
# Maros-Meszaros with n + m < 1000, the MPC set and the HECTOR samples
hector_add_test(qp_maros_test SOURCES maros_test.cc DEPS hector_qp LABELS unit TIMEOUT 120)
# acceptance over all 56 Maros-Meszaros problems, one test per solver (the n + m >= 1000 ones
# run only here; runs in CI too)
hector_add_test(qp_maros_large_test SOURCES maros_test.cc DEPS hector_qp LABELS large
                TIMEOUT 240)
target_compile_definitions(qp_maros_large_test PRIVATE HECTOR_MAROS_LARGE=1)

# --- dense dual active-set solver (DenseSolver) ---
hector_add_test(qp_dense_solver_test SOURCES dense_solver_test.cc
                DEPS hector_qp hector_test_support LABELS unit TIMEOUT 120)

# --- Riccati interior-point solver (RiccatiSolver) ---
hector_add_test(riccati_solver_test SOURCES riccati_solver_test.cc
                DEPS hector_qp hector_test_support LABELS unit TIMEOUT 120)

# --- QP and OCP QP data types (qp_types.cc, ocp_qp.cc) ---
hector_add_test(qp_types_test SOURCES qp_types_test.cc ocp_qp_test.cc DEPS hector_qp
                LABELS unit TIMEOUT 60)

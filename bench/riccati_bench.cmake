# Riccati OCP solver on the MPC's stage-wise QP (SPEC sections 6 and 11): CPU-time medians and
# per-solve p99 at h = 10 and h = 50, standing and walking, nominal and pushed.
hector_add_bench(riccati_bench SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/riccati_bench.cc
                 DEPS hector_mpc hector_qp)
# the scenario fixture of the MPC tests (header only)
target_include_directories(riccati_bench PRIVATE ${HECTOR_SOURCE_DIR}/tests)

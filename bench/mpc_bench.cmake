# MPC total time per tick (build + condense + solve), SPEC section 11.
hector_add_bench(mpc_bench SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/mpc_bench.cc DEPS hector_mpc)
# the state sequence generator is shared with the MPC tests (tests/mpc/mpc_test_util.h)
target_include_directories(mpc_bench PRIVATE ${HECTOR_SOURCE_DIR}/tests)

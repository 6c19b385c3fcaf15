# MPC total time per tick (build + condense + solve), SPEC section 11.
hector_add_bench(mpc_bench SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/mpc_bench.cc DEPS hector_mpc)

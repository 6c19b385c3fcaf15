# Google Benchmark binaries, one .cmake file each.
include(${CMAKE_CURRENT_SOURCE_DIR}/qp_bench.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/mpc_bench.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/sim_bench.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/loop_bench.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/riccati_bench.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/estimator_bench.cmake)

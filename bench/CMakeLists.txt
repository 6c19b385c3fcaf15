# Google Benchmark binaries; each is added when its module exists.
foreach(b qp_bench mpc_bench sim_bench loop_bench riccati_bench)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${b}.cmake)
    include(${CMAKE_CURRENT_SOURCE_DIR}/${b}.cmake)
  endif()
endforeach()

# QP solvers: add new solver sources to this list (STYLE.md section 10).
set(HECTOR_QP_SOURCES qp_types.cc ocp_qp.cc)
foreach(f dense_solver.cc riccati_solver.cc qp_dump.cc qps_reader.cc registry.cc)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${f})
    list(APPEND HECTOR_QP_SOURCES ${f})
  endif()
endforeach()
hector_add_library(qp SOURCES ${HECTOR_QP_SOURCES} DEPS hector_common Eigen3::Eigen)
# riccati_solver.cc and dense_solver.cc compile their hot loops for x86-64-v3 beside baseline
# x86-64 (function multiversioning, hector/common/simd_clones.h); no FMA contraction, so both
# clones round alike and give the same iterates
set_source_files_properties(riccati_solver.cc dense_solver.cc PROPERTIES
                            COMPILE_OPTIONS -ffp-contract=off)

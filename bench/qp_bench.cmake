# QP solver benchmarks (STYLE.md section 9): HECTOR sample QPs cold and warm, and a
# Maros-Meszaros subset, every registered solver side by side.
hector_add_bench(qp_bench SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/qp_bench.cc DEPS hector_qp)
hector_use_qp_data(qp_bench)

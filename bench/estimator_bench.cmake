# State estimator Update() per 1 kHz tick (issue #13 item 7): median and p99, VIO at 200 Hz
# with 0 (off) / 10 / 20 / 50 ms latency, on the synthetic walk of the estimator tests.
hector_add_bench(estimator_bench SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/estimator_bench.cc
                 DEPS hector_estimation hector_qp)
# the synthetic walk of the estimator tests (header only)
target_include_directories(estimator_bench PRIVATE ${HECTOR_SOURCE_DIR}/tests)

# plots: gnuplot figures of a run folder. plots.cc is compiled in directly (it needs only the
# standard library), so the test does not wait on the rest of hector_scenario.
hector_add_test(plots_test
  SOURCES plots_test.cc ${HECTOR_SOURCE_DIR}/src/hector/scenario/plots.cc
  LABELS unit)

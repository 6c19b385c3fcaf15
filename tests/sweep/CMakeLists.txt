# sweeps (issue #18): per-trial draws, sweep files, Wilson intervals, summaries, shards and
# merge, worker processes (timeouts, crashes: a fake worker script), capacity bisection
hector_add_test(sweep_test
  SOURCES trial_rng_test.cc sweep_config_test.cc sweep_summary_test.cc worker_pool_test.cc
          sweep_runner_test.cc capacity_test.cc
  DEPS hector_sweep LABELS unit)
# the CI push sweeps (issue #18 item 5): 40 standing and 40 walking trials at SPEC section 10's
# impulses (3 and 4 N s, random direction, start or gait phase); bound of the issue: >= 38/40
# each (measured in docs/sweeps.md)
foreach(sweep ci_push_standing ci_push_walking)
  add_test(NAME sweep_${sweep}
           COMMAND $<TARGET_FILE:hector> sweep ${HECTOR_SOURCE_DIR}/sweeps/${sweep}.yaml
                   --out ${CMAKE_BINARY_DIR}/sweep_runs/${sweep} --jobs 2 --quiet --min-passed 38)
  set_tests_properties(sweep_${sweep} PROPERTIES LABELS scenario TIMEOUT 900)
endforeach()
# shards on GNU parallel and on a one-node Slurm started by the script, merged and compared
# with the unsharded run (tools/slurm/sweep.sbatch)
add_test(NAME sweep_cluster COMMAND ${HECTOR_SOURCE_DIR}/tests/sweep/cluster_sweep_test.sh
         $<TARGET_FILE:hector> ${HECTOR_SOURCE_DIR})
set_tests_properties(sweep_cluster PROPERTIES LABELS cluster TIMEOUT 180 RUN_SERIAL TRUE)
# `hector sweep` end to end: exit codes and messages, a short real sweep, --trial K
add_test(NAME sweep_cli_test COMMAND ${HECTOR_SOURCE_DIR}/tests/sweep/sweep_cli_test.sh
         $<TARGET_FILE:hector> ${HECTOR_SOURCE_DIR})
set_tests_properties(sweep_cli_test PROPERTIES LABELS "unit;scenario" TIMEOUT 300)

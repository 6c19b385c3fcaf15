# scenario: the closed-loop tick (MuJoCo plant + controller), reading the log back, the
# gnuplot figures of a run folder.
hector_add_test(scenario_test
  SOURCES closed_loop_test.cc log_reader_test.cc plots_test.cc runner_test.cc
  DEPS hector_scenario hector_test_support LABELS sim)

# Short closed-loop scenarios in MuJoCo, judged on ground truth (SPEC section 10). Each runs
# `hector run` on the repository's scenario file with a shorter duration; exit 0 = pass.
function(hector_scenario_test name file duration)
  add_test(NAME scenario_${name}
           COMMAND $<TARGET_FILE:hector> run ${HECTOR_SOURCE_DIR}/scenarios/${file}
                   --set duration_s=${duration} --no-plots --quiet
                   --out ${CMAKE_BINARY_DIR}/scenario_runs/${name} ${ARGN})
  set_tests_properties(scenario_${name} PROPERTIES LABELS scenario TIMEOUT 300)
endfunction()
hector_scenario_test(stand_pd_fixture fixtures/stand_pd.yaml 3.0)
hector_scenario_test(stand stand.yaml 8.0)
hector_scenario_test(walk walk.yaml 15.0)
hector_scenario_test(turn turn.yaml 16.0)
hector_scenario_test(biped_walk biped_walk.yaml 15.0)
hector_scenario_test(biped_turn biped_turn.yaml 16.0)
hector_scenario_test(demo demo.yaml 12.0)
# pushes in balance (SPEC section 10), full length: every impulse and sustained push
hector_scenario_test(push push.yaml 22.0)
hector_scenario_test(push_sustained push_sustained.yaml 14.0)

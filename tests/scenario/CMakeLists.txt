# metrics and pass checks on synthetic runs, the command script, reading a log back, the
# gnuplot figures of a run folder
hector_add_test(scenario_test
  SOURCES metrics_test.cc command_script_test.cc log_reader_test.cc plots_test.cc
          scenario_files_test.cc payloads_test.cc
  DEPS hector_scenario LABELS unit)
# the closed-loop tick (MuJoCo plant + controller), loading a run's configuration (the config
# folder, the scenario, --set), the runner and the suite on short runs of the baseline PD
# stand controller in MuJoCo, trial sets (a scenario run once per value of one key)
hector_add_test(scenario_runner_test
  SOURCES closed_loop_test.cc runner_test.cc suite_test.cc trials_test.cc control_log_test.cc
  DEPS hector_scenario hector_io hector_test_support LABELS sim)

# Short closed-loop scenarios in MuJoCo, judged on ground truth (SPEC section 10). Each runs
# `hector run` on the repository's scenario file with a shorter duration; exit 0 = pass.
function(hector_scenario_test name file duration)
  add_test(NAME scenario_${name}
           COMMAND $<TARGET_FILE:hector> run ${HECTOR_SOURCE_DIR}/scenarios/${file}
                   --set duration_s=${duration} --no-plots --quiet
                   --out ${CMAKE_BINARY_DIR}/scenario_runs/${name} ${ARGN})
  set_tests_properties(scenario_${name} PROPERTIES LABELS scenario TIMEOUT 300)
endfunction()
# the baseline PD stand controller, humanoid and biped
hector_scenario_test(stand_pd fixtures/stand_pd.yaml 3.0)
hector_scenario_test(stand_pd_biped fixtures/stand_pd_biped.yaml 3.0)
hector_scenario_test(stand stand.yaml 8.0)
hector_scenario_test(walk walk.yaml 15.0)
hector_scenario_test(turn turn.yaml 16.0)
hector_scenario_test(biped_walk biped_walk.yaml 15.0)
hector_scenario_test(biped_turn biped_turn.yaml 16.0)
hector_scenario_test(demo demo.yaml 12.0)
# pushes in balance (SPEC section 10), full length: every impulse and sustained push
hector_scenario_test(push push.yaml 22.0)
hector_scenario_test(push_sustained push_sustained.yaml 14.0)
# terrain (issue #14), one per terrain, walked blind on the estimate: the full sets (both
# forms, every layout seed) run in `hector suite` (docs/terrain.md)
hector_scenario_test(biped_slope biped_slope.yaml 20.0)
hector_scenario_test(slats slats.yaml 10.0)
hector_scenario_test(biped_random_slats biped_random_slats.yaml 10.0 --set trials.values=[4])
hector_scenario_test(biped_wet_grass biped_wet_grass.yaml 10.0 --set trials.values=[1])
hector_scenario_test(seesaw_roll seesaw_roll.yaml 6.0)
# load carrying (issue #15 item 5, docs/payloads.md), short versions: the full lengths and
# every slat layout run in `hector suite`
hector_scenario_test(carry_8kg carry_8kg.yaml 5.0)
hector_scenario_test(step_4kg step_4kg.yaml 6.0)
hector_scenario_test(varying_load varying_load.yaml 10.0)
hector_scenario_test(carry_2p5kg carry_2p5kg.yaml 9.0 --set trials.values=[0])
# loco-manipulation (issue #15): pick from a table and drop on the conveyor, combined and as
# separate phases, and a throw while stepping (full length)
hector_scenario_test(package package.yaml 9.0)
hector_scenario_test(package_sequential package_sequential.yaml 11.5)
hector_scenario_test(throw throw.yaml 8.8)
# the same on the online payload estimate (NAME_estimated rows of `hector suite`): the package
# while turning, the stepping carry and the throw
hector_scenario_test(package_estimated package.yaml 9.0 --set control.payload_source=estimated)
hector_scenario_test(step_4kg_estimated step_4kg.yaml 6.0 --set control.payload_source=estimated)
hector_scenario_test(throw_estimated throw.yaml 8.8 --set control.payload_source=estimated)
# the online payload estimate in closed loop (payload_source: estimated): pick, drop and a
# changing mass while standing (short runs)
hector_add_test(payload_estimate_test SOURCES payload_estimate_test.cc
  DEPS hector_scenario hector_io LABELS sim)
# a held payload in closed loop: the ground force rise of a pick, the payload log columns
hector_add_test(payload_log_test SOURCES payload_log_test.cc
  DEPS hector_scenario hector_io LABELS sim)
# stepping recovery: pushes beyond the stance's capacity survived by stepping, and not without
add_test(NAME step_recovery_test COMMAND ${HECTOR_SOURCE_DIR}/tests/scenario/step_recovery_test.sh
         $<TARGET_FILE:hector> ${HECTOR_SOURCE_DIR})
set_tests_properties(step_recovery_test PROPERTIES LABELS "scenario" TIMEOUT 300)

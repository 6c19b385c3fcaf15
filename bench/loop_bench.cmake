# Closed-loop walk (physics + controller + MPC, the loop of `hector run`) and the controller's
# tick cost alone, on scenarios/walk.yaml and scenarios/biped_walk.yaml (SPEC section 11).
hector_add_bench(loop_bench SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/loop_bench.cc DEPS hector_scenario)

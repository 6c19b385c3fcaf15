# Physics steps per second (headless mj_step with a PD hold) and plant ticks per second.
hector_add_bench(sim_bench SOURCES sim_bench.cc DEPS hector_sim)

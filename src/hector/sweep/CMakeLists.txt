# Randomized trial sweeps, shards and merge, push capacity (issue #18, docs/sweeps.md).
hector_add_library(sweep SOURCES trial_rng.cc sweep_config.cc sweep_summary.cc worker_pool.cc
                   sweep_runner.cc capacity.cc
                   DEPS hector_common hector_io hector_scenario)

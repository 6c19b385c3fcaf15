// `hector sweep`: randomized trial sweeps over worker processes, shards, merge and push
// capacity (issue #18, src/hector/sweep/, docs/sweeps.md):
//   hector sweep SWEEP.yaml --out DIR [--jobs N] [--shard I/N] [--min-passed K]
//   hector sweep SWEEP.yaml --out DIR --trial K      (trial K as a normal run: log, plots)
//   hector sweep merge DIR... --out DIR
//   hector sweep --capacity CAP.yaml --out DIR [--jobs N]
#pragma once

#include <CLI/CLI.hpp>

namespace hector::app {

/// Registers `hector sweep`.
void AddSweepCommand(CLI::App* app);

}  // namespace hector::app

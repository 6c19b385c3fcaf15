// `hector run SCENARIO.yaml [--set k=v]... [--out DIR]`: one scenario headless, or its trial set
// (scenario/trials.h: one run per value of trials.key into OUT/trial_<value>/).
#pragma once

#include <CLI/CLI.hpp>

#include "hector/scenario/runner.h"

namespace hector::app {

/// Registers `hector run`.
void AddRunCommand(CLI::App* app);

/// Prints the outcome of a run on stdout (verdict, each criterion, speed, MPC times, files),
/// as `hector run` and `hector drive` report it; `quiet`: the verdict line (and error) only.
/// Sets the process exit code from the result.
void PrintRunResult(const scenario::RunConfig& config, const scenario::RunResult& result,
                    bool quiet = false);

}  // namespace hector::app

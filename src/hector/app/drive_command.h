// `hector drive [SCENARIO.yaml]`: drive HECTOR from the terminal in real time, headless.
// Keys like the original: W/S forward speed, A/D turning, J/L lateral, space stop,
// X damping (e-stop), Q quit. The keyboard is the command input of the same closed loop as
// `hector run` (scenario::RunScenario): the session writes log.csv, metrics.json and
// config.yaml (and plots) to --out, and exits 0 unless the robot fell or the run failed.
#pragma once

#include <CLI/CLI.hpp>

namespace hector::app {

/// Registers `hector drive`.
void AddDriveCommand(CLI::App* app);

}  // namespace hector::app

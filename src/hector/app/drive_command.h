// `hector drive [SCENARIO.yaml]`: drive HECTOR from the terminal in real time, headless.
// Keys like the original: W/S forward speed, A/D turning, J/L lateral, space stop,
// X damping (e-stop), Q quit.
#pragma once

#include <CLI/CLI.hpp>

namespace hector::app {

void AddDriveCommand(CLI::App* app);

}  // namespace hector::app

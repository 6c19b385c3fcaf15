// `hector robot-sim [SCENARIO] --port P [--lockstep]`: the MuJoCo plant as its own process
// behind the hardware link (hw/robot_server.h; docs/hw_link.md).
#pragma once

#include <CLI/CLI.hpp>

namespace hector::app {

/// Registers `hector robot-sim`.
void AddRobotSimCommand(CLI::App* app);

}  // namespace hector::app

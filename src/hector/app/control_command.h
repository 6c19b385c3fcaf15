// `hector control --robot udp://HOST:PORT [SCENARIO]`: the controller against any robot
// speaking the hardware link's protocol (hw/udp_robot.h; docs/hw_link.md).
#pragma once

#include <CLI/CLI.hpp>

namespace hector::app {

/// Registers `hector control`.
void AddControlCommand(CLI::App* app);

}  // namespace hector::app

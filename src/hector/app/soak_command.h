// `hector soak [SCENARIO] [--duration S]`: the fault-injection soak of the hardware link
// (hw/soak.h; docs/hw_link.md).
#pragma once

#include <CLI/CLI.hpp>

namespace hector::app {

/// Registers `hector soak`.
void AddSoakCommand(CLI::App* app);

}  // namespace hector::app

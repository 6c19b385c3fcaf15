// `hector config [SCENARIO.yaml] [--set k=v]... [--list]`: the effective configuration.
#pragma once

#include <CLI/CLI.hpp>

namespace hector::app {

void AddConfigCommand(CLI::App* app);

}  // namespace hector::app

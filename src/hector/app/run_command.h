// `hector run SCENARIO.yaml [--set k=v]... [--out DIR]`: one scenario, headless.
#pragma once

#include <CLI/CLI.hpp>

namespace hector::app {

void AddRunCommand(CLI::App* app);

}  // namespace hector::app

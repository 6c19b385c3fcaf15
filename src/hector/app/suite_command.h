// `hector suite [--out DIR] [--set k=v]... [--only NAME]...`: every scenario, one table.
#pragma once

#include <CLI/CLI.hpp>

namespace hector::app {

void AddSuiteCommand(CLI::App* app);

}  // namespace hector::app

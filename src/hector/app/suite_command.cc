#include "hector/app/suite_command.h"

#include <memory>

#include "hector/app/exit_code.h"
#include "hector/scenario/suite.h"

namespace hector::app {

void AddSuiteCommand(CLI::App* app) {
  auto options = std::make_shared<scenario::SuiteOptions>();
  auto no_plots = std::make_shared<bool>(false);
  CLI::App* cmd = app->add_subcommand(
      "suite", "Run every scenario under scenarios/ (fixtures/ excluded) and print a table; "
               "exit 0 only when all pass");
  cmd->add_option("--dir", options->scenario_dir, "Scenario folder (default: scenarios/)");
  cmd->add_option("--out", options->out_dir, "Output folder (default out/suite)");
  cmd->add_option("--set", options->overrides, "Override a key in every scenario (repeatable)");
  cmd->add_option("--only", options->only, "Run only the scenario with this name (repeatable)");
  cmd->add_flag("--no-plots", *no_plots, "Do not write PNG plots");
  cmd->callback([options, no_plots] {
    options->plots = !*no_plots;
    const std::vector<scenario::SuiteEntry> entries = scenario::RunSuite(*options);
    bool all = !entries.empty();
    for (const scenario::SuiteEntry& e : entries) all = all && e.passed;
    SetExitCode(all ? 0 : 1);
  });
}

}  // namespace hector::app

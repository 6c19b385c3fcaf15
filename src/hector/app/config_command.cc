#include "hector/app/config_command.h"

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "hector/io/config_io.h"
#include "hector/scenario/runner.h"

namespace hector::app {
namespace {

struct ConfigArgs {
  std::string scenario;
  std::vector<std::string> overrides;
  bool list = false;
};

}  // namespace

void AddConfigCommand(CLI::App* app) {
  auto args = std::make_shared<ConfigArgs>();
  CLI::App* cmd = app->add_subcommand(
      "config", "Print the effective configuration of a scenario (defaults, file, --set) as "
                "YAML, or --list every key with its type, default, range and meaning");
  cmd->add_option("scenario", args->scenario, "Scenario YAML file");
  cmd->add_option("--set", args->overrides, "Override a key (repeatable)");
  cmd->add_flag("--list", args->list, "List every key instead of printing values");
  cmd->callback([args] {
    if (args->list) {
      scenario::RunConfig defaults;
      std::fputs(io::FormatKeyTable(io::ListKeys(defaults)).c_str(), stdout);
      return;
    }
    if (args->scenario.empty()) throw CLI::RequiredError("scenario (or --list)");
    scenario::LoadOptions load;
    load.overrides = args->overrides;
    const scenario::RunConfig config = scenario::LoadRunConfig(args->scenario, load);
    std::fputs(io::WriteYaml(config).c_str(), stdout);
  });
}

}  // namespace hector::app

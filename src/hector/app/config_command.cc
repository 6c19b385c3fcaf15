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
  std::string config_dir;
  bool list = false;
};

void PrintConfig(const ConfigArgs& args) {
  scenario::LoadOptions load;
  load.overrides = args.overrides;
  load.config_dir = args.config_dir;
  if (!args.list) {
    if (args.scenario.empty()) throw CLI::RequiredError("scenario (or --list)");
    std::fputs(io::WriteYaml(scenario::LoadRunConfig(args.scenario, load)).c_str(), stdout);
    return;
  }
  // the listing shows the values a run starts from: the defaults of the config folder, and
  // the scenario and --set on top when given
  scenario::RunConfig config = args.scenario.empty()
                                   ? scenario::LoadDefaultConfig(args.config_dir)
                                   : scenario::LoadRunConfig(args.scenario, load);
  if (args.scenario.empty()) io::ApplyOverrides(args.overrides, &config);
  std::string source = "built-in, then the files of ";
  source += args.config_dir.empty() ? std::string("the repository's config/") : args.config_dir;
  if (!args.scenario.empty()) source += ", then " + args.scenario;
  if (!args.overrides.empty()) source += ", then --set";
  std::printf("# values: %s\n", source.c_str());
  std::fputs(io::FormatKeyTable(io::ListKeys(config)).c_str(), stdout);
}

}  // namespace

void AddConfigCommand(CLI::App* app) {
  auto args = std::make_shared<ConfigArgs>();
  CLI::App* cmd = app->add_subcommand(
      "config", "Print the effective configuration of a scenario (defaults, file, --set) as "
                "YAML, or --list every key with its type, effective value, allowed values and "
                "meaning");
  cmd->add_option("scenario", args->scenario, "Scenario YAML file");
  cmd->add_option("--set", args->overrides, "Override a key (repeatable)");
  cmd->add_option("--config-dir", args->config_dir,
                  "Folder with the default config YAML files (default: the repo's config/)");
  cmd->add_flag("--list", args->list,
                "List every key with the value a run starts from (config/*.yaml applied; the "
                "scenario and --set too when given) instead of printing YAML");
  cmd->callback([args] { PrintConfig(*args); });
}

}  // namespace hector::app

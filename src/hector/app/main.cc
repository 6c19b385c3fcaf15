// `hector`: one binary, one subcommand per file (STYLE.md section 1, SPEC section 12).
// Exit codes: 0 pass / success, 1 scenario failed / solve failed, 2 bad input.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>
#include <string>

#include "hector/app/config_command.h"
#include "hector/app/control_command.h"
#include "hector/app/drive_command.h"
#include "hector/app/exit_code.h"
#include "hector/app/plot_command.h"
#include "hector/app/qp_command.h"
#ifdef HECTOR_WITH_VIEWER
#include "hector/app/render_command.h"
#include "hector/app/view_command.h"
#endif
#include "hector/app/robot_sim_command.h"
#include "hector/app/run_command.h"
#include "hector/app/soak_command.h"
#include "hector/app/suite_command.h"
#include "hector/app/sweep_command.h"
#include "hector/common/error.h"

namespace {

// CLI11 handles --help before it rejects unexpected arguments, so `hector NAME --help` with an
// unknown NAME would print the main help and exit 0: check the subcommand names first. Only
// apps with subcommands (hector, hector qp) are walked; they take no options with values, so
// every argument that does not start with '-' names a subcommand.
void CheckSubcommandNames(const CLI::App& app, int argc, char** argv) {
  const CLI::App* current = &app;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.empty() || arg.front() == '-') continue;
    const std::vector<const CLI::App*> subcommands = current->get_subcommands({});
    if (subcommands.empty()) return;
    const CLI::App* next = nullptr;
    std::string names;
    for (const CLI::App* sub : subcommands) {
      if (sub->get_name() == arg) next = sub;
      names += (names.empty() ? "" : ", ") + sub->get_name();
    }
    if (next == nullptr) {
      const std::string parent =
          current == &app ? std::string("hector") : "hector " + current->get_name();
      throw hector::ConfigError("unknown subcommand '" + arg + "' of " + parent +
                                " (one of: " + names + ")");
    }
    current = next;
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"HECTOR humanoid control stack: MuJoCo simulation and force-and-moment MPC"};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "Print help for every subcommand");
  hector::app::AddRunCommand(&app);
  hector::app::AddQpCommand(&app);
  hector::app::AddSuiteCommand(&app);
  hector::app::AddConfigCommand(&app);
  hector::app::AddDriveCommand(&app);
  hector::app::AddPlotCommand(&app);
  hector::app::AddRobotSimCommand(&app);
  hector::app::AddControlCommand(&app);
  hector::app::AddSoakCommand(&app);
  hector::app::AddSweepCommand(&app);
#ifdef HECTOR_WITH_VIEWER
  hector::app::AddRenderCommand(&app);
  hector::app::AddViewCommand(&app);
#endif
  try {
    CheckSubcommandNames(app, argc, argv);
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  } catch (const hector::ConfigError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return hector::app::ExitCode();
}

// `hector`: one binary, one subcommand per file (STYLE.md section 1, SPEC section 12).
// Exit codes: 0 pass / success, 1 scenario failed / solve failed, 2 bad input.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>

#include "hector/app/config_command.h"
#include "hector/app/drive_command.h"
#include "hector/app/exit_code.h"
#include "hector/common/error.h"

#include "hector/app/qp_command.h"
#include "hector/app/run_command.h"
#include "hector/app/suite_command.h"

int main(int argc, char** argv) {
  CLI::App app{"HECTOR humanoid control stack: MuJoCo simulation and force-and-moment MPC"};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "Print help for every subcommand");
  hector::app::AddRunCommand(&app);
  hector::app::AddQpCommand(&app);
  hector::app::AddSuiteCommand(&app);
  hector::app::AddConfigCommand(&app);
  hector::app::AddDriveCommand(&app);
  try {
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

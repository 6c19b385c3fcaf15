// The process exit code a subcommand sets (0 pass, 1 failed, 2 bad input).
#pragma once

namespace hector::app {

/// Exit code chosen by the subcommand that ran.
int ExitCode();
void SetExitCode(int code);

}  // namespace hector::app

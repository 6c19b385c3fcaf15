#include "hector/app/exit_code.h"

namespace hector::app {
namespace {
int g_exit_code = 0;  // set once by the subcommand callback, read by main
}
int ExitCode() { return g_exit_code; }
void SetExitCode(int code) { g_exit_code = code; }
}  // namespace hector::app

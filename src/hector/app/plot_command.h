// `hector plot RUN_DIR [--window T0 T1]`: redraws a finished run's figures (SPEC section 12's
// plot subcommand) from RUN_DIR/log.csv, with the payload marks, the detail window and the
// robot's peak torques taken from the run's config.yaml (scenario/plots.h).
#pragma once

#include <CLI/CLI.hpp>

namespace hector::app {

/// Registers `hector plot`. Exit 0 when every figure was written, 1 when gnuplot failed or is
/// missing, 2 when RUN_DIR is not a run folder (no folder, no log.csv, no data in the log),
/// its config.yaml is malformed, or the window is not T0 < T1.
void AddPlotCommand(CLI::App* app);

}  // namespace hector::app

// `hector render SCENARIO.yaml [--set k=v]... [--out FILE.png] [--time T]`: a PNG of the
// scenario's scene (robot and terrain), headless (run it under `xvfb-run -a`).
#pragma once

#include <CLI/CLI.hpp>

namespace hector::app {

/// Registers `hector render`: loads the scenario as `hector run` does, steps its closed loop
/// (controller, command script) to --time seconds, and writes one frame of the scene to a PNG,
/// seen from a free camera at three quarters from the side that covers the trunk's start
/// (x = -0.5 m) to the end of the terrain field (sim::TerrainFieldEndX). Exit 2 on bad input
/// or without an X display.
void AddRenderCommand(CLI::App* app);

}  // namespace hector::app

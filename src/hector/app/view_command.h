// `hector view [SCENARIO.yaml] [--set k=v]...`: the interactive viewer (SPEC section 12). A
// GLFW window (viewer/viewer_window.h) shows the MuJoCo scene while plant and controller run
// through one scenario::ClosedLoop in real time (wall-clock paced), as in `hector run`: the
// scenario's command script, pushes and payload run until the operator drives with the
// keyboard (the `hector drive` keys, viewer/operator_input.h) or a gamepad
// (config/gamepad.yaml). Without a scenario: the stand scenario, driven by the operator.
//
// Viewer keys: P pause, right arrow one control tick (pauses), [ and ] slow motion x0.1 ...
// x1, backspace reset, C camera following the trunk / free, F push in the direction the camera
// looks (--push-force, --push-duration), H the key list in the window, Esc quit. Mouse: left
// drag rotates, right drag moves, scroll zooms (as MuJoCo's simulate). Driving keys: W/S
// forward speed, A/D turn, J/L lateral, space stop, X damping, Q quit. The window shows the
// project's overlays (viewer/overlays.h, filled by viewer/overlay_source.h) with the viewer's
// input source, slow-motion factor and messages added to their text panel.
//
// For tests: --screenshot FILE.png --exit-after S runs S simulated seconds, writes a frame of
// the window as PNG and closes (exit 0). Without an X display: ConfigError, exit 2.
#pragma once

#include <CLI/CLI.hpp>

namespace hector::app {

/// Registers `hector view`.
void AddViewCommand(CLI::App* app);

}  // namespace hector::app

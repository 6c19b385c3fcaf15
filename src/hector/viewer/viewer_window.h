// The interactive window of `hector view` (SPEC section 12: "MuJoCo rendering with GLFW"): a
// GLFW window with MuJoCo's scene (mjvScene) and GL context (mjrContext), our own mouse
// callbacks that move the camera as MuJoCo's `simulate` does (left drag rotates, right drag
// moves, middle drag and the scroll wheel zoom; with shift: horizontal variants), key presses
// collected for the caller, the first connected gamepad read through GLFW's gamepad API, the
// project's overlays (overlays.h: geoms, text panel and caption) plus a help text, and
// screenshots of the window as PNG.
//
// A frame is: PollEvents() -> UpdateScene(data) -> AddOverlayGeoms(frame, style, scene()) ->
// Draw(frame, style, help) -> (WriteScreenshotPng) -> Present(). The window needs an X
// display; the constructor throws ConfigError without one (run headless under `xvfb-run -a`).
#pragma once

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

#include "hector/common/types.h"
#include "hector/viewer/operator_input.h"
#include "hector/viewer/overlays.h"

struct GLFWwindow;

namespace hector::viewer {

/// Window size, title and the initial camera.
struct ViewerWindowOptions {
  int width = 1280;   // pixels
  int height = 720;
  std::string title = "hector view";
  std::string track_body = "trunk";  // body the camera follows; empty or absent: free camera
  double distance = 2.5;             // m, camera distance from the target
  double azimuth = 135.0;            // deg, about W z (MuJoCo's convention)
  double elevation = -15.0;          // deg, negative looks down
};

/// One key press (GLFW key code, GLFW_MOD_* bits).
struct KeyPress {
  int key = 0;
  int mods = 0;
};

/// Throws ConfigError when there is no X display (DISPLAY unset), saying to use xvfb-run.
/// Cheap: call it before building the simulation.
void RequireDisplay(const char* what);

/// The viewer's window (file comment). Not copyable; all calls on the constructing thread.
class ViewerWindow {
 public:
  /// Opens the window and makes the scene and GL context for model (which must outlive the
  /// window, or be replaced with SetModel). Throws ConfigError without a display or GL.
  ViewerWindow(const mjModel* model, const ViewerWindowOptions& options);
  ~ViewerWindow();
  ViewerWindow(const ViewerWindow&) = delete;
  ViewerWindow& operator=(const ViewerWindow&) = delete;

  /// A new model of the same scene (after a reset rebuilt the plant): remakes the scene and
  /// GL context, keeps the camera.
  void SetModel(const mjModel* model);

  /// Processes window events; returns the keys pressed (and repeated) since the last call.
  std::vector<KeyPress> PollEvents();
  /// True once the window was closed by the user or by RequestClose().
  bool ShouldClose() const;
  void RequestClose();

  /// Reads the first connected gamepad (GLFW's standard mapping). False when none is
  /// connected; *name is its name.
  bool ReadGamepad(GamepadState* state, std::string* name) const;

  /// Updates the scene from data (the camera follows the tracked body in tracking mode).
  /// mjv_updateScene reads data only (MuJoCo 2.2.2 declares it non-const).
  void UpdateScene(const mjData* data);
  /// The scene of the last UpdateScene(): overlays add their geoms here before Draw().
  mjvScene* scene() { return &scene_; }
  /// Renders the scene into the back buffer, then frame's text panel and caption
  /// (DrawOverlayText) and the help text (lines separated by '\n', top right).
  void Draw(const OverlayFrame& frame, const OverlayStyle& style, const std::string& help);
  /// Writes the frame of the last Draw() as PNG (rows flipped by ffmpeg). Call before
  /// Present(). Throws ConfigError when ffmpeg fails.
  void WriteScreenshotPng(const std::string& png_path);
  /// Shows the frame (swaps buffers).
  void Present();

  /// Switches between following the tracked body and a free camera at the current view.
  void ToggleTracking();
  bool tracking() const { return camera_.type == mjCAMERA_TRACKING; }
  /// The horizontal direction the camera looks along, in W (unit vector, z = 0): where a push
  /// "in the direction the camera looks" goes.
  Vec3 LookDirection_W() const;

  mjvCamera* camera() { return &camera_; }
  mjvOption* option() { return &option_; }
  /// Framebuffer size in pixels.
  int width() const;
  int height() const;

 private:
  void MakeScene(const mjModel* model);
  void FreeScene();
  void OnMouseButton(int button, int action);
  void OnCursor(double x, double y);
  void OnScroll(double dy);

  const mjModel* model_;
  ViewerWindowOptions options_;
  GLFWwindow* window_ = nullptr;
  mjvScene scene_;
  mjvCamera camera_;
  mjvOption option_;
  mjrContext context_;
  int track_body_ = -1;
  std::vector<KeyPress> keys_;
  // mouse state of the callbacks
  bool button_left_ = false;
  bool button_middle_ = false;
  bool button_right_ = false;
  double last_x_ = 0.0;
  double last_y_ = 0.0;
};

}  // namespace hector::viewer

#include "hector/viewer/viewer_window.h"

#include <GLFW/glfw3.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <numbers>
#include <string>

#include "hector/common/error.h"
#include "hector/viewer/video_recorder.h"

namespace hector::viewer {
namespace {

constexpr int kMaxSceneGeoms = 6000;      // model geoms plus the overlays
constexpr double kScrollZoomStep = 0.05;  // relative zoom per scroll step (MuJoCo simulate)

// GamepadState copies GLFW's gamepad state index by index
static_assert(static_cast<int>(GamepadAxis::kLeftX) == GLFW_GAMEPAD_AXIS_LEFT_X);
static_assert(static_cast<int>(GamepadAxis::kRightTrigger) == GLFW_GAMEPAD_AXIS_RIGHT_TRIGGER);
static_assert(kNumGamepadAxes == GLFW_GAMEPAD_AXIS_LAST + 1);
static_assert(static_cast<int>(GamepadButton::kA) == GLFW_GAMEPAD_BUTTON_A);
static_assert(static_cast<int>(GamepadButton::kStart) == GLFW_GAMEPAD_BUTTON_START);
static_assert(static_cast<int>(GamepadButton::kDpadLeft) == GLFW_GAMEPAD_BUTTON_DPAD_LEFT);
static_assert(kNumGamepadButtons == GLFW_GAMEPAD_BUTTON_LAST + 1);

ViewerWindow* Self(GLFWwindow* window) {
  return static_cast<ViewerWindow*>(glfwGetWindowUserPointer(window));
}

}  // namespace

void RequireDisplay(const char* what) {
  const char* display = std::getenv("DISPLAY");
  if (display == nullptr || display[0] == '\0') {
    throw ConfigError(std::string(what) +
                      ": no X display (DISPLAY is not set); the viewer needs a screen, or run "
                      "it headless under `xvfb-run -a hector ...`");
  }
}

ViewerWindow::ViewerWindow(const mjModel* model, const ViewerWindowOptions& options)
    : model_(model), options_(options) {
  HECTOR_DEMAND(model != nullptr);
  if (options.width <= 0 || options.height <= 0) {
    throw ConfigError("", 0, "--width/--height", "must be positive");
  }
  RequireDisplay("view");
  if (glfwInit() != GLFW_TRUE) {
    throw ConfigError(std::string("view: cannot initialise GLFW on display '") +
                      std::getenv("DISPLAY") + "' (is the X server running? try `xvfb-run -a`)");
  }
  glfwWindowHint(GLFW_SAMPLES, 4);
  window_ = glfwCreateWindow(options.width, options.height, options.title.c_str(), nullptr,
                             nullptr);
  glfwDefaultWindowHints();
  if (window_ == nullptr) {
    throw ConfigError(std::string("view: cannot create a GLFW window with an OpenGL context on "
                                  "display '") + std::getenv("DISPLAY") + "'");
  }
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(1);

  mjv_defaultCamera(&camera_);
  mjv_defaultOption(&option_);
  mjv_defaultScene(&scene_);
  mjr_defaultContext(&context_);
  MakeScene(model);

  // camera: tracking the body, free at the model's centre without it
  track_body_ = options.track_body.empty() ? -1
                                           : mj_name2id(model, mjOBJ_BODY, options.track_body.c_str());
  if (track_body_ > 0) {
    camera_.type = mjCAMERA_TRACKING;
    camera_.trackbodyid = track_body_;
  } else {
    camera_.type = mjCAMERA_FREE;
    for (int i = 0; i < 3; ++i) camera_.lookat[i] = model->stat.center[i];
  }
  camera_.distance = options.distance;
  camera_.azimuth = options.azimuth;
  camera_.elevation = options.elevation;

  // our callbacks reach this object through the window's user pointer
  glfwSetWindowUserPointer(window_, this);
  glfwSetKeyCallback(window_, [](GLFWwindow* w, int key, int, int action, int mods) {
    if (action == GLFW_PRESS || action == GLFW_REPEAT) Self(w)->keys_.push_back({key, mods});
  });
  glfwSetMouseButtonCallback(window_, [](GLFWwindow* w, int button, int action, int) {
    Self(w)->OnMouseButton(button, action);
  });
  glfwSetCursorPosCallback(window_, [](GLFWwindow* w, double x, double y) {
    Self(w)->OnCursor(x, y);
  });
  glfwSetScrollCallback(window_, [](GLFWwindow* w, double, double dy) { Self(w)->OnScroll(dy); });
}

ViewerWindow::~ViewerWindow() {
  // GLFW itself stays initialised, as with the offscreen renderer
  glfwMakeContextCurrent(window_);
  FreeScene();
  glfwDestroyWindow(window_);
}

void ViewerWindow::MakeScene(const mjModel* model) {
  model_ = model;
  mjv_makeScene(model, &scene_, kMaxSceneGeoms);
  mjr_makeContext(model, &context_, mjFONTSCALE_100);
  mjr_setBuffer(mjFB_WINDOW, &context_);
}

void ViewerWindow::FreeScene() {
  mjr_freeContext(&context_);
  mjv_freeScene(&scene_);
}

void ViewerWindow::SetModel(const mjModel* model) {
  glfwMakeContextCurrent(window_);
  FreeScene();
  mjv_defaultScene(&scene_);
  mjr_defaultContext(&context_);
  MakeScene(model);
  if (camera_.type == mjCAMERA_TRACKING) camera_.trackbodyid = track_body_;
}

std::vector<KeyPress> ViewerWindow::PollEvents() {
  keys_.clear();
  glfwPollEvents();
  return keys_;
}

bool ViewerWindow::ShouldClose() const { return glfwWindowShouldClose(window_) == GLFW_TRUE; }

void ViewerWindow::RequestClose() { glfwSetWindowShouldClose(window_, GLFW_TRUE); }

bool ViewerWindow::ReadGamepad(GamepadState* state, std::string* name) const {
  for (int jid = GLFW_JOYSTICK_1; jid <= GLFW_JOYSTICK_LAST; ++jid) {
    if (glfwJoystickIsGamepad(jid) != GLFW_TRUE) continue;
    GLFWgamepadstate raw;
    if (glfwGetGamepadState(jid, &raw) != GLFW_TRUE) continue;
    for (int i = 0; i < kNumGamepadAxes; ++i) state->axes[i] = raw.axes[i];
    for (int i = 0; i < kNumGamepadButtons; ++i) state->buttons[i] = raw.buttons[i] == GLFW_PRESS;
    const char* n = glfwGetGamepadName(jid);
    *name = n != nullptr ? n : "gamepad";
    return true;
  }
  return false;
}

void ViewerWindow::UpdateScene(const mjData* data) {
  glfwMakeContextCurrent(window_);
  // mjv_updateScene only reads d in 2.2.2, but is declared with a non-const mjData*
  mjv_updateScene(model_, const_cast<mjData*>(data), &option_, nullptr, &camera_, mjCAT_ALL,
                  &scene_);
}

int ViewerWindow::width() const {
  int w = 0;
  int h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  return w;
}

int ViewerWindow::height() const {
  int w = 0;
  int h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  return h;
}

void ViewerWindow::Draw(const OverlayFrame& frame, const OverlayStyle& style,
                        const std::string& help) {
  glfwMakeContextCurrent(window_);
  const mjrRect viewport{0, 0, width(), height()};
  mjr_render(viewport, &scene_, &context_);
  DrawOverlayText(frame, style, viewport, &context_);
  if (!help.empty()) {
    mjr_overlay(style.font, mjGRID_TOPRIGHT, viewport, help.c_str(), nullptr, &context_);
  }
}

void ViewerWindow::WriteScreenshotPng(const std::string& png_path) {
  glfwMakeContextCurrent(window_);
  const int w = width();
  const int h = height();
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 3);
  mjr_readPixels(rgb.data(), nullptr, mjrRect{0, 0, w, h}, &context_);
  FfmpegPipe pipe(w, h, 1.0, {"-vf", "vflip", "-frames:v", "1", png_path});
  const bool written = pipe.Write(rgb);
  if (!pipe.Close() || !written) {
    throw ConfigError("screenshot " + png_path + ": " + pipe.error());
  }
}

void ViewerWindow::Present() { glfwSwapBuffers(window_); }

void ViewerWindow::ToggleTracking() {
  if (camera_.type == mjCAMERA_TRACKING) {
    // free camera where the tracking camera looked from (lookat from the last scene update)
    camera_.type = mjCAMERA_FREE;
    camera_.trackbodyid = -1;
  } else if (track_body_ > 0) {
    camera_.type = mjCAMERA_TRACKING;
    camera_.trackbodyid = track_body_;
  }
}

Vec3 ViewerWindow::LookDirection_W() const {
  // MuJoCo's camera looks along (cos el cos az, cos el sin az, sin el); horizontally along
  // (cos az, sin az)
  const double az = camera_.azimuth * std::numbers::pi / 180.0;
  return Vec3(std::cos(az), std::sin(az), 0.0);
}

// ---------------------------------------------------------------- mouse (MuJoCo simulate)

void ViewerWindow::OnMouseButton(int button, int action) {
  const bool down = action == GLFW_PRESS;
  if (button == GLFW_MOUSE_BUTTON_LEFT) button_left_ = down;
  if (button == GLFW_MOUSE_BUTTON_MIDDLE) button_middle_ = down;
  if (button == GLFW_MOUSE_BUTTON_RIGHT) button_right_ = down;
  glfwGetCursorPos(window_, &last_x_, &last_y_);
}

void ViewerWindow::OnCursor(double x, double y) {
  const double dx = x - last_x_;
  const double dy = y - last_y_;
  last_x_ = x;
  last_y_ = y;
  if (!button_left_ && !button_middle_ && !button_right_) return;
  int window_width = 0;
  int window_height = 0;
  glfwGetWindowSize(window_, &window_width, &window_height);
  if (window_height <= 0) return;
  const bool shift = glfwGetKey(window_, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS ||
                     glfwGetKey(window_, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
  // right: move, left: rotate, middle: zoom; shift: the horizontal variants
  int action = mjMOUSE_ZOOM;
  if (button_right_) {
    action = shift ? mjMOUSE_MOVE_H : mjMOUSE_MOVE_V;
  } else if (button_left_) {
    action = shift ? mjMOUSE_ROTATE_H : mjMOUSE_ROTATE_V;
  }
  mjv_moveCamera(model_, action, dx / window_height, dy / window_height, &scene_, &camera_);
}

void ViewerWindow::OnScroll(double dy) {
  mjv_moveCamera(model_, mjMOUSE_ZOOM, 0.0, -kScrollZoomStep * dy, &scene_, &camera_);
}

}  // namespace hector::viewer

#include "hector/viewer/video_recorder.h"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "hector/common/error.h"

namespace hector::viewer {
namespace {

constexpr int kMaxSceneGeoms = 4000;

std::string FormatFps(double fps) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.6g", fps);
  return buffer;
}

}  // namespace

// ---------------------------------------------------------------- OffscreenRenderer

OffscreenRenderer::OffscreenRenderer(const mjModel* model, int width, int height,
                                     const RenderOptions& options)
    : model_(model), width_(width), height_(height), options_(options) {
  HECTOR_DEMAND(model != nullptr);
  if (width <= 0 || height <= 0) {
    throw ConfigError("video: width and height must be positive, got " + std::to_string(width) +
                      "x" + std::to_string(height));
  }
  // a GL context needs an X display; headless runs go through `xvfb-run -a`
  const char* display = std::getenv("DISPLAY");
  if (display == nullptr || display[0] == '\0') {
    throw ConfigError(
        "video: no X display (DISPLAY is not set); run headless under `xvfb-run -a hector ...`");
  }
  if (glfwInit() != GLFW_TRUE) {
    throw ConfigError(std::string("video: cannot initialise GLFW on display '") + display +
                      "' (is the X server running? try `xvfb-run -a`)");
  }
  glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
  glfwWindowHint(GLFW_DOUBLEBUFFER, GLFW_FALSE);
  window_ = glfwCreateWindow(width, height, "hector offscreen", nullptr, nullptr);
  glfwDefaultWindowHints();
  if (window_ == nullptr) {
    throw ConfigError(std::string("video: cannot create a hidden GLFW window with an OpenGL "
                                  "context on display '") + display + "'");
  }
  glfwMakeContextCurrent(window_);

  mjv_defaultScene(&scene_);
  mjv_defaultCamera(&camera_);
  mjv_defaultOption(&option_);
  mjr_defaultContext(&context_);
  mjv_makeScene(model, &scene_, kMaxSceneGeoms);

  // text (overlay panel and caption) scaled with the image: 1280x720 at 150 %
  const int font_scale =
      height >= 1000 ? mjFONTSCALE_200 : height >= 600 ? mjFONTSCALE_150 : mjFONTSCALE_100;
  // the offscreen buffer is sized from the model's visual/global and visual/quality; raise
  // the size or set the quality on a copy
  const bool set_quality =
      (options.multisamples >= 0 && options.multisamples != model->vis.quality.offsamples) ||
      (options.shadow_size > 0 && options.shadow_size != model->vis.quality.shadowsize);
  if (model->vis.global.offwidth < width || model->vis.global.offheight < height ||
      set_quality) {
    mjModel* copy = mj_copyModel(nullptr, model);
    copy->vis.global.offwidth = std::max(width, model->vis.global.offwidth);
    copy->vis.global.offheight = std::max(height, model->vis.global.offheight);
    if (options.multisamples >= 0) copy->vis.quality.offsamples = options.multisamples;
    if (options.shadow_size > 0) copy->vis.quality.shadowsize = options.shadow_size;
    mjr_makeContext(copy, &context_, font_scale);
    mj_deleteModel(copy);
  } else {
    mjr_makeContext(model, &context_, font_scale);
  }
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  if (context_.currentBuffer != mjFB_OFFSCREEN || context_.offWidth < width ||
      context_.offHeight < height) {
    mjr_freeContext(&context_);
    mjv_freeScene(&scene_);
    glfwDestroyWindow(window_);
    throw ConfigError("video: the OpenGL context has no " + std::to_string(width) + "x" +
                      std::to_string(height) + " offscreen framebuffer");
  }

  // tracking camera on the trunk, free camera when the body does not exist
  const int body = options.track_body.empty() || options.lookat_W
                       ? -1
                       : mj_name2id(model, mjOBJ_BODY, options.track_body.c_str());
  if (body > 0) {
    camera_.type = mjCAMERA_TRACKING;
    camera_.trackbodyid = body;
  } else {
    camera_.type = mjCAMERA_FREE;
    for (int i = 0; i < 3; ++i) {
      camera_.lookat[i] = options.lookat_W ? (*options.lookat_W)[i] : model->stat.center[i];
    }
  }
  camera_.distance = options.distance;
  camera_.azimuth = options.azimuth;
  camera_.elevation = options.elevation;
  option_.flags[mjVIS_CONTACTFORCE] = options.show_contact_forces ? 1 : 0;
  rgb_.resize(static_cast<size_t>(width) * static_cast<size_t>(height) * 3);
}

OffscreenRenderer::~OffscreenRenderer() {
  // GLFW itself stays initialised: a viewer in the same process may still use it
  glfwMakeContextCurrent(window_);
  mjr_freeContext(&context_);
  mjv_freeScene(&scene_);
  glfwDestroyWindow(window_);
}

const std::vector<std::uint8_t>& OffscreenRenderer::Render(const mjData* data) {
  return Render(data, nullptr);
}

const std::vector<std::uint8_t>& OffscreenRenderer::Render(const mjData* data,
                                                           const OverlayFrame* overlay) {
  glfwMakeContextCurrent(window_);
  // mjv_updateScene only reads d in 2.2.2, but is declared with a non-const mjData*
  mjv_updateScene(model_, const_cast<mjData*>(data), &option_, nullptr, &camera_, mjCAT_ALL,
                  &scene_);
  if (overlay != nullptr) AddOverlayGeoms(*overlay, options_.overlay_style, &scene_);
  const mjrRect viewport{0, 0, width_, height_};
  mjr_render(viewport, &scene_, &context_);
  if (overlay != nullptr) DrawOverlayText(*overlay, options_.overlay_style, viewport, &context_);
  mjr_readPixels(rgb_.data(), nullptr, viewport, &context_);
  return rgb_;
}

// ---------------------------------------------------------------- FfmpegPipe

namespace {

// ffmpeg reading rgb24 frames of width x height at fps on stdin, then output_args
io::ProcessPipe StartFfmpeg(int width, int height, double fps,
                            const std::vector<std::string>& output_args,
                            const std::string& ffmpeg) {
  std::vector<std::string> args = {ffmpeg,        "-y",     "-loglevel", "error", "-nostdin",
                                   "-f",          "rawvideo", "-pix_fmt", "rgb24", "-s",
                                   std::to_string(width) + "x" + std::to_string(height),
                                   "-r",          FormatFps(fps), "-i",   "-"};
  args.insert(args.end(), output_args.begin(), output_args.end());
  try {
    return io::ProcessPipe(args);
  } catch (const ConfigError& e) {
    throw ConfigError(std::string("video: ") + e.what() + " (install ffmpeg)");
  }
}

}  // namespace

FfmpegPipe::FfmpegPipe(int width, int height, double fps,
                       const std::vector<std::string>& output_args, const std::string& ffmpeg)
    : width_(width), height_(height), pipe_(StartFfmpeg(width, height, fps, output_args, ffmpeg)) {}

FfmpegPipe::~FfmpegPipe() { Close(); }

bool FfmpegPipe::Write(const std::vector<std::uint8_t>& rgb) {
  HECTOR_DEMAND(rgb.size() == static_cast<size_t>(width_) * static_cast<size_t>(height_) * 3);
  return pipe_.Write(rgb.data(), rgb.size());
}

bool FfmpegPipe::Close() { return pipe_.Close(); }

// ---------------------------------------------------------------- VideoRecorder

namespace {

int EvenSize(int pixels, const char* what) {
  if (pixels <= 0 || pixels % 2 != 0) {
    throw ConfigError(std::string("video: ") + what + " must be a positive even number of pixels "
                      "(yuv420p), got " + std::to_string(pixels));
  }
  return pixels;
}

double PositiveFps(double fps) {
  if (!(fps > 0.0) || !std::isfinite(fps)) {
    throw ConfigError("video: fps must be positive, got " + FormatFps(fps));
  }
  return fps;
}

}  // namespace

VideoRecorder::VideoRecorder(const mjModel* model, int width, int height, double fps,
                             const std::string& output_path, const RenderOptions& options)
    : fps_(PositiveFps(fps)),
      output_path_(output_path),
      renderer_(model, EvenSize(width, "width"), EvenSize(height, "height"), options),
      pipe_(width, height, fps,
            {"-vf", "vflip", "-c:v", "libx264", "-preset", "veryfast", "-pix_fmt", "yuv420p",
             "-movflags", "+faststart", output_path}) {}

VideoRecorder::~VideoRecorder() { Close(); }

bool VideoRecorder::FrameDue(double t) {
  if (next_frame_time_ < 0.0) next_frame_time_ = t;
  if (t + 1e-9 < next_frame_time_) return false;
  next_frame_time_ += 1.0 / fps_;
  // a jump in time (reset, long step) must not queue up frames
  if (next_frame_time_ <= t) next_frame_time_ = t + 1.0 / fps_;
  return true;
}

bool VideoRecorder::AddFrame(const mjData* data, const OverlayFrame* overlay) {
  if (!pipe_.Write(renderer_.Render(data, overlay))) return false;
  ++frame_count_;
  return true;
}

bool VideoRecorder::Close() { return pipe_.Close(); }

// ---------------------------------------------------------------- snapshot

void WriteSnapshotPng(const mjModel* model, const mjData* data, int width, int height,
                      const std::string& png_path, const RenderOptions& options) {
  OffscreenRenderer renderer(model, width, height, options);
  FfmpegPipe pipe(width, height, 1.0, {"-vf", "vflip", "-frames:v", "1", png_path});
  const bool written = pipe.Write(renderer.Render(data));
  if (!pipe.Close() || !written) {
    throw ConfigError("snapshot " + png_path + ": " + pipe.error());
  }
}

}  // namespace hector::viewer

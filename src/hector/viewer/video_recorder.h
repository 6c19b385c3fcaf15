// Headless rendering of a MuJoCo simulation (SPEC section 12: "Headless video via Xvfb +
// ffmpeg"). OffscreenRenderer draws a model into an offscreen framebuffer of a hidden GLFW
// window with a camera tracking the trunk and reads the pixels back as RGB; VideoRecorder
// pipes those frames to ffmpeg, which encodes an H.264 MP4; WriteSnapshotPng encodes a single
// frame as PNG.
//
// A GL context needs an X display: run headless programs under `xvfb-run -a` (Mesa's
// software renderer). Without a display, or without ffmpeg on PATH, the constructors throw
// hector::ConfigError with a message that says so, before anything is simulated.
//
// Usage (runner):
//   viewer::VideoRecorder video(model, 1280, 720, 30.0, out_dir + "/video.mp4");
//   ... each tick after mj_step:  if (video.FrameDue(data->time)) video.AddFrame(data);
//   video.Close();
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hector/io/subprocess.h"
#include "hector/viewer/overlays.h"

struct GLFWwindow;

namespace hector::viewer {

/// Camera and scene settings of the offscreen renderer.
struct RenderOptions {
  std::string track_body = "trunk";  // tracking camera target; empty or absent: free camera
  // free camera looking at this W point [m] (track_body is then ignored); none: the tracked
  // body, or the model's centre
  std::optional<std::array<double, 3>> lookat_W;
  double distance = 2.2;             // m, camera distance from the target
  double azimuth = 135.0;            // deg, about W z (MuJoCo's convention)
  double elevation = -15.0;          // deg, negative looks down
  bool show_contact_forces = false;  // MuJoCo's contact force arrows
  // offscreen multisampling and shadow map size; -1: the model's (visual/quality offsamples,
  // shadowsize). Mesa's software GL under Xvfb spends most of a frame on 4x multisampling
  int multisamples = -1;
  int shadow_size = -1;              // pixels
  OverlayStyle overlay_style;        // the project's overlays (Render with an OverlayFrame)
};

/// Renders an mjModel into an offscreen buffer of a hidden GLFW window (one GL context per
/// renderer). Not copyable. All calls on the thread that constructed it.
class OffscreenRenderer {
 public:
  /// Opens the hidden window and creates mjvScene/mjrContext for model (which must outlive
  /// the renderer). width and height in pixels; the model's offscreen buffer size
  /// (visual/global offwidth, offheight) is raised when smaller. Throws ConfigError when
  /// there is no display or no GL context.
  OffscreenRenderer(const mjModel* model, int width, int height,
                    const RenderOptions& options = RenderOptions{});
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  /// Draws data's current state and returns the RGB pixels (width * height * 3 bytes, rows
  /// bottom to top as OpenGL reads them). mjv_updateScene reads data only (MuJoCo 2.2.2
  /// declares it non-const). The buffer is reused; valid until the next Render().
  const std::vector<std::uint8_t>& Render(const mjData* data);
  /// The same with the project's overlays (overlays.h) drawn over the scene: overlay's geoms
  /// added after mjv_updateScene, its panel and caption after mjr_render, in
  /// options.overlay_style. overlay nullptr: as Render(data).
  const std::vector<std::uint8_t>& Render(const mjData* data, const OverlayFrame* overlay);

  int width() const { return width_; }
  int height() const { return height_; }
  mjvCamera* camera() { return &camera_; }

 private:
  const mjModel* model_;
  int width_;
  int height_;
  GLFWwindow* window_ = nullptr;
  mjvScene scene_;
  mjvCamera camera_;
  mjvOption option_;
  mjrContext context_;
  RenderOptions options_;
  std::vector<std::uint8_t> rgb_;
};

/// A child ffmpeg process (io::ProcessPipe) reading raw rgb24 frames (bottom-up rows) on its
/// stdin.
class FfmpegPipe {
 public:
  /// Starts `ffmpeg -y -loglevel error -f rawvideo -pix_fmt rgb24 -s WxH -r fps -i -` followed
  /// by output_args (e.g. {"-vf", "vflip", "-pix_fmt", "yuv420p", "out.mp4"}). Throws
  /// ConfigError when ffmpeg cannot be started.
  FfmpegPipe(int width, int height, double fps, const std::vector<std::string>& output_args,
             const std::string& ffmpeg = "ffmpeg");
  /// Closes the pipe and waits for ffmpeg (see Close()).
  ~FfmpegPipe();
  FfmpegPipe(const FfmpegPipe&) = delete;
  FfmpegPipe& operator=(const FfmpegPipe&) = delete;

  /// Writes one frame of width * height * 3 bytes. Returns false (and keeps the reason in
  /// error()) when ffmpeg has exited; SIGPIPE is blocked during the write, never raised.
  bool Write(const std::vector<std::uint8_t>& rgb);
  /// Closes ffmpeg's stdin and waits for it. True when ffmpeg exited with status 0 and every
  /// write succeeded. Idempotent.
  bool Close();
  const std::string& error() const { return pipe_.error(); }

 private:
  int width_;
  int height_;
  io::ProcessPipe pipe_;
};

/// Records a running simulation to an MP4 file (H.264, yuv420p) at a fixed frame rate of
/// simulated time.
class VideoRecorder {
 public:
  /// width and height in pixels (even, for yuv420p), fps frames per simulated second,
  /// output_path the .mp4 file (overwritten). Throws ConfigError for bad sizes, no display
  /// or no ffmpeg.
  VideoRecorder(const mjModel* model, int width, int height, double fps,
                const std::string& output_path, const RenderOptions& options = RenderOptions{});
  /// Finishes the file (Close()).
  ~VideoRecorder();
  VideoRecorder(const VideoRecorder&) = delete;
  VideoRecorder& operator=(const VideoRecorder&) = delete;

  /// True when simulated time t (s) has reached the next frame time (the first frame is due
  /// at the first call); advances the frame clock by 1/fps per true. The runner calls
  /// AddFrame() when it says so.
  bool FrameDue(double t);
  /// Renders data (with overlay drawn over it, when not nullptr) and appends the frame.
  /// Returns false when ffmpeg failed (error()).
  bool AddFrame(const mjData* data, const OverlayFrame* overlay = nullptr);
  /// Finishes the MP4. True on success. Idempotent.
  bool Close();

  int frame_count() const { return frame_count_; }
  const std::string& output_path() const { return output_path_; }
  const std::string& error() const { return pipe_.error(); }
  OffscreenRenderer* renderer() { return &renderer_; }

 private:
  double fps_;
  std::string output_path_;
  OffscreenRenderer renderer_;
  FfmpegPipe pipe_;
  double next_frame_time_ = -1.0;
  int frame_count_ = 0;
};

/// Renders data once and writes it as a PNG file (ffmpeg encodes the frame). Throws
/// ConfigError on no display / no ffmpeg / an ffmpeg failure.
void WriteSnapshotPng(const mjModel* model, const mjData* data, int width, int height,
                      const std::string& png_path, const RenderOptions& options = RenderOptions{});

}  // namespace hector::viewer

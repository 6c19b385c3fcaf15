// Headless video of a scenario run (issue #16 item 3, SPEC section 12): `hector run SCENARIO
// --video FILE.mp4` and `hector suite --video DIR` record the run at 30 or 60 frames per
// simulated second with the project's overlays (overlays.h, filled by overlay_source.h), the
// text panel and a caption, through VideoRecorder (frames piped to ffmpeg, H.264 MP4).
//
// RunVideo is the run's scenario::RunObserver: before each tick it renders the loop's state
// when a frame is due, so a run of D seconds gives round(D fps) frames covering [0, D). A
// failing ffmpeg mid-way ends only the video; the run still writes its log and metrics and
// reports the video's error (RunResult::observer_error, exit code 1).
//
// Needs an X display: run under `xvfb-run -a`. CheckVideoAvailable() says so up front
// (ConfigError, exit 2), before anything is simulated.
#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <string>

#include "hector/scenario/runner.h"
#include "hector/viewer/overlay_source.h"
#include "hector/viewer/overlays.h"
#include "hector/viewer/video_recorder.h"

namespace hector::viewer {

/// Settings of a run's video.
struct RunVideoOptions {
  double fps = 30.0;    // frames per simulated second (the CLI takes 30 or 60)
  int width = 1280;     // pixels, even
  int height = 720;     // pixels, even
  // camera (tracks the trunk by default), overlay style and quality: no multisampling and a
  // 1024 px shadow map (Mesa under Xvfb, 1280x720: about 250 ms a frame against 650 ms with
  // the model's 4x multisampling and 4096 px shadows, measured on the loaded CI machine)
  RenderOptions render = [] {
    RenderOptions options;
    options.multisamples = 0;
    options.shadow_size = 1024;
    return options;
  }();
};

/// Throws ConfigError when no video can be recorded here: no X display (DISPLAY unset; the
/// message says to run under `xvfb-run -a`), GLFW cannot open it, or ffmpeg cannot be run.
void CheckVideoAvailable();

/// Throws ConfigError naming key (e.g. "--video-fps") unless fps is 30 or 60.
void CheckVideoFps(double fps, const std::string& key);

/// Reads "WIDTHxHEIGHT" (pixels, even, 16 to 4096, e.g. "1280x720") into options' width and
/// height. Throws ConfigError naming key (e.g. "--video-size") otherwise.
void ParseVideoSize(const std::string& text, const std::string& key, RunVideoOptions* options);

/// Records one run into an MP4 file (see the file comment). Not copyable.
class RunVideo : public scenario::RunObserver {
 public:
  /// Opens the renderer and ffmpeg for loop's plant (which must outlive this) writing path
  /// (its folder is created); title starts the caption. Throws ConfigError like
  /// VideoRecorder (no display, no ffmpeg, bad size or fps) or when the folder cannot be made.
  RunVideo(const scenario::ClosedLoop& loop, const std::string& path, const std::string& title,
           const RunVideoOptions& options);
  ~RunVideo() override;
  RunVideo(const RunVideo&) = delete;
  RunVideo& operator=(const RunVideo&) = delete;

  /// Renders loop's state with its overlays when a frame is due at loop.time(). The panel's
  /// real-time factor is the simulation's own (wall time spent rendering left out). False
  /// when ffmpeg failed (error()).
  bool Observe(const scenario::ClosedLoop& loop) override;
  /// Finishes the MP4. False when ffmpeg failed.
  bool Finish() override;
  std::string error() const override;

  int frame_count() const { return video_.frame_count(); }
  const std::string& path() const { return video_.output_path(); }
  /// The overlay frame of the last rendered frame.
  const OverlayFrame& overlay() const { return frame_; }
  /// The renderer (its camera as of the last frame).
  OffscreenRenderer* renderer() { return video_.renderer(); }

 private:
  using Clock = std::chrono::steady_clock;
  VideoRecorder video_;
  OverlayFrame frame_;
  OverlayContext context_;
  Clock::time_point start_;
  double render_wall_s_ = 0.0;  // s, wall time spent in rendering and encoding
  std::string failure_;         // what failed ("" while all is well)
};

/// The video file of a run whose folder is out_dir: path for a single run; for a trial of a
/// set (out_dir ending in trial_<value>, trials.h) path's stem + "_trial_<value>.mp4" beside it.
std::string RunVideoPath(const std::string& path, const std::string& out_dir);

/// The video file of a suite run: dir/<scenario name>.mp4, or dir/<scenario
/// name>_trial_<value>.mp4 for a trial (out_dir ending in trial_<value>).
std::string SuiteVideoPath(const std::string& dir, const std::string& scenario_name,
                           const std::string& out_dir);

/// RunOptions::make_observer of `hector run --video path`: a RunVideo into
/// RunVideoPath(path, out_dir), titled with the scenario name (and trial).
std::function<std::unique_ptr<scenario::RunObserver>(const scenario::ClosedLoop&,
                                                     const std::string&)>
MakeRunVideoFactory(const std::string& path, const RunVideoOptions& options);

/// SuiteOptions::make_observer of `hector suite --video dir`: a RunVideo into
/// SuiteVideoPath(dir, scenario name, out_dir).
std::function<std::unique_ptr<scenario::RunObserver>(const scenario::ClosedLoop&,
                                                     const std::string&)>
MakeSuiteVideoFactory(const std::string& dir, const RunVideoOptions& options);

}  // namespace hector::viewer

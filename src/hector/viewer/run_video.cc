#include "hector/viewer/run_video.h"

#include <GLFW/glfw3.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <system_error>

#include "hector/common/error.h"
#include "hector/io/subprocess.h"

namespace hector::viewer {
namespace fs = std::filesystem;
namespace {

constexpr char kTrialPrefix[] = "trial_";

// "trial_<value>" when out_dir is a trial's folder, else ""
std::string TrialFolder(const std::string& out_dir) {
  const std::string name = fs::path(out_dir).filename().string();
  return name.rfind(kTrialPrefix, 0) == 0 ? name : "";
}

// path with its folder created; ConfigError naming key when it cannot be
std::string WithFolder(const std::string& path, const char* key) {
  const fs::path parent = fs::path(path).parent_path();
  if (!parent.empty()) {
    std::error_code ec;
    fs::create_directories(parent, ec);
    if (ec) throw ConfigError(path, 0, key, "cannot create the folder: " + ec.message());
  }
  return path;
}

std::string Title(const scenario::ClosedLoop& loop, const std::string& out_dir) {
  const std::string trial = TrialFolder(out_dir);
  return loop.config().scenario.name + (trial.empty() ? "" : " " + trial);
}

}  // namespace

void CheckVideoAvailable() {
  const char* display = std::getenv("DISPLAY");
  if (display == nullptr || display[0] == '\0') {
    throw ConfigError("", 0, "--video",
                      "no X display (DISPLAY is not set) to render the video on; run headless "
                      "under `xvfb-run -a hector ...`");
  }
  if (glfwInit() != GLFW_TRUE) {
    throw ConfigError("", 0, "--video",
                      std::string("cannot open the X display '") + display +
                          "' to render the video (is the X server running? try `xvfb-run -a "
                          "hector ...`)");
  }
  if (!io::RunProcess({"ffmpeg", "-version"}).started()) {
    throw ConfigError("", 0, "--video", "ffmpeg is not on PATH (install the ffmpeg package)");
  }
}

void CheckVideoFps(double fps, const std::string& key) {
  if (fps != 30.0 && fps != 60.0) {
    throw ConfigError("", 0, key, "must be 30 or 60 frames per simulated second");
  }
}

void ParseVideoSize(const std::string& text, const std::string& key, RunVideoOptions* options) {
  int width = 0;
  int height = 0;
  char x = 0;
  char rest = 0;
  const bool parsed = std::sscanf(text.c_str(), "%d%c%d%c", &width, &x, &height, &rest) == 3 &&
                      x == 'x';
  const auto good = [](int pixels) { return pixels >= 16 && pixels <= 4096 && pixels % 2 == 0; };
  if (!parsed || !good(width) || !good(height)) {
    throw ConfigError("", 0, key,
                      "'" + text + "' is not WIDTHxHEIGHT in even pixels from 16 to 4096 "
                      "(e.g. 1280x720)");
  }
  options->width = width;
  options->height = height;
}

RunVideo::RunVideo(const scenario::ClosedLoop& loop, const std::string& path,
                   const std::string& title, const RunVideoOptions& options)
    : video_(loop.plant().model(), options.width, options.height, options.fps,
             WithFolder(path, "--video"), options.render),
      start_(Clock::now()) {
  context_.title = title;
}

RunVideo::~RunVideo() = default;

bool RunVideo::Observe(const scenario::ClosedLoop& loop) {
  if (!failure_.empty()) return false;
  if (!video_.FrameDue(loop.time())) return true;
  const Clock::time_point t0 = Clock::now();
  // the simulation's own speed: wall time so far without the time spent on the video
  const double sim_wall = std::chrono::duration<double>(t0 - start_).count() - render_wall_s_;
  context_.realtime_factor = sim_wall > 0.0 && loop.time() > 0.0 ? loop.time() / sim_wall : 0.0;
  FillOverlayFrame(loop, context_, &frame_);
  const bool ok = video_.AddFrame(loop.plant().data(), &frame_);
  render_wall_s_ += std::chrono::duration<double>(Clock::now() - t0).count();
  if (!ok) failure_ = "video " + video_.output_path() + ": ffmpeg failed: " + video_.error();
  return ok;
}

bool RunVideo::Finish() {
  if (video_.Close()) return failure_.empty();
  if (failure_.empty()) {
    failure_ = "video " + video_.output_path() + ": ffmpeg failed: " + video_.error();
  }
  return false;
}

std::string RunVideo::error() const { return failure_; }

std::string RunVideoPath(const std::string& path, const std::string& out_dir) {
  const std::string trial = TrialFolder(out_dir);
  if (trial.empty()) return path;
  const fs::path p(path);
  const std::string ext = p.has_extension() ? p.extension().string() : ".mp4";
  return (p.parent_path() / (p.stem().string() + "_" + trial + ext)).string();
}

std::string SuiteVideoPath(const std::string& dir, const std::string& scenario_name,
                           const std::string& out_dir) {
  const std::string trial = TrialFolder(out_dir);
  return (fs::path(dir) / (scenario_name + (trial.empty() ? "" : "_" + trial) + ".mp4"))
      .string();
}

std::function<std::unique_ptr<scenario::RunObserver>(const scenario::ClosedLoop&,
                                                     const std::string&)>
MakeRunVideoFactory(const std::string& path, const RunVideoOptions& options) {
  return [path, options](const scenario::ClosedLoop& loop, const std::string& out_dir) {
    return std::make_unique<RunVideo>(loop, RunVideoPath(path, out_dir), Title(loop, out_dir),
                                      options);
  };
}

std::function<std::unique_ptr<scenario::RunObserver>(const scenario::ClosedLoop&,
                                                     const std::string&)>
MakeSuiteVideoFactory(const std::string& dir, const RunVideoOptions& options) {
  return [dir, options](const scenario::ClosedLoop& loop, const std::string& out_dir) {
    return std::make_unique<RunVideo>(
        loop, SuiteVideoPath(dir, loop.config().scenario.name, out_dir), Title(loop, out_dir),
        options);
  };
}

}  // namespace hector::viewer

// The video of a run (viewer/run_video.h) through RunScenario, on a virtual display: 2 s of
// the walk scenario at 30 fps is an MP4 of 60 frames and 2 s (ffprobe); a frame taken back out
// of the MP4 (ffmpeg) shows the robot where the camera projects it (against the same view with
// the robot moved away) and the overlays (the MPC arrows' green, the text panel; against the
// same view without overlays). A failing ffmpeg ends only the video: the run still writes its
// log and metrics and reports the error. No display is a ConfigError naming xvfb-run.
#include "hector/viewer/run_video.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "hector/common/error.h"
#include "hector/sim/mujoco_util.h"

namespace hector::viewer {
namespace {

namespace fs = std::filesystem;

constexpr int kWidth = 640;
constexpr int kHeight = 360;
constexpr int kProbeFrame = 45;  // t = 1.5 s: double stance, the MPC running

fs::path FreshDir(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) /
                       ("hector_run_video_test_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string Capture(const std::string& command) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return out;
  char buffer[256];
  while (std::fgets(buffer, sizeof(buffer), pipe) != nullptr) out += buffer;
  pclose(pipe);
  return out;
}

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void RequireDisplayAndFfmpeg() {
  const char* display = std::getenv("DISPLAY");
  ASSERT_TRUE(display != nullptr && display[0] != '\0')
      << "no X display: run the test under tools/with_xvfb.sh (ctest does)";
  ASSERT_EQ(std::system("ffmpeg -version > /dev/null 2>&1"), 0) << "ffmpeg (setup.sh installs it)";
  ASSERT_EQ(std::system("ffprobe -version > /dev/null 2>&1"), 0) << "ffprobe (package ffmpeg)";
}

scenario::RunConfig Walk(double duration_s) {
  scenario::LoadOptions options;
  options.overrides = {"duration_s=" + std::to_string(duration_s)};
  return scenario::LoadRunConfig(std::string(HECTOR_SOURCE_DIR) + "/scenarios/walk.yaml",
                                 options);
}

RunVideoOptions SmallVideo() {
  RunVideoOptions options;
  options.width = kWidth;
  options.height = kHeight;
  return options;
}

// RGB image, rows top to bottom
using Image = std::vector<std::uint8_t>;

// OpenGL's rows bottom to top, flipped
Image FlipRows(const std::vector<std::uint8_t>& rgb) {
  Image out(rgb.size());
  const std::size_t row = static_cast<std::size_t>(kWidth) * 3;
  for (int y = 0; y < kHeight; ++y) {
    std::copy_n(rgb.begin() + static_cast<std::ptrdiff_t>((kHeight - 1 - y) * row), row,
                out.begin() + static_cast<std::ptrdiff_t>(y * row));
  }
  return out;
}

struct Box {
  int x0 = kWidth, y0 = kHeight, x1 = -1, y1 = -1;  // pixels, inclusive
};

// What ProbeVideo saw at frame kProbeFrame (owned by the test: the runner destroys its
// observer at the end of the run).
struct Probe {
  bool done = false;
  Box robot_box;            // the robot's geoms projected with the frame's camera
  Image plain;              // the frame's view without overlays
  Image background;         // the frame's view, the robot far away
  bool green_arrow = false;  // the frame's overlay has an MPC force arrow
};

// Wraps the run's RunVideo and, when frame kProbeFrame has been rendered (the plant still at
// its state), records where the robot is in the picture and renders the same view twice more:
// without overlays, and with the robot moved 100 m away.
class ProbeVideo : public scenario::RunObserver {
 public:
  ProbeVideo(std::unique_ptr<RunVideo> video, Probe* probe)
      : video_(std::move(video)), probe_(probe) {}
  bool Observe(const scenario::ClosedLoop& loop) override {
    const bool ok = video_->Observe(loop);
    if (ok && !probe_->done && video_->frame_count() == kProbeFrame + 1) Look(loop);
    return ok;
  }
  bool Finish() override { return video_->Finish(); }
  std::string error() const override { return video_->error(); }

 private:
  void Look(const scenario::ClosedLoop& loop) {
    probe_->done = true;
    const mjModel* m = loop.plant().model();
    const mjData* d = loop.plant().data();
    const mjvCamera& camera = *video_->renderer()->camera();
    // the view of the frame as a free camera at the tracking camera's last look-at point
    RenderOptions options = SmallVideo().render;
    options.lookat_W = std::array<double, 3>{camera.lookat[0], camera.lookat[1], camera.lookat[2]};
    options.distance = camera.distance;
    options.azimuth = camera.azimuth;
    options.elevation = camera.elevation;
    OffscreenRenderer renderer(m, kWidth, kHeight, options);
    probe_->plain = FlipRows(renderer.Render(d));
    // project every robot geom (bodies under the trunk) with that camera (MuJoCo: forward from
    // azimuth and elevation, vertical field of view fovy)
    const double deg = std::numbers::pi / 180.0;
    const double az = camera.azimuth * deg;
    const double el = camera.elevation * deg;
    const Vec3 forward(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
    const Vec3 right = forward.cross(Vec3::UnitZ()).normalized();
    const Vec3 up = right.cross(forward);
    const Vec3 lookat(camera.lookat[0], camera.lookat[1], camera.lookat[2]);
    const Vec3 eye = lookat - camera.distance * forward;
    const double focal = 0.5 * kHeight / std::tan(0.5 * m->vis.global.fovy * deg);
    const int trunk = loop.plant().trunk_body();
    Box& box = probe_->robot_box;
    for (int g = 0; g < m->ngeom; ++g) {
      if (m->body_rootid[m->geom_bodyid[g]] != m->body_rootid[trunk]) continue;
      const Vec3 p =
          Vec3(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1], d->geom_xpos[3 * g + 2]) - eye;
      const double z = p.dot(forward);
      const int u = static_cast<int>(std::lround(0.5 * kWidth + focal * p.dot(right) / z));
      const int v = static_cast<int>(std::lround(0.5 * kHeight - focal * p.dot(up) / z));
      box.x0 = std::min(box.x0, u);
      box.x1 = std::max(box.x1, u);
      box.y0 = std::min(box.y0, v);
      box.y1 = std::max(box.y1, v);
    }
    for (const FootOverlay& foot : video_->overlay().feet) {
      probe_->green_arrow = probe_->green_arrow || (foot.mpc_stance && foot.f_mpc_W.z() > 20.0);
    }
    // the robot 100 m away along x, everything else the same
    sim::DataPtr moved(mj_makeData(m));
    mj_copyData(moved.get(), m, d);
    moved->qpos[m->jnt_qposadr[m->body_jntadr[trunk]]] += 100.0;
    mj_forward(m, moved.get());
    probe_->background = FlipRows(renderer.Render(moved.get()));
  }

  std::unique_ptr<RunVideo> video_;
  Probe* probe_;
};

// mean |a - b| over the channels of the pixels in [x0, x1] x [y0, y1]
double MeanDifference(const Image& a, const Image& b, int x0, int y0, int x1, int y1) {
  double sum = 0.0;
  int n = 0;
  for (int y = std::max(0, y0); y <= std::min(kHeight - 1, y1); ++y) {
    for (int x = std::max(0, x0); x <= std::min(kWidth - 1, x1); ++x) {
      for (int c = 0; c < 3; ++c) {
        const std::size_t i = (static_cast<std::size_t>(y) * kWidth + x) * 3 + c;
        sum += std::abs(static_cast<int>(a[i]) - static_cast<int>(b[i]));
        ++n;
      }
    }
  }
  return n > 0 ? sum / n : 0.0;
}

// pixels of the MPC arrows' green (0.1, 0.85, 0.2), lit or shaded
int GreenPixels(const Image& rgb) {
  int n = 0;
  for (std::size_t i = 0; i + 2 < rgb.size(); i += 3) {
    const int r = rgb[i], g = rgb[i + 1], b = rgb[i + 2];
    if (g > 100 && g > r + 50 && g > b + 50) ++n;
  }
  return n;
}

TEST(RunVideoTest, TwoSecondsOfWalkingWithTheRobotAndItsOverlays) {
  ASSERT_NO_FATAL_FAILURE(RequireDisplayAndFfmpeg());
  const fs::path dir = FreshDir("walk");
  const fs::path mp4 = dir / "videos" / "walk.mp4";
  scenario::RunOptions options;
  options.out_dir = (dir / "run").string();
  options.plots = false;
  Probe probe;
  const auto make_video = MakeRunVideoFactory(mp4.string(), SmallVideo());
  options.make_observer = [&](const scenario::ClosedLoop& loop, const std::string& out_dir) {
    auto video = make_video(loop, out_dir);
    return std::make_unique<ProbeVideo>(
        std::unique_ptr<RunVideo>(static_cast<RunVideo*>(video.release())), &probe);
  };
  const scenario::RunResult result = scenario::RunScenario(Walk(2.0), options);
  ASSERT_FALSE(result.error) << result.error_message;
  EXPECT_EQ(result.observer_error, "");
  EXPECT_NEAR(result.metrics.duration, 2.0, 1e-6);
  ASSERT_TRUE(fs::exists(mp4));

  // ffprobe: the frames and the duration of the run at 30 fps (60 +- 1)
  const std::string probe_out =
      Capture("ffprobe -v error -select_streams v:0 -count_frames -show_entries "
              "stream=nb_read_frames,width,height,duration -of csv=p=0 '" + mp4.string() + "'");
  int width = 0, height = 0, frames = 0;
  double duration = 0.0;
  ASSERT_EQ(std::sscanf(probe_out.c_str(), "%d,%d,%lf,%d", &width, &height, &duration, &frames),
            4)
      << probe_out;
  EXPECT_EQ(width, kWidth);
  EXPECT_EQ(height, kHeight);
  EXPECT_NEAR(frames, 30.0 * result.metrics.duration, 1.0);
  EXPECT_NEAR(duration, result.metrics.duration, 1.0 / 30.0);

  // frame kProbeFrame out of the MP4, as RGB rows top to bottom
  ASSERT_TRUE(probe.done);
  const fs::path raw = dir / "frame.rgb";
  ASSERT_EQ(std::system(("ffmpeg -y -v error -i '" + mp4.string() + "' -vf 'select=eq(n\\," +
                         std::to_string(kProbeFrame) + ")' -vframes 1 -f rawvideo -pix_fmt rgb24 '" +
                         raw.string() + "'")
                            .c_str()),
            0);
  const std::string bytes = ReadFile(raw);
  ASSERT_EQ(bytes.size(), static_cast<std::size_t>(kWidth) * kHeight * 3);
  const Image frame(bytes.begin(), bytes.end());

  // the same view: far from the robot and the text (right edge, sky and far floor) frame and
  // background agree
  EXPECT_LT(MeanDifference(frame, probe.background, kWidth - 30, 0, kWidth - 1, kHeight / 4),
            6.0);
  // the robot: inside its projected box the frame differs from the background
  const Box& box = probe.robot_box;
  ASSERT_LT(box.x0, box.x1);
  ASSERT_LT(box.y0, box.y1);
  EXPECT_GT(box.x0, 0);
  EXPECT_LT(box.x1, kWidth - 1);
  EXPECT_GT(box.y0, 0);
  EXPECT_LT(box.y1, kHeight - 1);
  EXPECT_GT(MeanDifference(frame, probe.background, box.x0, box.y0, box.x1, box.y1), 20.0);

  // the overlays: the MPC arrows' green is in the frame and not in the plain view; the text
  // panel (top left) changes the picture there
  ASSERT_TRUE(probe.green_arrow);
  EXPECT_GT(GreenPixels(frame), 30);
  EXPECT_LT(GreenPixels(probe.plain), 5);
  EXPECT_GT(MeanDifference(frame, probe.plain, 0, 0, kWidth / 4, kHeight / 8), 20.0);
}

TEST(RunVideoTest, FailingFfmpegEndsOnlyTheVideo) {
  ASSERT_NO_FATAL_FAILURE(RequireDisplayAndFfmpeg());
  // an "ffmpeg" that reads about 3 frames and exits with an error
  const fs::path dir = FreshDir("fail");
  const fs::path fake = dir / "bin" / "ffmpeg";
  fs::create_directories(fake.parent_path());
  std::ofstream(fake) << "#!/bin/sh\nhead -c 2000000 > /dev/null\nexit 3\n";
  fs::permissions(fake, fs::perms::owner_all);
  const std::string path = std::getenv("PATH") != nullptr ? std::getenv("PATH") : "";
  setenv("PATH", (fake.parent_path().string() + ":" + path).c_str(), 1);
  scenario::RunOptions options;
  options.out_dir = (dir / "run").string();
  options.plots = false;
  options.make_observer = MakeRunVideoFactory((dir / "walk.mp4").string(), SmallVideo());
  const scenario::RunResult result = scenario::RunScenario(Walk(1.0), options);
  setenv("PATH", path.c_str(), 1);

  EXPECT_FALSE(result.error) << result.error_message;
  EXPECT_NE(result.observer_error.find("ffmpeg"), std::string::npos) << result.observer_error;
  EXPECT_EQ(result.exit_code(), 1);
  // the whole second was simulated and logged, metrics written with the video's error
  EXPECT_NEAR(result.metrics.duration, 1.0, 1e-6);
  const std::string log = ReadFile(result.log_path);
  EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 1 + 100);  // header + a row per 10 ms
  const std::string metrics = ReadFile(result.metrics_path);
  EXPECT_NE(metrics.find("\"observer_error\""), std::string::npos);
}

TEST(RunVideoTest, NoDisplayBadFpsAndFileNames) {
  const char* display = std::getenv("DISPLAY");
  const std::string saved = display != nullptr ? display : "";
  unsetenv("DISPLAY");
  try {
    CheckVideoAvailable();
    ADD_FAILURE() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("xvfb-run"), std::string::npos) << e.what();
  }
  if (display != nullptr) setenv("DISPLAY", saved.c_str(), 1);
  EXPECT_NO_THROW(CheckVideoFps(30, "--video-fps"));
  EXPECT_NO_THROW(CheckVideoFps(60, "--video-fps"));
  EXPECT_THROW(CheckVideoFps(25, "--video-fps"), ConfigError);
  RunVideoOptions size;
  ParseVideoSize("1920x1080", "--video-size", &size);
  EXPECT_EQ(size.width, 1920);
  EXPECT_EQ(size.height, 1080);
  for (const char* bad : {"1280", "1281x720", "1280x720x3", "x720", "1280*720", "8x8"}) {
    EXPECT_THROW(ParseVideoSize(bad, "--video-size", &size), ConfigError) << bad;
  }
  // a single run writes the file asked for; a trial of a set beside it, named by the trial
  EXPECT_EQ(RunVideoPath("v/demo.mp4", "out/demo"), "v/demo.mp4");
  EXPECT_EQ(RunVideoPath("v/slats.mp4", "out/slats/trial_3"), "v/slats_trial_3.mp4");
  EXPECT_EQ(SuiteVideoPath("videos", "walk", "out/suite/walk"), "videos/walk.mp4");
  EXPECT_EQ(SuiteVideoPath("videos", "random_slats", "out/suite/random_slats/trial_0"),
            "videos/random_slats_trial_0.mp4");
}

}  // namespace
}  // namespace hector::viewer

#include "hector/viewer/video_recorder.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "hector/common/error.h"
#include "hector/sim/mujoco_util.h"

namespace hector::viewer {
namespace {

namespace fs = std::filesystem;

// a box "trunk" dropping onto a checker floor, lit, with a capsule "leg" for shape
static constexpr char kXml[] = R"(
<mujoco model="video_test">
  <option timestep="0.002"/>
  <visual><global offwidth="320" offheight="240"/></visual>
  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.2 0.3 0.4" rgb2="0.1 0.2 0.3"
             width="256" height="256"/>
    <material name="grid" texture="grid" texrepeat="4 4" texuniform="true"/>
  </asset>
  <worldbody>
    <light pos="0 0 3" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="5 5 0.1" material="grid"/>
    <body name="trunk" pos="0 0 0.8" euler="10 20 0">
      <freejoint/>
      <geom type="box" size="0.12 0.08 0.1" rgba="0.9 0.5 0.1 1"/>
      <geom type="capsule" fromto="0 0 -0.1 0 0 -0.4" size="0.03" rgba="0.2 0.6 0.9 1"/>
    </body>
  </worldbody>
</mujoco>
)";

bool OnPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return false;
  std::stringstream dirs(path);
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (!dir.empty() && access((fs::path(dir) / program).c_str(), X_OK) == 0) return true;
  }
  return false;
}

// Tests that render need an X display and ffmpeg/ffprobe (setup.sh installs xvfb and ffmpeg).
// ctest runs this binary under tools/with_xvfb.sh (xvfb-run -a); without them the test fails.
void RequireDisplayAndFfmpeg() {
  const char* display = std::getenv("DISPLAY");
  ASSERT_TRUE(display != nullptr && display[0] != '\0')
      << "no X display: run the test under tools/with_xvfb.sh (ctest does)";
  ASSERT_TRUE(OnPath("ffmpeg")) << "ffmpeg is not on PATH (setup.sh installs it)";
  ASSERT_TRUE(OnPath("ffprobe")) << "ffprobe is not on PATH (Debian's ffmpeg package has it)";
}

fs::path FreshDir(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("hector_video_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// stdout of a shell command
std::string Capture(const std::string& command) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return out;
  char buffer[256];
  while (std::fgets(buffer, sizeof(buffer), pipe) != nullptr) out += buffer;
  pclose(pipe);
  return out;
}

bool IsPng(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[8] = {};
  in.read(magic, 8);
  return in && std::string(magic + 1, 3) == "PNG";
}

TEST(VideoRecorderTest, OddSizeAndBadFpsAreConfigErrors) {
  sim::InstallMujocoErrorHandlers();
  sim::ModelPtr model = sim::LoadModelString(kXml, "video_test");
  EXPECT_THROW(VideoRecorder(model.get(), 321, 240, 30.0, "/tmp/x.mp4"), ConfigError);
  EXPECT_THROW(VideoRecorder(model.get(), 320, 240, 0.0, "/tmp/x.mp4"), ConfigError);
}

TEST(VideoRecorderTest, NoDisplayIsAClearError) {
  sim::ModelPtr model = sim::LoadModelString(kXml, "video_test");
  const char* display = std::getenv("DISPLAY");
  const std::string saved = display != nullptr ? display : "";
  unsetenv("DISPLAY");
  try {
    OffscreenRenderer renderer(model.get(), 320, 240);
    ADD_FAILURE() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("xvfb-run"), std::string::npos) << e.what();
  }
  if (display != nullptr) setenv("DISPLAY", saved.c_str(), 1);
}

TEST(VideoRecorderTest, MissingFfmpegIsAClearError) {
  try {
    FfmpegPipe pipe(320, 240, 30.0, {"/tmp/x.mp4"}, "/nonexistent/hector-ffmpeg");
    ADD_FAILURE() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("ffmpeg"), std::string::npos) << e.what();
  }
}

TEST(VideoRecorderTest, RecordsThirtyFramesToMp4) {
  ASSERT_NO_FATAL_FAILURE(RequireDisplayAndFfmpeg());
  sim::ModelPtr model = sim::LoadModelString(kXml, "video_test");
  sim::DataPtr data(mj_makeData(model.get()));
  const fs::path dir = FreshDir("mp4");
  const fs::path mp4 = dir / "out.mp4";
  mj_forward(model.get(), data.get());  // the runner renders after mj_forward/mj_step too
  {
    VideoRecorder video(model.get(), 320, 240, 30.0, mp4.string());
    // 1 s of simulated time at 30 frames per second: frames at t = 0, 1/30, ..., 29/30
    while (data->time < 1.0 - 1e-9) {
      if (video.FrameDue(data->time)) {
        ASSERT_TRUE(video.AddFrame(data.get())) << video.error();
      }
      mj_step(model.get(), data.get());
    }
    EXPECT_EQ(video.frame_count(), 30);

    // the rendered image has content: floor checker, box, sky
    const std::vector<std::uint8_t>& rgb = video.renderer()->Render(data.get());
    std::set<int> colours;
    for (size_t i = 0; i + 2 < rgb.size(); i += 3 * 7) {
      colours.insert((rgb[i] >> 4) << 8 | (rgb[i + 1] >> 4) << 4 | (rgb[i + 2] >> 4));
    }
    EXPECT_GT(colours.size(), 10u);
    EXPECT_TRUE(video.Close()) << video.error();
  }
  ASSERT_TRUE(fs::exists(mp4));
  EXPECT_GT(fs::file_size(mp4), 1000u);
  const std::string frames =
      Capture("ffprobe -v error -select_streams v:0 -count_frames -show_entries "
              "stream=nb_read_frames,width,height -of csv=p=0 '" + mp4.string() + "'");
  EXPECT_EQ(frames, "320,240,30\n");
  // one frame as PNG, to look at
  const fs::path png = dir / "frame.png";
  ASSERT_EQ(std::system(("ffmpeg -y -v error -i '" + mp4.string() + "' -frames:v 1 '" +
                         png.string() + "'").c_str()),
            0);
  EXPECT_TRUE(IsPng(png));
  // a black frame compresses to a few hundred bytes; the first frame shows floor and box
  EXPECT_GT(fs::file_size(png), 5000u);
}

TEST(VideoRecorderTest, SnapshotPngLargerThanModelOffscreenBuffer) {
  ASSERT_NO_FATAL_FAILURE(RequireDisplayAndFfmpeg());
  sim::ModelPtr model = sim::LoadModelString(kXml, "video_test");
  sim::DataPtr data(mj_makeData(model.get()));
  mj_forward(model.get(), data.get());
  const fs::path png = FreshDir("png") / "snapshot.png";
  // 640x480 exceeds the model's 320x240 offwidth/offheight: the renderer raises it
  WriteSnapshotPng(model.get(), data.get(), 640, 480, png.string());
  ASSERT_TRUE(IsPng(png));
  EXPECT_EQ(Capture("ffprobe -v error -show_entries stream=width,height -of csv=p=0 '" +
                    png.string() + "'"),
            "640,480\n");
}

}  // namespace
}  // namespace hector::viewer

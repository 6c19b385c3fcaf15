// `hector_render_frame MODEL.xml OUT.png [--key stand]`: renders an MJCF model at a keyframe
// to a PNG file, to check a model by eye without a screen. Needs an X display: run it under
// `xvfb-run -a`. Exit codes: 0 written, 2 bad input or no display / ffmpeg.
#include <CLI/CLI.hpp>
#include <mujoco/mujoco.h>

#include <cstdio>
#include <exception>
#include <string>

#include "hector/common/error.h"
#include "hector/sim/mujoco_util.h"
#include "hector/viewer/video_recorder.h"

int main(int argc, char** argv) {
  CLI::App app{"Render an MJCF model at a keyframe to a PNG snapshot (run under xvfb-run -a)"};
  std::string model_path;
  std::string png_path;
  std::string key = "stand";
  int width = 1280;
  int height = 720;
  hector::viewer::RenderOptions options;
  app.add_option("model", model_path, "MJCF file, e.g. models/hector_humanoid.xml")->required();
  app.add_option("output", png_path, "PNG file to write")->required();
  app.add_option("--key", key, "keyframe name; empty: the model's qpos0")->capture_default_str();
  app.add_option("--width", width, "pixels")->capture_default_str();
  app.add_option("--height", height, "pixels")->capture_default_str();
  app.add_option("--azimuth", options.azimuth, "camera azimuth about W z, deg")->capture_default_str();
  app.add_option("--elevation", options.elevation, "camera elevation, deg (negative looks down)")
      ->capture_default_str();
  app.add_option("--distance", options.distance, "camera distance, m")->capture_default_str();
  app.add_option("--track", options.track_body, "body the camera follows")->capture_default_str();
  app.add_flag("--contact-forces", options.show_contact_forces, "draw contact force arrows");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    hector::sim::ModelPtr model = hector::sim::LoadModelFile(model_path);
    hector::sim::DataPtr data(mj_makeData(model.get()));
    if (!key.empty()) {
      const int id = mj_name2id(model.get(), mjOBJ_KEY, key.c_str());
      if (id < 0) throw hector::ConfigError(model_path, 0, "--key", "no keyframe named '" + key + "'");
      mj_resetDataKeyframe(model.get(), data.get(), id);
    }
    mj_forward(model.get(), data.get());
    hector::viewer::WriteSnapshotPng(model.get(), data.get(), width, height, png_path, options);
    std::printf("wrote %s (%dx%d, key '%s')\n", png_path.c_str(), width, height, key.c_str());
    return 0;
  } catch (const hector::ConfigError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
}

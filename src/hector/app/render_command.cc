#include "hector/app/render_command.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "hector/common/error.h"
#include "hector/scenario/closed_loop.h"
#include "hector/scenario/runner.h"
#include "hector/sim/terrain.h"
#include "hector/viewer/video_recorder.h"

namespace hector::app {
namespace {

constexpr double kFieldStartX = -0.5;   // m, left edge of the view: behind the start
constexpr double kNoFieldEndX = 1.0;    // m, right edge on flat ground and on the seesaw
constexpr double kLookatHeight = 0.25;  // m
constexpr double kViewMargin = 0.4;     // m, free space left and right of the covered span
constexpr double kPerspectiveMargin = 1.3;

struct RenderArgs {
  std::string scenario;
  std::vector<std::string> overrides;
  std::string config_dir;
  std::string out_file;
  double time = 0.0;
  int width = 800;
  int height = 450;
  double azimuth = 70.0;
  double elevation = -25.0;
  std::optional<double> distance;
};

// free camera over the terrain field: looks at the middle of x in [kFieldStartX, field end]
// from `azimuth`, far enough for the span to fill the image width
viewer::RenderOptions FieldCamera(const sim::TerrainConfig& terrain, const mjModel* model,
                                  const RenderArgs& args) {
  const double x1 = sim::TerrainFieldEndX(terrain).value_or(kNoFieldEndX);
  const double x0 = std::min(kFieldStartX, x1 - 1.0);
  viewer::RenderOptions options;
  options.lookat_W = std::array<double, 3>{0.5 * (x0 + x1), 0.0, kLookatHeight};
  options.azimuth = args.azimuth;
  options.elevation = args.elevation;
  // the span seen across the view (foreshortened by the azimuth) and the horizontal field of
  // view from MuJoCo's vertical one and the image aspect
  const double az = args.azimuth * std::numbers::pi / 180.0;
  const double half_span = 0.5 * (x1 - x0) * std::abs(std::sin(az)) + kViewMargin;
  const double tan_half_fovy = std::tan(0.5 * model->vis.global.fovy * std::numbers::pi / 180.0);
  const double tan_half_fovx = tan_half_fovy * args.width / args.height;
  // the near end of a slanted view is magnified: kPerspectiveMargin more distance keeps it in
  options.distance = args.distance.value_or(kPerspectiveMargin * half_span / tan_half_fovx);
  return options;
}

void Render(const RenderArgs& args) {
  if (args.time < 0.0) throw ConfigError("", 0, "--time", "must be >= 0 s");
  if (args.width <= 0 || args.height <= 0) {
    throw ConfigError("", 0, "--width/--height", "must be positive");
  }
  scenario::LoadOptions load;
  load.overrides = args.overrides;
  load.config_dir = args.config_dir;
  scenario::RunConfig config = scenario::LoadRunConfig(args.scenario, load);
  config.scenario.duration_s = std::max(config.scenario.duration_s, args.time + 1.0);
  scenario::ClosedLoopOptions loop_options;
  loop_options.record = false;
  scenario::ClosedLoop loop(config, loop_options);
  // step the closed loop to --time (the controller walks the scenario's command script)
  const char* stopped = "";
  while (loop.time() + 0.5 * loop.dt() < args.time) {
    if (!loop.Step().ok) {
      stopped = loop.stop_reason();
      break;
    }
  }
  const sim::MujocoPlant& plant = loop.plant();
  const std::string out =
      args.out_file.empty() ? "out/" + config.scenario.name + ".png" : args.out_file;
  viewer::WriteSnapshotPng(plant.model(), plant.data(), args.width, args.height, out,
                           FieldCamera(config.scenario.terrain, plant.model(), args));
  std::printf("wrote %s (%dx%d, scenario %s, terrain %s, t = %.3f s%s%s)\n", out.c_str(),
              args.width, args.height, config.scenario.name.c_str(),
              std::string(EnumToName(config.scenario.terrain.type)).c_str(), plant.time(),
              stopped[0] != '\0' ? ", stopped: " : "", stopped);
}

}  // namespace

void AddRenderCommand(CLI::App* app) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* cmd = app->add_subcommand(
      "render", "Render a scenario's scene (robot and terrain) to a PNG, headless (xvfb-run -a)");
  cmd->add_option("scenario", args->scenario, "Scenario YAML file")->required();
  cmd->add_option("--set", args->overrides,
                  "Override any key, e.g. --set terrain.type=random_slats (repeatable)");
  cmd->add_option("--config-dir", args->config_dir,
                  "Folder with the default config YAML files (default: the repo's config/)");
  cmd->add_option("--out", args->out_file, "PNG file (default out/<scenario name>.png)");
  cmd->add_option("--time", args->time,
                  "Simulated time [s] to step the scenario to before the frame")
      ->capture_default_str();
  cmd->add_option("--width", args->width, "Pixels")->capture_default_str();
  cmd->add_option("--height", args->height, "Pixels")->capture_default_str();
  cmd->add_option("--azimuth", args->azimuth, "Camera azimuth about W z [deg]")
      ->capture_default_str();
  cmd->add_option("--elevation", args->elevation, "Camera elevation [deg] (negative looks down)")
      ->capture_default_str();
  cmd->add_option("--distance", args->distance,
                  "Camera distance [m] (default: the terrain field fills the width)");
  cmd->callback([args] { Render(*args); });
}

}  // namespace hector::app

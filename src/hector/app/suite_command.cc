#include "hector/app/suite_command.h"

#include <memory>

#include "hector/app/exit_code.h"
#include "hector/common/error.h"
#include "hector/scenario/suite.h"
#ifdef HECTOR_WITH_VIEWER
#include "hector/viewer/run_video.h"
#endif

namespace hector::app {

void AddSuiteCommand(CLI::App* app) {
  auto options = std::make_shared<scenario::SuiteOptions>();
  auto no_plots = std::make_shared<bool>(false);
  auto video_dir = std::make_shared<std::string>();
  auto video_fps = std::make_shared<double>(30.0);
  auto video_size = std::make_shared<std::string>("1280x720");
  CLI::App* cmd = app->add_subcommand(
      "suite", "Run every scenario under scenarios/ (fixtures/ excluded) and print a table; "
               "exit 0 only when all pass");
  cmd->add_option("--dir", options->scenario_dir, "Scenario folder (default: scenarios/)");
  cmd->add_option("--out", options->out_dir, "Output folder (default out/suite)");
  cmd->add_option("--set", options->overrides, "Override a key in every scenario (repeatable)");
  cmd->add_option("--only", options->only, "Run only the scenario with this name (repeatable)");
  cmd->add_flag("--no-plots", *no_plots, "Do not write PNG plots");
  cmd->add_option("--video", *video_dir,
                  "Record every run to DIR/<scenario>[_trial_<value>].mp4 (headless: run under "
                  "xvfb-run -a), with the overlays");
  cmd->add_option("--video-fps", *video_fps, "Video frames per simulated second: 30 or 60")
      ->capture_default_str();
  cmd->add_option("--video-size", *video_size, "Video WIDTHxHEIGHT in pixels")
      ->capture_default_str();
  cmd->callback([options, no_plots, video_dir, video_fps, video_size] {
    options->plots = !*no_plots;
    if (!video_dir->empty()) {
#ifdef HECTOR_WITH_VIEWER
      // checked before the first scenario runs: display, ffmpeg, fps
      viewer::CheckVideoFps(*video_fps, "--video-fps");
      viewer::CheckVideoAvailable();
      viewer::RunVideoOptions video;
      video.fps = *video_fps;
      viewer::ParseVideoSize(*video_size, "--video-size", &video);
      options->make_observer = viewer::MakeSuiteVideoFactory(*video_dir, video);
#else
      throw ConfigError("", 0, "--video", "this hector was built without the viewer "
                        "(-DHECTOR_BUILD_VIEWER=OFF)");
#endif
    }
    const std::vector<scenario::SuiteEntry> entries = scenario::RunSuite(*options);
    bool all = !entries.empty();
    for (const scenario::SuiteEntry& e : entries) {
      // a video that failed fails the command too (the table keeps the scenario's verdict)
      bool videos_ok = e.result.observer_error.empty();
      if (e.trials) {
        for (const scenario::TrialResult& t : e.trials->trials) {
          videos_ok = videos_ok && t.result.observer_error.empty();
        }
      }
      all = all && e.passed && videos_ok;
    }
    SetExitCode(all ? 0 : 1);
  });
}

}  // namespace hector::app

#include "hector/app/run_command.h"

#include <cstdio>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "hector/app/exit_code.h"
#include "hector/common/error.h"
#include "hector/app/telemetry_sink.h"
#include "hector/hw/udp_link.h"
#include "hector/scenario/runner.h"
#include "hector/scenario/trials.h"
#ifdef HECTOR_WITH_VIEWER
#include "hector/viewer/run_video.h"
#endif

namespace hector::app {
namespace {

struct RunArgs {
  std::string scenario;
  std::vector<std::string> overrides;
  std::string out_dir;
  std::string config_dir;
  std::string dump_qp_dir;
  bool quiet = false;
  bool no_plots = false;
  std::string telemetry;  // --telemetry udp://HOST:PORT; empty: none
  int telemetry_decimation = 1;
  std::string video;      // --video FILE.mp4; empty: none
  double video_fps = 30;  // --video-fps
  std::string video_size = "1280x720";  // --video-size
  std::vector<double> plot_window;  // s, [T0, T1] of forces.png; empty: the scenario's
};

// the verdict line "scenario NAME[ trial KEY=VALUE]: PASS" and, unless quiet, the details
void PrintRun(const scenario::RunConfig& config, const scenario::RunResult& r,
              const std::string& label, bool quiet) {
  const char* outcome = r.passed ? "PASS"
                        : r.error ? "ERROR"
                        : r.interrupted ? "INTERRUPTED"
                                        : "FAIL";
  std::printf("scenario %s%s: %s%s\n", config.scenario.name.c_str(), label.c_str(), outcome,
              r.stopped ? " (ended early)" : "");
  if (r.error) std::printf("  error: %s\n", r.error_message.c_str());
  if (!r.observer_error.empty()) std::printf("  error: %s\n", r.observer_error.c_str());
  if (quiet) return;
  for (const scenario::CriterionResult& c : r.verdict.criteria) {
    std::printf("  %-22s %12.6g  (limit %.6g)  %s\n", c.name.c_str(), c.value, c.threshold,
                c.passed ? "ok" : "FAILED");
  }
  std::printf("  simulated %.2f s in %.2f s wall (%.1fx real time)\n", r.metrics.duration,
              r.wall_time_s, r.realtime_factor);
  if (r.mpc.updates > 0) {
    std::printf("  mpc:     %s h %d, %lld updates, %lld failed, median %.0f us, p99 %.0f us, "
                "max %.0f us\n",
                std::string(EnumToName(config.mpc.solver)).c_str(), config.mpc.horizon,
                static_cast<long long>(r.mpc.updates), static_cast<long long>(r.mpc.failures),
                r.mpc.median_us, r.mpc.p99_us, r.mpc.max_us);
  }
  std::printf("  log:     %s\n  metrics: %s\n", r.log_path.c_str(), r.metrics_path.c_str());
  for (const std::string& p : r.plots) std::printf("  plot:    %s\n", p.c_str());
  std::fflush(stdout);
}

// a trial set (trials.h): one verdict line per trial as it ends, then the summary
void RunTrialSet(const scenario::RunConfig& config, const scenario::RunOptions& options,
                 const RunArgs& args) {
  const std::string& key = config.scenario.trials.key;
  const scenario::TrialSetResult set = scenario::RunTrials(
      config, options, args.scenario, [&](const scenario::TrialResult& t) {
        const std::string label = " trial " + key + "=" + t.value;
        if (!t.setup_error.empty()) {
          std::printf("scenario %s%s: ERROR\n  error: %s\n", config.scenario.name.c_str(),
                      label.c_str(), t.setup_error.c_str());
          std::fflush(stdout);
          return;
        }
        PrintRun(config, t.result, label, args.quiet);
      });
  std::printf("scenario %s: %s (%s)\n", config.scenario.name.c_str(),
              set.passed ? "PASS" : set.interrupted ? "INTERRUPTED" : "FAIL",
              scenario::TrialSummary(set).c_str());
  if (!args.quiet) std::printf("  metrics: %s\n", set.metrics_path.c_str());
  SetExitCode(set.exit_code());
}

// RunOptions::make_observer of --video (checked up front: display, ffmpeg, fps)
void AddVideo(const RunArgs& args, scenario::RunOptions* options) {
  if (args.video.empty()) return;
#ifdef HECTOR_WITH_VIEWER
  viewer::CheckVideoFps(args.video_fps, "--video-fps");
  viewer::CheckVideoAvailable();
  viewer::RunVideoOptions video;
  video.fps = args.video_fps;
  viewer::ParseVideoSize(args.video_size, "--video-size", &video);
  options->make_observer = viewer::MakeRunVideoFactory(args.video, video);
#else
  (void)options;
  throw ConfigError("", 0, "--video", "this hector was built without the viewer "
                    "(-DHECTOR_BUILD_VIEWER=OFF)");
#endif
}

void Run(const RunArgs& args) {
  scenario::RunOptions options;
  std::unique_ptr<app::TelemetrySink> telemetry;
  if (!args.telemetry.empty()) {
    const hw::UdpAddress address = hw::ParseUdpAddress(args.telemetry, "--telemetry");
    hw::TelemetryConfig tc;
    tc.enabled = true;
    tc.host = address.host;
    tc.port = address.port;
    if (args.telemetry_decimation < 1) {
      throw ConfigError("", 0, "--telemetry-decimation", "must be at least 1");
    }
    tc.decimation = args.telemetry_decimation;
    telemetry = std::make_unique<app::TelemetrySink>(tc);
    options.row_sink = telemetry.get();
  }
  AddVideo(args, &options);
  scenario::LoadOptions load;
  load.overrides = args.overrides;
  // --plot-window is the scenario key plot_window (recorded in config.yaml)
  if (!args.plot_window.empty()) {
    char value[96];
    std::snprintf(value, sizeof(value), "plot_window=[%.17g, %.17g]", args.plot_window[0],
                  args.plot_window[1]);
    load.overrides.push_back(value);
  }
  load.config_dir = args.config_dir;
  const scenario::RunConfig config = scenario::LoadRunConfig(args.scenario, load);
  options.out_dir = args.out_dir;
  options.dump_qp_dir = args.dump_qp_dir;
  options.plots = !args.no_plots;
  if (scenario::HasTrials(config.scenario)) {
    RunTrialSet(config, options, args);
    return;
  }
  const scenario::RunResult r = scenario::RunScenario(config, options);
  PrintRunResult(config, r, args.quiet);
}

}  // namespace

void PrintRunResult(const scenario::RunConfig& config, const scenario::RunResult& r,
                    bool quiet) {
  PrintRun(config, r, "", quiet);
  SetExitCode(r.exit_code());
}

void AddRunCommand(CLI::App* app) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* cmd = app->add_subcommand(
      "run", "Run one scenario headless; writes log.csv, metrics.json and config.yaml (a "
             "scenario with a trials: block runs once per value into OUT/trial_<value>/)");
  cmd->add_option("scenario", args->scenario, "Scenario YAML file")->required();
  cmd->add_option("--set", args->overrides,
                  "Override any key, e.g. --set duration_s=5 --set sim.seed=3 (repeatable)");
  cmd->add_option("--out", args->out_dir, "Output folder (default out/<scenario name>)");
  cmd->add_option("--config-dir", args->config_dir,
                  "Folder with the default config YAML files (default: the repo's config/)");
  cmd->add_option("--dump-qp", args->dump_qp_dir,
                  "Write every QP the MPC builds to DIR/qp_<tick>.txt (SPEC section 6 format)");
  cmd->add_flag("--no-plots", args->no_plots, "Do not write PNG plots");
  cmd->add_option("--telemetry", args->telemetry,
                  "Stream every log row as JSON over UDP to udp://HOST:PORT (PlotJuggler's UDP "
                  "server, default port 9870; format in docs/hw_protocol.md)");
  cmd->add_option("--telemetry-decimation", args->telemetry_decimation,
                  "Send every n-th log row (log rows are every scenario.log_decimation ticks)")
      ->capture_default_str();
  cmd->add_option("--video", args->video,
                  "Record the run to this MP4 file (headless: run under xvfb-run -a), with the "
                  "overlays; a trial set writes FILE_trial_<value>.mp4");
  cmd->add_option("--video-fps", args->video_fps,
                  "Video frames per simulated second: 30 or 60")->capture_default_str();
  cmd->add_option("--video-size", args->video_size, "Video WIDTHxHEIGHT in pixels")
      ->capture_default_str();
  cmd->add_option("--plot-window", args->plot_window,
                  "Time window T0 T1 [s] of the force and moment figure forces.png (the "
                  "scenario key plot_window; default 3 s at the first push or payload pick, "
                  "else mid-run)")
      ->expected(2);
  cmd->add_flag("--quiet", args->quiet,
                "Print only the verdict line (and the error, if any), not the criteria, "
                "timings and file names");
  cmd->callback([args] { Run(*args); });
}

}  // namespace hector::app

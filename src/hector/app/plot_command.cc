#include "hector/app/plot_command.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "hector/app/exit_code.h"
#include "hector/common/error.h"
#include "hector/scenario/closed_loop.h"
#include "hector/scenario/log_reader.h"
#include "hector/scenario/plots.h"
#include "hector/scenario/runner.h"
#include "hector/sim/model_loader.h"
#include "hector/sim/mujoco_util.h"

namespace hector::app {
namespace {

namespace fs = std::filesystem;

struct PlotArgs {
  std::string run_dir;
  std::vector<double> window;  // s, [T0, T1]; empty: the run's plot_window or automatic
};

// "; it holds trial_<value>/ folders: plot one of them" when run_dir is a trial set's folder
std::string TrialSetHint(const fs::path& run_dir) {
  std::error_code ec;
  for (const fs::directory_entry& entry : fs::directory_iterator(run_dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_directory() && name.rfind("trial_", 0) == 0) {
      return "; it is a trial set's folder: plot one trial, e.g. " +
             (run_dir / name).string();
    }
  }
  return "";
}

// the plot options of the run in run_dir: its scenario (name, plot_window, payloads) and its
// robot's peak torques, from config.yaml; the folder's name as the title without one
scenario::PlotOptions RunPlotOptions(const fs::path& run_dir) {
  const fs::path config_path = run_dir / "config.yaml";
  if (!fs::exists(config_path)) {
    std::fprintf(stderr,
                 "warning: %s missing: no payload marks, no torque limit lines, the scenario's "
                 "plot_window unknown\n",
                 config_path.string().c_str());
    return {};
  }
  const scenario::RunConfig config = scenario::LoadRunConfig(config_path.string(), {});
  const model::RobotModel robot =
      sim::LoadRobotModel(sim::ModelPath(scenario::RobotModelFile(config.scenario)));
  return scenario::PlotOptionsFor(robot, config.scenario);
}

void Plot(const PlotArgs& args) {
  const fs::path run_dir(args.run_dir);
  if (!fs::is_directory(run_dir)) {
    throw ConfigError(args.run_dir, 0, "RUN_DIR",
                      "not a folder (give the --out folder of a finished `hector run`)");
  }
  const fs::path log_path = run_dir / "log.csv";
  if (!fs::exists(log_path)) {
    throw ConfigError(log_path.string(), 0, "RUN_DIR",
                      "no log.csv in the folder" + TrialSetHint(run_dir));
  }
  std::string read_error;
  const std::vector<std::string> columns =
      scenario::ReadCsvColumnsWithData(log_path.string(), &read_error);
  if (columns.empty() || std::find(columns.begin(), columns.end(), "t_s") == columns.end()) {
    throw ConfigError(log_path.string(), 0, "RUN_DIR",
                      read_error.empty() ? "no t_s column with data: not a run's log"
                                         : read_error);
  }
  scenario::PlotOptions options = RunPlotOptions(run_dir);
  if (!args.window.empty()) {
    if (!(args.window[0] < args.window[1])) {
      throw ConfigError("hector plot", 0, "--window",
                        "needs T0 < T1 [s], got " + std::to_string(args.window[0]) + " " +
                            std::to_string(args.window[1]));
    }
    options.detail_window = scenario::TimeWindow{args.window[0], args.window[1]};
  }
  std::string error;
  const std::vector<std::string> written = scenario::WritePlots(run_dir.string(), options, &error);
  for (const std::string& p : written) std::printf("plot: %s\n", p.c_str());
  std::fflush(stdout);
  if (!error.empty()) {
    std::fprintf(stderr, "error: plots: %s\n", error.c_str());
    SetExitCode(1);
    return;
  }
  SetExitCode(0);
}

}  // namespace

void AddPlotCommand(CLI::App* app) {
  auto args = std::make_shared<PlotArgs>();
  CLI::App* cmd = app->add_subcommand(
      "plot", "Redraw a finished run's PNG figures from RUN_DIR/log.csv (and its config.yaml: "
              "payload marks, plot_window, peak torques); writes RUN_DIR/plots.gp");
  cmd->add_option("run_dir", args->run_dir, "Output folder of a run (hector run --out DIR)")
      ->required();
  cmd->add_option("--window", args->window,
                  "Time window T0 T1 [s] of the force and moment figure forces.png (default: "
                  "the run's plot_window, else 3 s at the first push or payload pick, else "
                  "mid-run)")
      ->expected(2);
  cmd->callback([args] { Plot(*args); });
}

}  // namespace hector::app

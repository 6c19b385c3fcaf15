#include "hector/app/sweep_command.h"

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "hector/app/exit_code.h"
#include "hector/app/run_command.h"
#include "hector/common/error.h"
#include "hector/scenario/runner.h"
#include "hector/sweep/capacity.h"
#include "hector/sweep/sweep_config.h"
#include "hector/sweep/sweep_runner.h"
#include "hector/sweep/worker_pool.h"

namespace hector::app {
namespace {

struct SweepArgs {
  std::vector<std::string> inputs;  // SWEEP.yaml, or "merge" DIR...
  std::string out_dir;
  int jobs = 0;                     // 0: nproc
  std::string shard;                // I/N
  int trial = -1;                   // --trial K
  std::string capacity;             // --capacity CAP.yaml
  int min_passed = -1;              // --min-passed K
  bool keep_runs = false;
  bool quiet = false;
  std::vector<std::string> ablations;  // --ablate KEY=VALUE: controller changes of every run
  std::vector<std::string> labels;     // --label: curve names of `sweep overlay`
};

int Jobs(const SweepArgs& args) {
  if (args.jobs < 0) throw ConfigError("", 0, "--jobs", "must be >= 1");
  return args.jobs == 0 ? sweep::ProcessorCount() : args.jobs;
}

void RequireOut(const SweepArgs& args) {
  if (args.out_dir.empty()) throw ConfigError("", 0, "--out", "give the output folder");
}

void Finish(const sweep::SweepSummary& summary, const SweepArgs& args) {
  std::printf("%s", sweep::SummaryText(summary).c_str());
  std::printf("  results: %s/trials.jsonl, %s/summary.json\n", args.out_dir.c_str(),
              args.out_dir.c_str());
  int code = summary.missing.empty() ? 0 : 1;
  if (args.min_passed >= 0 && summary.overall.passed < args.min_passed) {
    std::printf("  FAILED: %d passed, --min-passed %d\n", summary.overall.passed,
                args.min_passed);
    code = 1;
  }
  std::fflush(stdout);
  SetExitCode(code);
}

void RunOneTrial(const sweep::SweepConfig& config, const SweepArgs& args) {
  if (args.trial >= config.trials) {
    throw ConfigError(config.file, 0, "--trial",
                      "the sweep has trials 0 to " + std::to_string(config.trials - 1));
  }
  const sweep::TrialDraw draw = sweep::DrawTrial(config, args.trial);
  std::printf("sweep %s trial %d:", config.name.c_str(), args.trial);
  for (const sweep::DrawnValue& v : draw.values) {
    std::printf(" %s=%s", v.name.c_str(), v.text.c_str());
  }
  std::printf("\n  hector run %s", config.base.c_str());
  for (const std::string& o : draw.overrides) std::printf(" --set '%s'", o.c_str());
  std::printf("\n");
  scenario::LoadOptions load;
  load.overrides = draw.overrides;
  const scenario::RunConfig run = scenario::LoadRunConfig(config.base, load);
  scenario::RunOptions options;
  options.out_dir = (std::filesystem::path(args.out_dir) /
                     ("trial_" + std::to_string(args.trial))).string();
  const scenario::RunResult r = scenario::RunScenario(run, options);
  PrintRunResult(run, r, args.quiet);
}

void RunCapacity(const SweepArgs& args) {
  RequireOut(args);
  if (!args.inputs.empty() || !args.shard.empty() || args.trial >= 0) {
    throw ConfigError("", 0, "--capacity", "takes no sweep file, --shard or --trial");
  }
  sweep::CapacityConfig config = sweep::LoadCapacityFile(args.capacity);
  // an ablation (e.g. controller.step_recovery.enabled=false) changes the controller of every
  // probe, on purpose: a capacity file itself never tunes the controller
  for (const std::string& a : args.ablations) {
    if (a.find('=') == std::string::npos) {
      throw ConfigError("", 0, "--ablate", "'" + a + "' is not KEY=VALUE");
    }
    config.set.push_back(a);
    config.ablations.push_back(a);
  }
  sweep::CapacityRunOptions options;
  options.out_dir = args.out_dir;
  options.jobs = Jobs(args);
  options.worker_argv = {sweep::SelfExecutable(), "run"};
  options.on_round = [&](int round, int probes) {
    if (args.quiet) return;
    std::printf("capacity %s: round %d, %d probes\n", config.name.c_str(), round, probes);
    std::fflush(stdout);
  };
  const sweep::CapacityResult result = sweep::RunCapacity(config, options);
  for (const sweep::CapacityCurve& curve : result.curves) {
    std::printf("capacity %s, %s [N s]:", config.name.c_str(), curve.label.c_str());
    for (const sweep::CapacityPoint& p : curve.points) {
      std::printf(" %g:%s%.2f", p.direction_deg, p.censored ? ">=" : "", p.capacity());
    }
    std::printf("\n");
  }
  std::printf("  capacity: %s\n", result.json_path.c_str());
  if (!result.plot_path.empty()) {
    std::printf("  plot:     %s\n", result.plot_path.c_str());
  } else {
    std::printf("  plot failed: %s\n", result.plot_error.c_str());
  }
  std::fflush(stdout);
  SetExitCode(result.plot_path.empty() ? 1 : 0);
}

// `sweep overlay DIR... --out DIR`: the capacity curves of several folders in one polar plot,
// and per direction each curve's capacity with its ratio to the first folder's
void Overlay(const SweepArgs& args) {
  const std::vector<std::string> dirs(args.inputs.begin() + 1, args.inputs.end());
  const sweep::CapacityResult r = sweep::PlotCapacityOverlay(dirs, args.labels, args.out_dir);
  std::printf("direction_deg");
  for (const sweep::CapacityCurve& c : r.curves) std::printf(" | %s", c.label.c_str());
  std::printf("\n");
  const std::vector<sweep::CapacityPoint>& first = r.curves.front().points;
  for (std::size_t i = 0; i < first.size(); ++i) {
    std::printf("%g", first[i].direction_deg);
    for (std::size_t c = 0; c < r.curves.size(); ++c) {
      const sweep::CapacityPoint& p = r.curves[c].points[i];
      std::printf(" | %s%.2f", p.censored ? ">=" : "", p.capacity());
      if (c > 0 && first[i].capacity() > 0.0) {
        std::printf(" (x%.2f)", p.capacity() / first[i].capacity());
      }
    }
    std::printf("\n");
  }
  if (!r.plot_path.empty()) {
    std::printf("  plot: %s\n", r.plot_path.c_str());
  } else {
    std::printf("  plot failed: %s\n", r.plot_error.c_str());
  }
  std::fflush(stdout);
  SetExitCode(r.plot_path.empty() ? 1 : 0);
}

void Run(const SweepArgs& args) {
  if (!args.capacity.empty()) {
    RunCapacity(args);
    return;
  }
  RequireOut(args);
  if (!args.inputs.empty() && args.inputs.front() == "overlay") {
    Overlay(args);
    return;
  }
  if (!args.inputs.empty() && args.inputs.front() == "merge") {
    const std::vector<std::string> dirs(args.inputs.begin() + 1, args.inputs.end());
    Finish(sweep::MergeSweeps(dirs, args.out_dir), args);
    return;
  }
  if (args.inputs.size() != 1) {
    throw ConfigError("", 0, "SWEEP", "give one sweep file (or: merge DIR... --out DIR)");
  }
  const sweep::SweepConfig config = sweep::LoadSweepFile(args.inputs.front());
  if (args.trial >= 0) {
    RunOneTrial(config, args);
    return;
  }
  sweep::SweepRunOptions options;
  options.out_dir = args.out_dir;
  options.jobs = Jobs(args);
  if (!args.shard.empty()) options.shard = sweep::ParseShard(args.shard, "--shard");
  options.worker_argv = {sweep::SelfExecutable(), "run"};
  options.keep_runs = args.keep_runs;
  options.on_trial = [&](const sweep::TrialRecord& r, int done, int total) {
    if (args.quiet) return;
    std::printf("[%d/%d] trial %d: %s%s", done, total, r.trial,
                r.passed ? "PASS" : r.status == sweep::TrialStatus::kOk ? "FAIL"
                                                                         : "ERROR",
                r.status == sweep::TrialStatus::kOk ? "" : " (");
    if (r.status != sweep::TrialStatus::kOk) std::printf("%s)", sweep::TrialStatusName(r.status));
    for (const std::string& f : r.failures) std::printf(" %s", f.c_str());
    std::printf("  %.1f s\n", r.wall_time_s);
    std::fflush(stdout);
  };
  Finish(sweep::RunSweep(config, options), args);
}

}  // namespace

void AddSweepCommand(CLI::App* app) {
  auto args = std::make_shared<SweepArgs>();
  CLI::App* cmd = app->add_subcommand(
      "sweep", "Randomized trials of a base scenario over worker processes: success rates "
               "with 95 % Wilson intervals (docs/sweeps.md); `sweep merge DIR... --out DIR` "
               "combines shards; --capacity finds the largest push per direction; `sweep overlay "
               "DIR... --out DIR` draws several capacity folders in one polar plot");
  cmd->add_option("inputs", args->inputs, "SWEEP.yaml, or: merge DIR..., or: overlay DIR...");
  cmd->add_option("--out", args->out_dir, "Output folder")->required();
  cmd->add_option("--jobs", args->jobs, "Worker processes at a time (default: nproc)");
  cmd->add_option("--shard", args->shard, "Run only the trials K with K % N == I (I/N)");
  cmd->add_option("--trial", args->trial,
                  "Rerun trial K as a normal run (log, plots) into OUT/trial_K");
  cmd->add_option("--capacity", args->capacity,
                  "Capacity file: largest push impulse per direction by bisection, polar plot");
  cmd->add_option("--min-passed", args->min_passed,
                  "Exit 1 when fewer than K trials pass (CI bounds)");
  cmd->add_flag("--keep-runs", args->keep_runs,
                "Keep every trial's folder and log (default: only failed ones, without log)");
  cmd->add_flag("--quiet", args->quiet, "Print only the summary");
  cmd->add_option("--ablate", args->ablations,
                  "With --capacity: KEY=VALUE set in every run, controller keys included (an "
                  "ablation, e.g. controller.step_recovery.enabled=false; in capacity.json)");
  cmd->add_option("--label", args->labels,
                  "With overlay: the curve name of each folder, in order (default: its "
                  "ablations)");
  cmd->callback([args] { Run(*args); });
}

}  // namespace hector::app

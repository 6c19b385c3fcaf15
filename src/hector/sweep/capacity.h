// Push capacity (issue #18 item 3, docs/sweeps.md): per push direction (every
// direction_step_deg, in W from +x towards +y), the largest impulse of a push of fixed duration
// the robot survives, found by bisection on [0, impulse_max] down to `tolerance` (N s). The base
// scenario's pass decides survival (a timed-out or crashed run does not survive). Standing: one
// push start time; walking: one curve per gait phase (GaitTiming::PhaseTime, from the base
// scenario's command script and config/gaits.yaml). The directions run in parallel (--jobs):
// each bisection round runs one probe of every unfinished direction.
//
//   name: capacity_standing
//   base: ../scenarios/push.yaml
//   set: [duration_s=4.5]
//   direction_step_deg: 15
//   duration: 0.1          # s, push length
//   start: 2.0             # s (or phases: [0, 0.25, 0.5, 0.75] and phase_after_s)
//   impulse_max: 20        # N s, upper end of the bracket
//   tolerance: 0.5         # N s, the bracket is narrowed until hi - lo <= tolerance
//   marks: [3, 4]          # N s, circles in the plot (SPEC section 10's pushes)
//
// Writes DIR/capacity.json, DIR/capacity.dat and DIR/capacity.png (gnuplot polar plot);
// PlotCapacityOverlay draws the curves of several such folders in one polar plot.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "hector/sweep/sweep_config.h"

namespace hector::sweep {

/// A capacity file.
struct CapacityConfig {
  std::string file;
  std::string name;
  std::string base;                // resolved against the file's folder
  std::vector<std::string> set;    // fixed overrides of every run
  std::vector<std::string> ablations;  // controller changes from `--ablate` (also in set)
  double timeout_s = 600.0;        // s of wall time per run
  double direction_step_deg = 15.0;
  double duration = 0.1;           // s
  std::optional<double> start;     // s: one curve (standing)
  std::vector<double> phases;      // gait phases in [0, 1): one curve each (walking)
  double phase_after_s = 2.0;      // s after the gait start
  std::string body = "trunk";
  double impulse_max = 20.0;       // N s
  double tolerance = 0.5;          // N s
  std::vector<double> marks;       // N s
  GaitTiming gait;                 // of the base scenario (phases)
};

/// Reads and checks a capacity file; ConfigError naming file, key and reason (also for
/// overrides the base scenario rejects, checked on one probe).
CapacityConfig LoadCapacityFile(const std::string& path);

/// The overrides of one probe: the file's set plus the push.
std::vector<std::string> ProbeOverrides(const CapacityConfig& config, double direction_deg,
                                        double impulse, std::optional<double> phase);

/// The bisection bracket of one direction.
struct CapacityPoint {
  double direction_deg = 0.0;
  double survived = 0.0;     // N s, largest impulse survived (0: none tried above 0)
  double failed = 0.0;       // N s, smallest impulse not survived (impulse_max when censored)
  bool censored = false;     // impulse_max itself was survived: capacity >= impulse_max
  int runs = 0;
  /// The estimate: the bracket's lower end (what was shown to be survived).
  double capacity() const { return survived; }
};

/// One curve: standing, or one gait phase.
struct CapacityCurve {
  std::string label;               // "standing" or "phase 0.25"
  std::optional<double> phase;
  std::vector<CapacityPoint> points;
};

/// One bisection step of a point: impulse_max first, then the bracket's middle; none when
/// impulse_max was survived or failed - survived <= tolerance.
std::optional<double> NextProbe(const CapacityConfig& config, const CapacityPoint& point);
/// Updates the bracket with a probe's result.
void RecordProbe(double impulse, bool survived, const CapacityConfig& config,
                 CapacityPoint* point);

/// How capacity runs are carried out.
struct CapacityRunOptions {
  std::string out_dir;
  int jobs = 1;
  std::vector<std::string> worker_argv;  // {hector, "run"}
  /// Called after each bisection round: round, probes run in it.
  std::function<void(int, int)> on_round;
};

/// What RunCapacity wrote.
struct CapacityResult {
  std::vector<CapacityCurve> curves;
  std::string json_path;
  std::string plot_path;   // empty when gnuplot failed (plot_error says why)
  std::string plot_error;
};

/// Runs the bisections and writes capacity.json, capacity.dat and the polar plot.
CapacityResult RunCapacity(const CapacityConfig& config, const CapacityRunOptions& options);

/// The gnuplot script of the polar plot of curves (data in STEM.dat, output STEM.png).
std::string CapacityPlotScript(const CapacityConfig& config,
                               const std::vector<CapacityCurve>& curves,
                               const std::string& stem = "capacity");

/// The curves as gnuplot data: one block per curve (direction_deg capacity_Ns failed_Ns, the
/// first direction repeated at +360 deg to close the curve), blocks two blank lines apart.
std::string CapacityData(const std::vector<CapacityCurve>& curves);

/// Writes capacity.json of the curves to path (the config's name, push, bracket, marks and
/// ablations, and each point's bracket).
void WriteCapacityJson(const CapacityConfig& config, const std::vector<CapacityCurve>& curves,
                       const std::string& path);

/// A capacity folder read back from its capacity.json.
struct CapacityRecord {
  CapacityConfig config;               // name, duration, impulse_max, tolerance, marks, ablations
  std::vector<CapacityCurve> curves;
};

/// Reads DIR/capacity.json (as RunCapacity writes it); ConfigError naming the file, the key
/// and the reason.
CapacityRecord ReadCapacityJson(const std::string& dir);

/// One polar plot of the curves of several capacity folders (`hector sweep overlay DIR...
/// --out DIR`, e.g. with and without stepping): writes OUT/capacity_overlay.dat, .gp and
/// .png. The curves of folder k are labelled labels[k] (default: its ablations, or "as
/// configured" without), followed by the curve's own label when the folder has several.
/// The folders must agree on the push duration and the directions. Returns the labelled
/// curves in folder order and the plot path (empty, with plot_error, when gnuplot failed).
CapacityResult PlotCapacityOverlay(const std::vector<std::string>& dirs,
                                   const std::vector<std::string>& labels,
                                   const std::string& out_dir);

}  // namespace hector::sweep

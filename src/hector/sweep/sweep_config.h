// Sweep files (issue #18, docs/sweeps.md): a base scenario, a number of trials, a seed and the
// distributions each trial draws its `--set` overrides from. Trial K of a sweep is the base
// scenario plus the sweep's fixed overrides plus the values drawn from TrialRng(seed, K):
// reproducible alone (`hector sweep FILE --trial K`), identical when sharded.
//
//   name: push_standing
//   base: ../scenarios/push.yaml       # relative to the sweep file
//   trials: 40
//   seed: 1
//   timeout_s: 300                     # wall time per trial; a hung trial is killed
//   set: [duration_s=4.5]              # fixed overrides of every trial
//   push:                              # one push replaces the base scenario's disturbances
//     direction_deg: {uniform: [0, 360]}   # in W, from +x towards +y
//     impulse: {choice: [3, 4]}            # N s (or force: N)
//     duration: 0.1                        # s
//     start: 2.0                           # s (or phase: gait cycle in [0, 1))
//   draws:                             # any scenario or sim key, never controller tuning
//     - {key: sim.seed, integer: [1, 1000000]}
//     - {key: sim.model_error.trunk_mass_scale, uniform: [0.9, 1.1]}
//   bins:                              # success rate per bin of a drawn value
//     - {value: push.direction_deg, edges: [0, 90, 180, 270, 360]}
//     - {value: push.impulse}          # no edges: one bin per distinct value
//
// A trial set of the base scenario (its trials: block) is cleared; the sweep's draws replace it.
// A distribution is a constant (a scalar), {uniform: [lo, hi]} (real, [lo, hi)),
// {integer: [lo, hi]} (inclusive) or {choice: [a, b, ...]} (equally likely, scalars).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hector/scenario/run_config.h"
#include "hector/sweep/trial_rng.h"

namespace hector::sweep {

/// How one value of a trial is drawn.
struct Distribution {
  enum class Kind { kConstant, kUniform, kInteger, kChoice };
  Kind kind = Kind::kConstant;
  double lo = 0.0;                   // kUniform [lo, hi), kInteger [lo, hi]
  double hi = 0.0;
  std::vector<std::string> choices;  // kChoice; kConstant: the one value
  /// The drawn value as YAML scalar text (numbers in their shortest exact form); takes exactly
  /// one rng->Next().
  std::string Draw(TrialRng* rng) const;
};

/// One generic draw: a key `--set` accepts and its distribution.
struct KeyDraw {
  std::string key;
  Distribution distribution;
};

/// When the walking gait of the base scenario starts and how long one cycle is (the gait
/// phase of a push; from the command script and config/gaits.yaml).
struct GaitTiming {
  double start_s = 0.0;   // s, first liftoff: the walk request time + gaits.start_delay
  double period_s = 0.0;  // s, period of the requested walking gait
  /// Push start time of gait phase `phase` in [0, 1) (0: the first swing leg lifts off): the
  /// first such instant at least after_s after start_s.
  double PhaseTime(double phase, double after_s) const;
};

/// The drawn push: one wrench at the trunk CoM replacing the base scenario's disturbances.
struct PushDraws {
  bool enabled = false;
  Distribution direction_deg;          // deg, in W from +x towards +y
  std::optional<Distribution> impulse; // N s; the force is impulse / duration
  std::optional<Distribution> force;   // N
  Distribution duration;               // s
  std::optional<Distribution> start;   // s
  std::optional<Distribution> phase;   // gait cycle in [0, 1) (GaitTiming::PhaseTime)
  double phase_after_s = 2.0;          // s after the gait start
  std::string body = "trunk";
};

/// A bin set of the summary: the success rate per interval (edges) or per distinct value.
struct BinSpec {
  std::string value;          // a drawn value's name: push.direction_deg, sim.seed, ...
  std::vector<double> edges;  // increasing; [e_i, e_i+1), the last one closed; empty: distinct
};

/// A whole sweep file.
struct SweepConfig {
  std::string file;          // the sweep file as given
  std::string name;
  std::string base;          // the base scenario, resolved against the sweep file's folder
  int trials = 0;
  std::uint64_t seed = 1;
  double timeout_s = 600.0;  // s of wall time per trial
  std::vector<std::string> set;  // fixed overrides "key=value" (clearing a base trial set first)
  PushDraws push;
  std::vector<KeyDraw> draws;
  std::vector<BinSpec> bins;
  GaitTiming gait;           // of the base scenario (used by push.phase)
};

/// One value a trial drew.
struct DrawnValue {
  std::string name;               // push.direction_deg, push.impulse, ..., or the key
  std::string text;               // as passed to --set / written to trials.jsonl
  std::optional<double> number;   // the value when it is a number
};

/// What trial K runs.
struct TrialDraw {
  int trial = 0;
  std::vector<DrawnValue> values;      // in draw order
  std::vector<std::string> overrides;  // the sweep's set, then the draws, as --set takes them
};

/// Reads and checks a sweep file. Throws ConfigError naming the file, the line, the key and the
/// reason: unknown or missing keys, bad distributions, a key in the controller's tuning
/// (scenario::kTuningSections), a base scenario that is missing or bad, overrides the base
/// scenario rejects (checked on trial 0), a push phase without a walking gait in the base.
SweepConfig LoadSweepFile(const std::string& path);

/// The draws and overrides of trial `trial` (0 <= trial < config.trials).
TrialDraw DrawTrial(const SweepConfig& config, int trial);

/// Throws ConfigError(file, line, key_name, reason) when key is in the controller's tuning
/// (scenario::kTuningSections) or is the trials block: a sweep never sets them.
void CheckSweepKey(const std::string& key, const std::string& file, int line,
                   const std::string& key_name);

/// Loads the base scenario with overrides (scenario::LoadRunConfig); a ConfigError it throws is
/// rethrown naming `file` (the sweep or capacity file), the key and the reason.
scenario::RunConfig LoadBaseScenario(const std::string& base,
                                     const std::vector<std::string>& overrides,
                                     const std::string& file);

/// The walking gait timing of a base scenario (its first command entry with a walking gait,
/// config/gaits.yaml through the loaded config); ConfigError naming file and `what` when the
/// scenario never starts a walking gait.
GaitTiming BaseGaitTiming(const std::string& base, const std::vector<std::string>& overrides,
                          const std::string& file, const std::string& what);

}  // namespace hector::sweep

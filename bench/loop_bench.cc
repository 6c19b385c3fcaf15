// Closed-loop speed (SPEC section 11): the 1 kHz loop of `hector run` headless, physics +
// controller + MPC at the configured rate, on the walk scenarios (scenarios/walk.yaml,
// scenarios/biped_walk.yaml) with their command scripts.
//
// Each benchmark run builds the loop as RunScenario does, a scenario::ClosedLoop
// (closed_loop.h) from scenario::LoadRunConfig, steps it untimed until the command script's
// last ramp has ended plus kSettleS (the robot walks at the commanded speed by then; checked
// on the FSM state), and then every iteration steps kSegmentS simulated seconds of walking.
// When the next segment would pass the scenario's duration the loop is rebuilt, untimed.
// Every tick is timed on its own into a preallocated array; medians and p99 are counters over
// all timed ticks of the run (not over iterations).
//
// - BM_ClosedLoopWalk: the whole tick, ClosedLoop::Step() (ReadSensors, state source, command
//   script, SetCommand, Compute, WriteCommand, Advance). logging:0 steps the loop without its
//   records; logging:1 with them, as `hector run` does: the MetricsRecorder sample on ground
//   truth and the run's CSV row every log_decimation ticks, flushed when the buffer is half
//   full (no plots). realtime_factor = simulated s / wall s over the timed ticks.
// - BM_ControlTick: HectorController::Compute() alone, in the same closed loop (the plant is
//   stepped but not timed; manual time = the sum of the Compute() calls, as Step() times them).
//   Ticks are split into those where the MPC ran an update and those that held the plan.
// - BM_ClosedLoopMpc1kHz: the MPC alone (ForceMpc::Update() per tick, timed by the MPC) with
//   the h = 50 riccati MPC solved at 1 kHz in the walking loop (SPEC section 11's "1.5 s
//   horizon at 1 kHz"); manual time = the sum of the MPC times.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "bench_context.h"
#include "hector/control/hector_controller.h"
#include "hector/scenario/closed_loop.h"
#include "hector/scenario/runner.h"

namespace hector::scenario {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr double kSegmentS = 2.0;          // simulated walking per benchmark iteration
constexpr double kSettleS = 0.5;           // after the last command ramp has ended
constexpr std::size_t kMaxTimedTicks = 400000;  // per-tick samples kept (400 s simulated)

std::string ScenarioPath(bool biped) {
  return (fs::path(HECTOR_SOURCE_DIR) / "scenarios" / (biped ? "biped_walk.yaml" : "walk.yaml"))
      .string();
}

double Percentile(std::vector<double>* v, double q) {
  if (v->empty()) return 0.0;
  std::sort(v->begin(), v->end());
  const size_t i = std::min(v->size() - 1, static_cast<size_t>(q * (v->size() - 1) + 0.5));
  return (*v)[i];
}

// Per-tick samples in microseconds, preallocated; Add() never allocates.
class TickSamples {
 public:
  TickSamples() : values_(kMaxTimedTicks) {}
  void Add(double us) {
    if (size_ < values_.size()) values_[size_++] = us;
  }
  std::size_t size() const { return size_; }
  // Sorts the samples (after the timed loop).
  double Percentile(double q) {
    values_.resize(size_);
    return scenario::Percentile(&values_, q);
  }

 private:
  std::vector<double> values_;
  std::size_t size_ = 0;
};

// One closed loop of a walk scenario, rebuilt when its duration runs out.
class WalkLoop {
 public:
  WalkLoop(const std::string& scenario_path, bool logging,
           const std::vector<std::string>& overrides = {})
      : config_(LoadRunConfig(scenario_path, LoadOptions{"", overrides})), logging_(logging) {
    // end of the command script's last ramp
    for (const CommandEntry& e : config_.scenario.control.commands) {
      walk_from_ = std::max(walk_from_, e.t + e.ramp_s + kSettleS);
    }
    log_path_ = (fs::temp_directory_path() / ("hector_loop_bench_" + config_.scenario.name +
                                              ".csv"))
                    .string();
  }
  ~WalkLoop() {
    loop_.reset();
    std::error_code ec;
    fs::remove(log_path_, ec);
  }

  /// Builds the loop at the initial state and steps (untimed) until walk_from_. Returns false
  /// if the controller is not walking by then.
  bool Reset() {
    loop_.reset();
    ClosedLoopOptions options;
    options.record = logging_;
    if (logging_) options.log_path = log_path_;
    loop_ = std::make_unique<ClosedLoop>(config_, options);
    stopped_ = false;
    const auto warm_ticks = static_cast<std::int64_t>(std::llround(walk_from_ / loop_->dt()));
    for (std::int64_t i = 0; i < warm_ticks; ++i) Step();
    return walking();
  }

  /// Room for another `seconds` of simulation within the scenario's duration.
  bool HasRoomFor(double seconds) const {
    return loop_ != nullptr && loop_->time() + seconds <= config_.scenario.duration_s + 1e-9;
  }

  /// One 1 kHz tick of RunScenario. No allocation.
  TickInfo Step() {
    const TickInfo r = loop_->Step();
    stopped_ = stopped_ || !r.ok;
    return r;
  }

  bool walking() const {
    return !stopped_ && loop_->controller()->state() == control::FsmState::kWalk;
  }
  double dt() const { return loop_->dt(); }
  /// Control ticks in one kSegmentS segment.
  std::int64_t SegmentTicks() const { return std::llround(kSegmentS / dt()); }
  const robot::GroundTruth& truth() const { return loop_->plant().ground_truth(); }
  const RunConfig& config() const { return config_; }
  std::int64_t mpc_failures() const { return loop_->controller()->mpc().failures(); }

 private:
  RunConfig config_;
  bool logging_ = false;
  double walk_from_ = 0.0;  // s, timed ticks start here
  std::string log_path_;
  std::unique_ptr<ClosedLoop> loop_;
  bool stopped_ = false;
};

std::string Label(const WalkLoop& loop) {
  const RunConfig& c = loop.config();
  return c.scenario.name + " mpc " + std::to_string(std::lround(c.controller.mpc_rate_hz)) +
         " Hz " + std::string(EnumToName(c.mpc.solver)) + " h" + std::to_string(c.mpc.horizon);
}

// Steps the loop through one benchmark iteration's segment; rebuilds it (untimed) first when
// the segment would pass the scenario's duration. Returns false on a setup failure.
// Setup errors (a config key this build does not know, a missing model) skip the benchmark.
bool PrepareSegment(benchmark::State& state, WalkLoop* loop) {
  if (loop->HasRoomFor(kSegmentS)) return true;
  state.PauseTiming();
  std::string error;
  try {
    if (!loop->Reset()) error = "the robot is not walking after the command script's ramp";
  } catch (const std::exception& e) {
    error = e.what();
  }
  // Resume before skipping: the timer calls check that no error is set
  state.ResumeTiming();
  if (!error.empty()) state.SkipWithError(error.c_str());
  return error.empty();
}

// The loop of a walk scenario, or nullptr (benchmark skipped) if its config does not load.
std::unique_ptr<WalkLoop> MakeLoop(benchmark::State& state, bool biped, bool logging,
                                   const std::vector<std::string>& overrides = {}) {
  try {
    return std::make_unique<WalkLoop>(ScenarioPath(biped), logging, overrides);
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return nullptr;
  }
}

// args: biped, logging
void BM_ClosedLoopWalk(benchmark::State& state) {
  const bool biped = state.range(0) == 1;
  const bool logging = state.range(1) == 1;
  const std::unique_ptr<WalkLoop> owned = MakeLoop(state, biped, logging);
  if (owned == nullptr) return;
  WalkLoop& loop = *owned;
  TickSamples tick_us, control_us;
  std::int64_t mpc_solves = 0, not_walking = 0;
  double sim_s = 0.0, wall_s = 0.0, walked_m = 0.0;
  for (auto _ : state) {
    if (!PrepareSegment(state, &loop)) return;
    const std::int64_t segment_ticks = loop.SegmentTicks();
    const double x0 = loop.truth().p_WB.x();
    for (std::int64_t i = 0; i < segment_ticks; ++i) {
      const auto t0 = Clock::now();
      const TickInfo r = loop.Step();
      const auto t1 = Clock::now();
      const double s = std::chrono::duration<double>(t1 - t0).count();
      tick_us.Add(s * 1e6);
      control_us.Add(r.control_s * 1e6);
      wall_s += s;
      mpc_solves += r.mpc_updated ? 1 : 0;
      not_walking += loop.walking() ? 0 : 1;
    }
    sim_s += static_cast<double>(segment_ticks) * loop.dt();
    walked_m += loop.truth().p_WB.x() - x0;
  }
  state.counters["realtime_factor"] = wall_s > 0.0 ? sim_s / wall_s : 0.0;
  state.counters["tick_us_median"] = tick_us.Percentile(0.5);
  state.counters["tick_us_p99"] = tick_us.Percentile(0.99);
  state.counters["control_us_median"] = control_us.Percentile(0.5);
  state.counters["mpc_solves_per_s"] = sim_s > 0.0 ? mpc_solves / sim_s : 0.0;
  state.counters["speed_mps"] = sim_s > 0.0 ? walked_m / sim_s : 0.0;
  state.counters["sim_s"] = sim_s;
  state.SetLabel(Label(loop) + (logging ? " +log" : ""));
  if (not_walking > 0) state.SkipWithError("the robot left the walk state (fell?)");
}

BENCHMARK(BM_ClosedLoopWalk)
    ->ArgNames({"biped", "logging"})
    ->ArgsProduct({{0, 1}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// args: biped
void BM_ControlTick(benchmark::State& state) {
  const bool biped = state.range(0) == 1;
  const std::unique_ptr<WalkLoop> owned = MakeLoop(state, biped, false);
  if (owned == nullptr) return;
  WalkLoop& loop = *owned;
  TickSamples all_us, mpc_us, hold_us;
  std::int64_t not_walking = 0;
  for (auto _ : state) {
    if (!PrepareSegment(state, &loop)) return;
    const std::int64_t segment_ticks = loop.SegmentTicks();
    double control_s = 0.0;
    for (std::int64_t i = 0; i < segment_ticks; ++i) {
      const TickInfo r = loop.Step();
      control_s += r.control_s;
      all_us.Add(r.control_s * 1e6);
      (r.mpc_updated ? mpc_us : hold_us).Add(r.control_s * 1e6);
      not_walking += loop.walking() ? 0 : 1;
    }
    state.SetIterationTime(control_s);
  }
  const double n = static_cast<double>(all_us.size());
  state.counters["mpc_tick_fraction"] = n > 0 ? static_cast<double>(mpc_us.size()) / n : 0.0;
  state.counters["tick_us_median"] = all_us.Percentile(0.5);
  state.counters["tick_us_p99"] = all_us.Percentile(0.99);
  state.counters["mpc_tick_us_median"] = mpc_us.Percentile(0.5);
  state.counters["mpc_tick_us_p99"] = mpc_us.Percentile(0.99);
  state.counters["hold_tick_us_median"] = hold_us.Percentile(0.5);
  state.counters["hold_tick_us_p99"] = hold_us.Percentile(0.99);
  state.SetLabel(Label(loop));
  if (not_walking > 0) state.SkipWithError("the robot left the walk state (fell?)");
}

BENCHMARK(BM_ControlTick)->ArgName("biped")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)
    ->UseManualTime();

// args: biped. The walk scenario with the MPC of SPEC section 11's h = 50 target: riccati,
// h = 50 at dt 0.03 (1.5 s), solved every 1 kHz control tick; ForceMpc::Update() timed
// inside the controller (total_s: build + stage assembly + solve) on every tick, in the closed
// loop (the state, the contact schedule and the foot plan come from the walking robot).
// Counters: median / p99 / max of the MPC time per tick, failed solves over the timed ticks.
void BM_ClosedLoopMpc1kHz(benchmark::State& state) {
  const bool biped = state.range(0) == 1;
  const std::unique_ptr<WalkLoop> owned =
      MakeLoop(state, biped, false,
               {"mpc.solver=riccati", "mpc.horizon=50", "mpc.dt=0.03",
                "controller.mpc_rate_hz=1000"});
  if (owned == nullptr) return;
  WalkLoop& loop = *owned;
  TickSamples mpc_us;
  std::int64_t not_walking = 0, failures = 0;
  for (auto _ : state) {
    if (!PrepareSegment(state, &loop)) return;
    const std::int64_t segment_ticks = loop.SegmentTicks();
    const std::int64_t failures_before = loop.mpc_failures();
    double mpc_s = 0.0;
    for (std::int64_t i = 0; i < segment_ticks; ++i) {
      const TickInfo r = loop.Step();
      if (r.mpc_updated) {
        mpc_us.Add(r.mpc_s * 1e6);
        mpc_s += r.mpc_s;
      }
      not_walking += loop.walking() ? 0 : 1;
    }
    failures += loop.mpc_failures() - failures_before;
    state.SetIterationTime(mpc_s);
  }
  const double n = static_cast<double>(mpc_us.size());
  state.counters["mpc_solves"] = n;
  state.counters["mpc_us_median"] = mpc_us.Percentile(0.5);
  state.counters["mpc_us_p99"] = mpc_us.Percentile(0.99);
  state.counters["mpc_us_max"] = mpc_us.Percentile(1.0);
  state.counters["failures"] = static_cast<double>(failures);
  state.SetLabel(Label(loop));
  if (not_walking > 0) state.SkipWithError("the robot left the walk state (fell?)");
  if (failures > 0) state.SkipWithError("MPC solves failed");
}

BENCHMARK(BM_ClosedLoopMpc1kHz)->ArgName("biped")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)
    ->UseManualTime()
    ->MinTime(2.0);

}  // namespace
}  // namespace hector::scenario

HECTOR_BENCHMARK_MAIN()

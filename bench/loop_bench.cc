// Closed-loop speed (SPEC section 11): the 1 kHz loop of `hector run` headless, physics +
// controller + MPC at the configured rate, on the walk scenarios (scenarios/walk.yaml,
// scenarios/biped_walk.yaml) with their command scripts.
//
// Each benchmark run builds the loop with scenario::LoadRunConfig and BuildClosedLoop, steps
// it untimed until the command script's last ramp has ended plus kSettleS (the robot walks at
// the commanded speed by then; checked on the FSM state), and then every iteration steps
// kSegmentS simulated seconds of walking. When the next segment would pass the scenario's
// duration the loop is rebuilt, untimed. Every tick is timed on its own into a preallocated
// array; medians and p99 are counters over all timed ticks of the run (not over iterations).
//
// - BM_ClosedLoopWalk: the whole tick as RunScenario steps it (ReadSensors, CommandAt,
//   SetCommand, Compute, WriteCommand, Advance). logging:1 adds the runner's per-tick work on
//   top: the MetricsRecorder sample on ground truth and a CSV row every log_decimation ticks,
//   flushed when the buffer is half full (the same columns as runner.cc; no plots).
//   realtime_factor = simulated s / wall s over the timed ticks.
// - BM_ControlTick: HectorController::Compute() alone, in the same closed loop (the plant is
//   stepped but not timed; manual time = the sum of the Compute() calls). Ticks are split into
//   those where the MPC solved (ForceMpc::timings() changed) and those that held the plan.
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
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "bench_context.h"
#include "hector/common/rotation.h"
#include "hector/control/hector_controller.h"
#include "hector/gait/gait_scheduler.h"
#include "hector/io/csv_log.h"
#include "hector/scenario/command_script.h"
#include "hector/scenario/metrics.h"
#include "hector/scenario/runner.h"
#include "hector/sim/mujoco_plant.h"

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

// Log columns of runner.cc (same count and order; generic names).
struct LogColumns {
  int t, com, com_v, trunk, rpy, w_B, foot[kNumLegs], contact[kNumLegs], grf[kNumLegs], cmd;
  int com_ref, com_ref_v, yaw_ref, yaw_rate_W, mpc_F[kNumLegs], mpc_M[kNumLegs], stance[kNumLegs];
  int mpc_us, fsm, saturated, q, qd, tau_cmd, tau;
};

LogColumns DeclareColumns(io::CsvLog* log, int num_joints) {
  int next = 0;
  auto add = [&](int n) {
    std::vector<std::string> names;
    for (int i = 0; i < n; ++i) {
      std::string name = "c";
      name += std::to_string(next++);
      names.push_back(name);
    }
    return log->AddColumns(names);
  };
  LogColumns c{};
  c.t = add(1);
  c.com = add(3);
  c.com_v = add(3);
  c.trunk = add(3);
  c.rpy = add(3);
  c.w_B = add(3);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    c.foot[leg] = add(3);
    c.contact[leg] = add(1);
    c.grf[leg] = add(3);
  }
  c.cmd = add(3);
  c.com_ref = add(3);
  c.com_ref_v = add(3);
  c.yaw_ref = add(1);
  c.yaw_rate_W = add(1);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    c.mpc_F[leg] = add(3);
    c.mpc_M[leg] = add(3);
    c.stance[leg] = add(1);
  }
  c.mpc_us = add(1);
  c.fsm = add(1);
  c.saturated = add(1);
  c.q = add(num_joints);
  c.qd = add(num_joints);
  c.tau_cmd = add(num_joints);
  c.tau = add(num_joints);
  return c;
}

void Put3(std::span<double> row, int at, const Vec3& v) {
  row[at] = v.x();
  row[at + 1] = v.y();
  row[at + 2] = v.z();
}

// The runner's per-tick bookkeeping: metrics sample and CSV row (allocated at setup).
struct RunLog {
  RunLog(const ScenarioConfig& sc, int max_ticks, int num_joints, const std::string& path)
      : recorder(sc, max_ticks) {
    columns = DeclareColumns(&log, num_joints);
    log.Open(path, io::CsvLog::kDefaultCapacityRows);
  }
  MetricsRecorder recorder;
  io::CsvLog log;
  LogColumns columns;
  JointVector peak_torque = JointVector::Ones();
};

// What one tick cost and did.
struct TickResult {
  double control_s = 0.0;   // HectorController::Compute()
  bool mpc_solved = false;  // the MPC ran an Update() in this tick
  double mpc_s = 0.0;       // ForceMpc::Update() of this tick (when mpc_solved)
};

// One closed loop of a walk scenario, stepped tick by tick like RunScenario.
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
    log_.reset();
    std::error_code ec;
    fs::remove(log_path_, ec);
  }

  /// Builds plant and controller at the initial state and steps (untimed) until walk_from_.
  /// Returns false if the controller is not walking by then.
  bool Reset() {
    log_.reset();
    loop_ = BuildClosedLoop(config_);
    dt_ = loop_.plant->control_period();
    tick_ = 0;
    stopped_ = false;
    if (logging_) {
      const auto max_ticks = static_cast<int>(std::llround(config_.scenario.duration_s / dt_));
      log_ = std::make_unique<RunLog>(config_.scenario, max_ticks + 1, loop_.plant->num_joints(),
                                      log_path_);
      for (int j = 0; j < loop_.plant->num_joints(); ++j) {
        log_->peak_torque(j) = model::JointLimitsOf(loop_.robot, j).tau_max;
      }
    }
    const auto warm_ticks = static_cast<std::int64_t>(std::llround(walk_from_ / dt_));
    for (std::int64_t i = 0; i < warm_ticks; ++i) Step();
    return walking();
  }

  /// Room for another `seconds` of simulation within the scenario's duration.
  bool HasRoomFor(double seconds) const {
    return loop_.plant != nullptr &&
           loop_.plant->time() + seconds <= config_.scenario.duration_s + 1e-9;
  }

  /// One 1 kHz tick of RunScenario (with the logging part when enabled). No allocation.
  TickResult Step() {
    sim::MujocoPlant& plant = *loop_.plant;
    control::HectorController& controller = *loop_.controller;
    TickResult r;
    plant.ReadSensors(&sensors_);
    const Command cmd = CommandAt(config_.scenario.control.commands, sensors_.time);
    control::OperatorCommand op;
    op.vx = cmd.vx;
    op.vy = cmd.vy;
    op.yaw_rate = cmd.yaw_rate;
    op.height = cmd.height;
    if (cmd.gait) op.gait = *cmd.gait;
    controller.SetCommand(op);
    // the MPC solved this tick if its timings changed (no solve counter in the API)
    const mpc::MpcTimings before = controller.mpc().timings();
    const auto t0 = Clock::now();
    controller.Compute(sensors_, &command_);
    const auto t1 = Clock::now();
    const mpc::MpcTimings& after = controller.mpc().timings();
    r.control_s = std::chrono::duration<double>(t1 - t0).count();
    r.mpc_solved = after.total_s != before.total_s || after.build_s != before.build_s;
    r.mpc_s = after.total_s;
    plant.WriteCommand(command_);
    stopped_ = stopped_ || !plant.Advance();
    if (log_ != nullptr) Record(cmd);
    ++tick_;
    return r;
  }

  bool walking() const {
    return !stopped_ && loop_.controller->state() == control::FsmState::kWalk;
  }
  double dt() const { return dt_; }
  /// Control ticks in one kSegmentS segment.
  std::int64_t SegmentTicks() const { return std::llround(kSegmentS / dt_); }
  double time() const { return loop_.plant->time(); }
  const robot::GroundTruth& truth() const { return loop_.plant->ground_truth(); }
  const RunConfig& config() const { return config_; }
  std::int64_t mpc_failures() const { return loop_.controller->mpc().failures(); }

 private:
  // runner.cc, after Advance(): metrics sample on ground truth, CSV row, flush when half full
  void Record(const Command& cmd) {
    const sim::MujocoPlant& plant = *loop_.plant;
    const int nj = plant.num_joints();
    const robot::GroundTruth& truth = plant.ground_truth();
    const sim::TorqueRecord& torques = plant.torque_record();
    MetricsSample s = GroundTruthSample(plant, log_->peak_torque);
    const Vec3 rpy(s.roll, s.pitch, s.yaw);
    s.cmd_vx = cmd.vx;
    s.cmd_vy = cmd.vy;
    s.cmd_yaw_rate = cmd.yaw_rate;
    log_->recorder.Record(s, truth);

    io::CsvLog& log = log_->log;
    const LogColumns& col = log_->columns;
    if (tick_ % config_.scenario.log_decimation == 0) {
      std::span<double> row = log.AppendRow();
      row[col.t] = s.t;
      Put3(row, col.com, truth.p_WC);
      Put3(row, col.com_v, truth.v_WC);
      Put3(row, col.trunk, truth.p_WB);
      Put3(row, col.rpy, rpy);
      Put3(row, col.w_B, truth.w_B);
      for (int leg = 0; leg < kNumLegs; ++leg) {
        Put3(row, col.foot[leg], truth.p_WF[leg]);
        row[col.contact[leg]] = truth.foot_contact[leg] ? 1.0 : 0.0;
        Put3(row, col.grf[leg], truth.contact_force_W[leg]);
      }
      row[col.cmd] = cmd.vx;
      row[col.cmd + 1] = cmd.vy;
      row[col.cmd + 2] = cmd.yaw_rate;
      const control::ControllerTelemetry& tm = loop_.controller->telemetry();
      Put3(row, col.com_ref, tm.p_ref_W);
      Put3(row, col.com_ref_v, tm.v_ref_W);
      row[col.yaw_ref] = tm.yaw_ref;
      for (int leg = 0; leg < kNumLegs; ++leg) {
        Put3(row, col.mpc_F[leg], tm.wrench_W.segment<3>(3 * leg));
        Put3(row, col.mpc_M[leg], tm.wrench_W.segment<3>(6 + 3 * leg));
        row[col.stance[leg]] = tm.stance[leg] ? 1.0 : 0.0;
      }
      row[col.mpc_us] = tm.mpc_solve_s * 1e6;
      row[col.fsm] = static_cast<double>(tm.state);
      row[col.yaw_rate_W] = s.yaw_rate_W;
      row[col.saturated] = torques.num_saturated();
      const JointVector q = plant.true_q();
      const JointVector qd = plant.true_qd();
      for (int j = 0; j < nj; ++j) {
        row[col.q + j] = q(j);
        row[col.qd + j] = qd(j);
        row[col.tau_cmd + j] = torques.commanded(j);
        row[col.tau + j] = torques.applied(j);
      }
    }
    if (log.buffered_rows() * 2 > log.capacity_rows()) log.Flush();
  }

  RunConfig config_;
  bool logging_ = false;
  double walk_from_ = 0.0;  // s, timed ticks start here
  std::string log_path_;
  ClosedLoop loop_;
  std::unique_ptr<RunLog> log_;
  robot::Sensors sensors_;
  robot::JointCommand command_;
  double dt_ = 0.001;
  std::int64_t tick_ = 0;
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
      const TickResult r = loop.Step();
      const auto t1 = Clock::now();
      const double s = std::chrono::duration<double>(t1 - t0).count();
      tick_us.Add(s * 1e6);
      control_us.Add(r.control_s * 1e6);
      wall_s += s;
      mpc_solves += r.mpc_solved ? 1 : 0;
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
      const TickResult r = loop.Step();
      control_s += r.control_s;
      all_us.Add(r.control_s * 1e6);
      (r.mpc_solved ? mpc_us : hold_us).Add(r.control_s * 1e6);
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
      const TickResult r = loop.Step();
      if (r.mpc_solved) {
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

// MPC time per tick (build + condense + solve), SPEC section 11: standing and walking at
// h = 10 (dt 0.04) and h = 50 (dt 0.03), nominal and pushed states, dense and riccati solvers,
// along a sequence of slowly varying states (H and A change every tick, 300 Hz phase steps
// while walking). Each Update() is timed into a preallocated array; median and p99 are
// reported as counters (microseconds), with the median build / condense / solve parts.
// A solve that fails (including the iteration limit) is counted in `failures` and the
// benchmark is marked with SkipWithError. `iterations` is the mean QP iteration count per
// tick and `max_iterations` the largest count of one tick; cpu_median_us / cpu_p99_us are the
// same quantiles of the thread CPU time per tick (less sensitive to preemption on a shared
// machine). The riccati rows run at riccati_tolerance = 1e-5, the value of config/mpc.yaml
// (the other settings are MpcConfig's code defaults, as for the dense rows).
// BM_MpcTick's sequence is 120 ticks at 300 Hz (the paper's fastest MPC rate: the gait phase
// advances 3.3 ms per tick, the state makes one turn of its circle in 0.4 s). BM_MpcTick1kHz
// runs the riccati h = 50 cases as the target states them, a 1.5 s horizon solved at 1 kHz:
// 400 ticks of 1 ms (one gait period, one turn of the state circle), so consecutive QPs differ
// as they do between 1 kHz control ticks.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <ctime>
#include <vector>

#include "bench_context.h"
#include "hector/gait/contact_schedule.h"
#include "hector/mpc/force_mpc.h"
#include "mpc/mpc_test_util.h"

namespace hector::mpc {
namespace {

constexpr int kSequence = 120;      // ticks in the state sequence (0.4 s at 300 Hz)
constexpr int kSequence1kHz = 400;  // ... of BM_MpcTick1kHz (0.4 s at 1 kHz)

using Tick = test::SequenceTick;

double ThreadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double Percentile(std::vector<double>* v, double q) {
  std::sort(v->begin(), v->end());
  const size_t i = std::min(v->size() - 1, static_cast<size_t>(q * (v->size() - 1) + 0.5));
  return (*v)[i];
}

// one benchmark row: solver (dense or riccati), standing or walking, horizon h, nominal or
// pushed, along a sequence of `length` ticks at rate_hz
void RunMpcTicks(benchmark::State& state, bool riccati, bool walking, int h, bool pushed,
                 int length, double rate_hz) {
  const double dt = h == 10 ? 0.04 : 0.03;
  MpcConfig config;
  config.horizon = h;
  config.dt = dt;
  config.solver = riccati ? MpcSolver::kRiccati : MpcSolver::kDense;
  config.riccati_tolerance = 1e-5;  // config/mpc.yaml
  ForceMpc mpc;
  mpc.Setup(config, SrbdParams{});
  std::vector<Tick> ticks(length);
  for (int i = 0; i < length; ++i) {
    test::MakeSequenceTick(i, length, h, dt, walking, pushed ? 10.0 : 1.0, &ticks[i], rate_hz);
  }
  // warm-up: one pass allocates every QP shape of the sequence
  for (int i = 0; i < length; ++i) mpc.Update(ticks[i].input);
  const std::int64_t failures_before = mpc.failures();
  std::vector<double> total, cpu, build, condense, solve;
  const size_t capacity = 200000;
  total.reserve(capacity);
  cpu.reserve(capacity);
  build.reserve(capacity);
  condense.reserve(capacity);
  solve.reserve(capacity);
  int i = 0;
  double iterations = 0.0;
  int max_iterations = 0;
  std::int64_t num_ticks = 0;
  for (auto _ : state) {
    const double c0 = ThreadCpuSeconds();
    const auto t0 = std::chrono::steady_clock::now();
    mpc.Update(ticks[i].input);
    const auto t1 = std::chrono::steady_clock::now();
    const double c1 = ThreadCpuSeconds();
    if (total.size() < capacity) {
      total.push_back(std::chrono::duration<double>(t1 - t0).count() * 1e6);
      cpu.push_back((c1 - c0) * 1e6);
      build.push_back(mpc.timings().build_s * 1e6);
      condense.push_back(mpc.timings().condense_s * 1e6);
      solve.push_back(mpc.timings().solve_s * 1e6);
    }
    iterations += mpc.qp_iterations();
    max_iterations = std::max(max_iterations, mpc.qp_iterations());
    ++num_ticks;
    i = (i + 1) % length;
  }
  const std::int64_t failures = mpc.failures() - failures_before;
  state.counters["median_us"] = Percentile(&total, 0.5);
  state.counters["p99_us"] = Percentile(&total, 0.99);
  state.counters["cpu_median_us"] = Percentile(&cpu, 0.5);
  state.counters["cpu_p99_us"] = Percentile(&cpu, 0.99);
  state.counters["build_us"] = Percentile(&build, 0.5);
  state.counters["condense_us"] = Percentile(&condense, 0.5);
  state.counters["solve_us"] = Percentile(&solve, 0.5);
  state.counters["failures"] = static_cast<double>(failures);
  state.counters["iterations"] =
      num_ticks > 0 ? iterations / static_cast<double>(num_ticks) : 0.0;
  state.counters["max_iterations"] = max_iterations;
  state.counters["shapes"] = mpc.shape_allocations();
  state.SetLabel(std::string(riccati ? "riccati" : "dense") + (walking ? " walking" : " standing") +
                 " h" + std::to_string(h) + (pushed ? " pushed" : " nominal") + " " +
                 std::to_string(static_cast<int>(rate_hz)) + " Hz");
  if (failures > 0) state.SkipWithError("MPC solves failed (iteration limit or solver error)");
}

// args: solver (0 dense, 1 riccati), walking, horizon, pushed
void BM_MpcTick(benchmark::State& state) {
  RunMpcTicks(state, state.range(0) == 1, state.range(1) == 1, static_cast<int>(state.range(2)),
              state.range(3) == 1, kSequence, 300.0);
}

// args: walking, pushed (riccati, h = 50)
void BM_MpcTick1kHz(benchmark::State& state) {
  RunMpcTicks(state, true, state.range(0) == 1, 50, state.range(1) == 1, kSequence1kHz, 1000.0);
}

BENCHMARK(BM_MpcTick)
    ->ArgNames({"riccati", "walking", "h", "pushed"})
    ->ArgsProduct({{0, 1}, {0, 1}, {10, 50}, {0, 1}})
    ->Unit(benchmark::kMicrosecond)
    ->MinTime(0.5);

BENCHMARK(BM_MpcTick1kHz)
    ->ArgNames({"walking", "pushed"})
    ->ArgsProduct({{0, 1}, {0, 1}})
    ->Unit(benchmark::kMicrosecond)
    ->MinTime(1.0);

}  // namespace
}  // namespace hector::mpc

HECTOR_BENCHMARK_MAIN()

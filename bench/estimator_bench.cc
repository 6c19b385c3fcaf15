// State estimator cost per 1 kHz tick (issue #13 item 7, SPEC section 11): StateEstimator::
// Update() on a synthetic walk at 0.5 m/s (tests/estimation/synthetic_walk.h: trunk moving and
// rotating, feet alternating), IMU and legs with noise, VIO at 200 Hz with 20 ms latency (each
// sample rewinds 20 ticks and re-propagates them).
//
// The input stream (20 s) is generated before timing; every Update() is timed on its own into
// a preallocated array. Counters: median and p99 over all timed ticks, and split into the
// ticks that fused a VIO sample and those that did not. At the end of the stream the
// estimator is reset, untimed.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <random>
#include <vector>

#include "bench_context.h"
#include "estimation/synthetic_walk.h"
#include "hector/estimation/state_estimator.h"

namespace hector::estimation {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kDt = 1e-3;

std::vector<EstimatorInput> MakeStream(double latency) {
  test::WalkOptions w;
  w.duration = 21.0;
  const test::SyntheticWalk walk(w);
  std::mt19937_64 rng(7);
  std::normal_distribution<double> n(0.0, 1.0);
  auto noise3 = [&](double s) { return Vec3(s * n(rng), s * n(rng), s * n(rng)); };
  const int ticks = static_cast<int>(w.duration / kDt);
  const int delay = static_cast<int>(latency / kDt + 0.5);
  std::vector<EstimatorInput> inputs(static_cast<std::size_t>(ticks));
  for (int k = 1; k <= ticks; ++k) {
    const double t = k * kDt;
    const test::Truth x = walk.At(t);
    EstimatorInput& in = inputs[static_cast<std::size_t>(k - 1)];
    in.time = t;
    in.gyro_B = x.w_B + Vec3(0.003, -0.002, 0.002) + noise3(0.005);
    in.accel_B = x.R_WB.transpose() * (x.a_WB + Vec3(0, 0, kGravity)) + noise3(0.05);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const auto i = static_cast<std::size_t>(leg);
      in.legs[i] = LegInput{x.p_BF[i] + noise3(0.002), x.v_BF[i] + noise3(0.03),
                            x.stance[i] ? 1.0 : 0.0};
    }
    if (k > delay && (k - delay) % 5 == 0) {
      const double stamp = (k - delay) * kDt;
      const test::Truth s = walk.At(stamp);
      in.vio.fresh = true;
      in.vio.stamp = stamp;
      in.vio.p_WB = s.p_WB + noise3(0.005);
      in.vio.v_WB = s.v_WB + noise3(0.02);
      const Quat q(s.R_WB);
      in.vio.quat_WB = Vec4(q.w(), q.x(), q.y(), q.z());
    }
  }
  return inputs;
}

double Percentile(std::vector<double>* v, double q) {
  if (v->empty()) return 0.0;
  std::sort(v->begin(), v->end());
  const std::size_t i =
      std::min(v->size() - 1, static_cast<std::size_t>(q * static_cast<double>(v->size() - 1) + 0.5));
  return (*v)[i];
}

// Arg: VIO latency in ms (0: VIO off in the estimator)
void BM_EstimatorUpdate(benchmark::State& state) {
  const double latency = 1e-3 * static_cast<double>(state.range(0));
  const std::vector<EstimatorInput> inputs = MakeStream(state.range(0) > 0 ? latency : 0.02);
  EstimatorConfig config;
  config.vio.enabled = state.range(0) > 0;
  StateEstimator estimator;
  estimator.Setup(config, kDt);
  const test::SyntheticWalk walk(test::WalkOptions{});
  const test::Truth x0 = walk.At(0.0);
  estimator.Reset(0.0, x0.p_WB, x0.R_WB, x0.p_BF);
  constexpr std::size_t kMaxTimed = 2000000;
  std::vector<double> all_us, vio_us, plain_us;
  all_us.reserve(kMaxTimed);
  vio_us.reserve(kMaxTimed);
  plain_us.reserve(kMaxTimed);
  Estimate out;
  std::size_t k = 0;
  for (auto _ : state) {
    if (k == inputs.size()) {
      state.PauseTiming();
      estimator.Reset(0.0, x0.p_WB, x0.R_WB, x0.p_BF);
      k = 0;
      state.ResumeTiming();
    }
    const EstimatorInput& in = inputs[k++];
    const auto start = Clock::now();
    estimator.Update(in, &out);
    const double us = std::chrono::duration<double, std::micro>(Clock::now() - start).count();
    benchmark::DoNotOptimize(out);
    if (all_us.size() < kMaxTimed) {
      all_us.push_back(us);
      (in.vio.fresh && config.vio.enabled ? vio_us : plain_us).push_back(us);
    }
  }
  state.counters["tick_us_median"] = Percentile(&all_us, 0.5);
  state.counters["tick_us_p99"] = Percentile(&all_us, 0.99);
  state.counters["vio_tick_us_median"] = Percentile(&vio_us, 0.5);
  state.counters["vio_tick_us_p99"] = Percentile(&vio_us, 0.99);
  state.counters["plain_tick_us_median"] = Percentile(&plain_us, 0.5);
  state.counters["plain_tick_us_p99"] = Percentile(&plain_us, 0.99);
}
BENCHMARK(BM_EstimatorUpdate)->Arg(0)->Arg(10)->Arg(20)->Arg(50)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace hector::estimation

HECTOR_BENCHMARK_MAIN();

// Riccati interior-point solver on the MPC's stage-wise OcpQp (SPEC sections 6 and 11,
// STYLE.md section 9).
//
//   riccati/h<N>/<standing|walking>/<nominal|pushed>: the OcpQp that ForceMpc builds
//     (mpc::BuildHorizon + mpc::BuildOcpQp on the tests' HECTOR-like scenario: h = 10 at
//     0.04 s, h = 50 at 0.03 s; walking alternates single stance every 0.2 s), solved cold
//     after SetupOcp() with tolerance 1e-9 (MpcConfig default) and the MPC's compiled stage
//     kernels (mpc::OcpStageKernels).
// Every SolveOcp() is timed on its own (thread CPU time, load-independent on a shared
// machine, and wall time) into a preallocated array; the counters cpu_median_us, cpu_p99_us,
// wall_median_us, wall_p99_us are per-solve quantiles, iterations the solver's iteration
// count. A solve that does not end kSolved stops the benchmark with SkipWithError.
// Built with the project's flags (no -march=native unless HECTOR_NATIVE=ON).
// Smoke run: riccati_bench --benchmark_min_time=0.01
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <vector>

#include "bench_context.h"
#include "hector/mpc/mpc_horizon.h"
#include "hector/mpc/sparse_qp.h"
#include "hector/qp/ocp_qp.h"
#include "hector/qp/riccati_solver.h"
#include "mpc/mpc_test_util.h"

namespace hector {
namespace {

constexpr std::size_t kMaxSamples = 1 << 18;

double ThreadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double Quantile(std::vector<double>* v, double q) {
  std::sort(v->begin(), v->end());
  const std::size_t k = static_cast<std::size_t>(std::ceil(q * v->size())) - 1;
  return (*v)[std::min(k, v->size() - 1)];
}

void BM_Riccati(benchmark::State& state, int horizon, bool walking, double push) {
  const double dt = horizon <= 10 ? 0.04 : 0.03;
  mpc::test::Scenario sc(horizon, dt, walking, push);
  sc.config.solver = mpc::MpcSolver::kRiccati;
  mpc::MpcHorizon hz;
  hz.Allocate(horizon);
  mpc::BuildHorizon(sc.params, sc.config, sc.input, &hz);
  qp::OcpDims dims;
  dims.nx.assign(horizon + 1, 0);
  dims.nu.assign(horizon + 1, 0);
  dims.ng.assign(horizon + 1, 0);
  mpc::FillOcpDims(hz, &dims);
  qp::OcpQp ocp(dims);
  mpc::BuildOcpQp(hz, &ocp);
  qp::QpOptions opt;
  opt.primal_tolerance = opt.dual_tolerance = opt.complementarity_tolerance =
      sc.config.qp_tolerance;
  // with the stage kernels the MPC compiles for its stage shapes, as ForceMpc runs it
  qp::RiccatiSolver solver(mpc::OcpStageKernels());
  solver.SetupOcp(dims, opt);
  qp::OcpSolution sol(dims);
  for (int w = 0; w < 3; ++w) solver.SolveOcp(ocp, false, &sol);  // warm up
  std::vector<double> cpu, wall;
  cpu.reserve(kMaxSamples);
  wall.reserve(kMaxSamples);
  int active = 0;
  for (int k = 0; k <= dims.N; ++k) {
    for (int i = 0; i < sol.y_u[k].size(); ++i) active += std::abs(sol.y_u[k](i)) > 1e-6;
    for (int i = 0; i < sol.y_g[k].size(); ++i) active += std::abs(sol.y_g[k](i)) > 1e-6;
  }
  for (auto _ : state) {
    const double c0 = ThreadCpuSeconds();
    const auto t0 = std::chrono::steady_clock::now();
    const qp::QpStatus status = solver.SolveOcp(ocp, false, &sol);
    const double w = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double c = ThreadCpuSeconds() - c0;
    if (cpu.size() < kMaxSamples) {
      cpu.push_back(c);
      wall.push_back(w);
    }
    if (status != qp::QpStatus::kSolved) {
      state.SkipWithError("riccati solve failed");
      break;
    }
  }
  if (cpu.empty()) return;
  state.counters["cpu_median_us"] = 1e6 * Quantile(&cpu, 0.5);
  state.counters["cpu_p99_us"] = 1e6 * Quantile(&cpu, 0.99);
  state.counters["wall_median_us"] = 1e6 * Quantile(&wall, 0.5);
  state.counters["wall_p99_us"] = 1e6 * Quantile(&wall, 0.99);
  state.counters["iterations"] = sol.info.iterations;
  state.counters["active"] = active;
}

void Register() {
  for (int h : {10, 50}) {
    for (bool walking : {false, true}) {
      for (double push : {0.0, 10.0}) {
        const std::string name = "riccati/h" + std::to_string(h) +
                                 (walking ? "/walking" : "/standing") +
                                 (push != 0.0 ? "/pushed" : "/nominal");
        benchmark::RegisterBenchmark(name.c_str(), [=](benchmark::State& s) {
          BM_Riccati(s, h, walking, push);
        })->Unit(benchmark::kMicrosecond);
      }
    }
  }
}

}  // namespace
}  // namespace hector

int main(int argc, char** argv) {
  hector::Register();
  benchmark::Initialize(&argc, argv);
  hector::bench::AddBuildContext();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

// QP solver benchmarks (SPEC sections 6 and 11, STYLE.md section 9).
//
//   hector/<family>/<mode>/<solver>: the HECTOR sample QPs (tests/data/qp, hector/). Setup()
//     once, then "cold": every Solve() with warm_start = false, cycling over the family's
//     files; "warm": Solve() with warm_start = true along the family's file sequence
//     (consecutive 300 Hz ticks, H and A change from file to file; after the last file it wraps
//     around), the qp::Solver warm-start protocol (every solver warm-starts now, riccati too).
//   maros/<problem>/<solver>: a Maros-Meszaros subset, cold ("auto" included; the whole set is
//     timed with `hector qp solve`, docs/benchmarks.md).
// Missing data is an error (the data is the repository's, unpacked at configure time).
// Every Solve() is timed on its own into a preallocated array; the counters median_us and
// p99_us are over those per-solve times (not over repetition means), iterations is the mean
// iteration count. A solve that does not end kSolved stops the benchmark with SkipWithError.
// Smoke run: qp_bench --benchmark_min_time=0.01
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench_context.h"
#include "hector/qp/qp_dump.h"
#include "hector/qp/qp_types.h"
#include "hector/qp/registry.h"

namespace hector::qp {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kMaxSamples = 1 << 20;

// per-solve wall times, preallocated so that recording never allocates
class SolveTimes {
 public:
  SolveTimes() { times_.reserve(kMaxSamples); }
  void Add(double seconds) {
    if (times_.size() < kMaxSamples) times_.push_back(seconds);
  }
  // median and p99 in microseconds into the benchmark counters
  void Report(benchmark::State& state, long long iterations) {
    if (times_.empty()) return;
    std::sort(times_.begin(), times_.end());
    auto quantile = [&](double q) {
      const std::size_t k = static_cast<std::size_t>(std::ceil(q * times_.size())) - 1;
      return times_[std::min(k, times_.size() - 1)];
    };
    state.counters["median_us"] = 1e6 * quantile(0.5);
    state.counters["p99_us"] = 1e6 * quantile(0.99);
    state.counters["iterations"] = static_cast<double>(iterations) / times_.size();
  }

 private:
  std::vector<double> times_;
};

struct Family {
  std::string name;                 // e.g. h10_walking_amp10
  std::vector<QpProblem> problems;  // in tick order
};

// groups hector/<family>_<tick>.txt by family, ticks in order
std::vector<Family> LoadHectorFamilies() {
  const fs::path dir = fs::path(HECTOR_QP_DATA_DIR) / "hector";
  std::map<std::string, std::map<std::string, fs::path>> files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string stem = entry.path().stem().string();
    if (entry.path().extension() != ".txt") continue;
    const auto cut = stem.rfind('_');
    files[stem.substr(0, cut)][stem.substr(cut + 1)] = entry.path();
  }
  std::vector<Family> out;
  for (const auto& [name, ticks] : files) {
    Family f{name, {}};
    for (const auto& [tick, path] : ticks) f.problems.push_back(ReadQpFile(path));
    out.push_back(std::move(f));
  }
  return out;
}

// solves problems[k % size] in turn, warm or cold, timing each solve
void RunSequence(benchmark::State& state, const std::string& solver_name,
                 const std::vector<QpProblem>* problems, bool warm) {
  const std::unique_ptr<Solver> solver = MakeSolver(solver_name);
  const QpDims dims = problems->front().dims();
  solver->Setup(dims, QpOptions{});
  QpSolution solution(dims);
  SolveTimes times;
  // warm-up: one pass over the sequence, also the failure check
  for (const QpProblem& p : *problems) {
    if (solver->Solve(p, warm, &solution) != QpStatus::kSolved) {
      state.SkipWithError(("solve failed: " + std::string(StatusName(solution.info.status)))
                              .c_str());
      return;
    }
  }
  std::size_t k = 0;
  long long iterations = 0;
  for (auto _ : state) {
    const QpProblem& p = (*problems)[k];
    k = k + 1 == problems->size() ? 0 : k + 1;
    const auto start = std::chrono::steady_clock::now();
    const QpStatus status = solver->Solve(p, warm, &solution);
    const auto stop = std::chrono::steady_clock::now();
    times.Add(std::chrono::duration<double>(stop - start).count());
    iterations += solution.info.iterations;
    if (status != QpStatus::kSolved) {
      state.SkipWithError(("solve failed: " + std::string(StatusName(status))).c_str());
      break;
    }
  }
  times.Report(state, iterations);
}

// Maros-Meszaros problems small enough for a benchmark run (n + m < 500)
const char* const kMarosSubset[] = {"HS35",     "HS76",     "HS118",    "ZECEVIC2", "GENHS28",
                                    "LOTSCHD",  "DUALC5",   "DUAL1",    "QPCBLEND", "QSHARE2B",
                                    "CVXQP1_S", "QPCBOEI2", "QRECIPE",   "QSC205",   "QSCAGR7"};

void RegisterAll() {
  static std::vector<Family> families = LoadHectorFamilies();
  static std::vector<std::vector<QpProblem>> maros;
  const std::vector<std::string> solvers = SolverNames();
  if (families.empty()) {
    throw std::runtime_error(std::string("no QP data in ") + HECTOR_QP_DATA_DIR +
                             "/hector (unpacked from tests/data/qp at configure time)");
  }
  for (const Family& f : families) {
    for (const bool warm : {false, true}) {
      for (const std::string& solver : solvers) {
        const std::string name =
            "hector/" + f.name + "/" + (warm ? "warm" : "cold") + "/" + solver;
        benchmark::RegisterBenchmark(name.c_str(), RunSequence, solver, &f.problems, warm)
            ->UseRealTime()
            ->Unit(benchmark::kMicrosecond);
      }
    }
  }
  const fs::path maros_dir = fs::path(HECTOR_QP_DATA_DIR) / "maros" / "qps";
  maros.reserve(std::size(kMarosSubset));
  for (const char* problem : kMarosSubset) {
    maros.push_back({ReadQpFile(maros_dir / (std::string(problem) + ".QPS"))});
    for (const std::string& solver : solvers) {
      const std::string name = "maros/" + std::string(problem) + "/" + solver;
      benchmark::RegisterBenchmark(name.c_str(), RunSequence, solver, &maros.back(), false)
          ->UseRealTime()
          ->Unit(benchmark::kMicrosecond);
    }
  }
}

}  // namespace
}  // namespace hector::qp

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  hector::qp::RegisterAll();
  benchmark::AddCustomContext("qp_solvers", [] {
    std::string s;
    for (const std::string& n : hector::qp::SolverNames()) s += (s.empty() ? "" : ",") + n;
    return s;
  }());
  hector::bench::AddBuildContext();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

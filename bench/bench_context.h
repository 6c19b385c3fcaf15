// Build context every benchmark binary reports in its header (SPEC section 6: benchmarks say
// which flags they used): the build type and compiler flags, and which compiled version of the
// Riccati solver's iteration runs on this CPU.
#pragma once

#include <benchmark/benchmark.h>

#include <string>

#include "hector/qp/riccati_solver.h"

namespace hector::bench {

inline void AddBuildContext() {
#ifdef HECTOR_BUILD_FLAGS
  benchmark::AddCustomContext("hector_flags", HECTOR_BUILD_FLAGS);
#endif
#ifdef NDEBUG
  benchmark::AddCustomContext("hector_build", "NDEBUG");
#else
  benchmark::AddCustomContext("hector_build", "debug (assertions on)");
#endif
  benchmark::AddCustomContext("riccati_simd", std::string(qp::RiccatiSolver::SimdPath()));
}

}  // namespace hector::bench

// BENCHMARK_MAIN() with the build context in the header (for binaries without own setup)
#define HECTOR_BENCHMARK_MAIN()                                       \
  int main(int argc, char** argv) {                                   \
    benchmark::Initialize(&argc, argv);                               \
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1; \
    hector::bench::AddBuildContext();                                 \
    benchmark::RunSpecifiedBenchmarks();                              \
    benchmark::Shutdown();                                            \
    return 0;                                                         \
  }

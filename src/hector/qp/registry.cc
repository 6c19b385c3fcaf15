#include "hector/qp/registry.h"

#include "hector/common/error.h"

// a solver is registered once both its header and its source exist (the qp CMakeLists compiles
// the source when present)
#if __has_include("hector/qp/dense_solver.h") && __has_include("hector/qp/dense_solver.cc")
#include "hector/qp/dense_solver.h"
#define HECTOR_QP_HAS_DENSE 1
#endif
#if __has_include("hector/qp/riccati_solver.h") && __has_include("hector/qp/riccati_solver.cc")
#include "hector/qp/riccati_solver.h"
#define HECTOR_QP_HAS_RICCATI 1
#endif

namespace hector::qp {
namespace {

struct Entry {
  std::string_view name;
  std::unique_ptr<Solver> (*make)();
};

// every solver of the project, in the order tests and benchmarks list them
constexpr Entry kSolvers[] = {
#ifdef HECTOR_QP_HAS_DENSE
    {"dense", []() -> std::unique_ptr<Solver> { return std::make_unique<DenseSolver>(); }},
#endif
#ifdef HECTOR_QP_HAS_RICCATI
    {"riccati", []() -> std::unique_ptr<Solver> { return std::make_unique<RiccatiSolver>(); }},
#endif
    {"", nullptr},  // sentinel: keeps the array non-empty
};

}  // namespace

std::unique_ptr<Solver> MakeSolver(std::string_view name) {
  for (const Entry& e : kSolvers) {
    if (e.make != nullptr && e.name == name) return e.make();
  }
  std::string known;
  for (const std::string& s : SolverNames()) known += (known.empty() ? "" : ", ") + s;
  throw ConfigError("", 0, "solver",
                    "unknown QP solver '" + std::string(name) + "' (known: " +
                        (known.empty() ? std::string("none") : known) + ")");
}

std::vector<std::string> SolverNames() {
  std::vector<std::string> names;
  for (const Entry& e : kSolvers) {
    if (e.make != nullptr) names.emplace_back(e.name);
  }
  return names;
}

}  // namespace hector::qp

#include "hector/qp/registry.h"

#include "hector/common/error.h"
#include "hector/qp/auto_solver.h"
#include "hector/qp/dense_solver.h"
#include "hector/qp/riccati_solver.h"

namespace hector::qp {
namespace {

using Kernels = std::span<const RiccatiSolver::StageKernels>;

// every solver of the project, in the order tests and benchmarks list them
constexpr SolverEntry kSolvers[] = {
    {"dense", "dual active set on the dense (condensed) QP (dense_solver.h)",
     []() -> std::unique_ptr<Solver> { return std::make_unique<DenseSolver>(); }, nullptr},
    {"riccati", "Riccati interior point on the stage-wise OCP QP (riccati_solver.h)",
     []() -> std::unique_ptr<Solver> { return std::make_unique<RiccatiSolver>(); },
     [](Kernels fixed) -> std::unique_ptr<OcpSolver> {
       return std::make_unique<RiccatiSolver>(fixed);
     }},
    {"auto", "riccati or dense by the problem's structure, the other on failure (auto_solver.h)",
     []() -> std::unique_ptr<Solver> { return std::make_unique<AutoSolver>(); },
     [](Kernels fixed) -> std::unique_ptr<OcpSolver> {
       return std::make_unique<AutoSolver>(fixed);
     }},
};

std::string KnownNames() {
  std::string known;
  for (const SolverEntry& e : kSolvers) known += (known.empty() ? "" : ", ") + std::string(e.name);
  return known;
}

}  // namespace

std::span<const SolverEntry> Solvers() { return kSolvers; }

const SolverEntry& FindSolver(std::string_view name) {
  for (const SolverEntry& e : kSolvers) {
    if (e.name == name) return e;
  }
  throw ConfigError("", 0, "solver",
                    "unknown QP solver '" + std::string(name) + "' (known: " + KnownNames() + ")");
}

std::unique_ptr<Solver> MakeSolver(std::string_view name) { return FindSolver(name).make(); }

std::unique_ptr<OcpSolver> MakeOcpSolver(std::string_view name, Kernels fixed_stages) {
  const SolverEntry& e = FindSolver(name);
  if (e.make_ocp == nullptr) {
    std::string ocp;
    for (const SolverEntry& s : kSolvers) {
      if (s.make_ocp != nullptr) ocp += (ocp.empty() ? "" : ", ") + std::string(s.name);
    }
    throw ConfigError("", 0, "solver",
                      "QP solver '" + std::string(name) +
                          "' takes dense QPs only, not the stage-wise form (those that do: " +
                          ocp + ")");
  }
  return e.make_ocp(fixed_stages);
}

std::vector<std::string> SolverNames() {
  std::vector<std::string> names;
  for (const SolverEntry& e : kSolvers) names.emplace_back(e.name);
  return names;
}

}  // namespace hector::qp

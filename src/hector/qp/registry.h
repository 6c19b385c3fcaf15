// The project's QP solvers by name (STYLE.md section 10: a new solver registers here), the one
// place that knows every solver class. Callers (the MPC, `hector qp solve`, tests, benchmarks)
// create solvers through it.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "hector/qp/ocp_qp.h"
#include "hector/qp/qp_types.h"
#include "hector/qp/riccati_solver.h"

namespace hector::qp {

/// One registered solver.
struct SolverEntry {
  std::string_view name;     // "dense", "riccati", "auto"
  std::string_view summary;  // one line for --help
  /// Creates it for dense QPs (qp::Solver), not yet set up.
  std::unique_ptr<Solver> (*make)();
  /// Creates it for the stage-wise form (qp::OcpSolver), not yet set up; nullptr when the solver
  /// takes dense QPs only. fixed_stages are Riccati stage kernels the caller compiled for its
  /// stage shapes (riccati_kernels.h; may be empty), used by the solvers that run the Riccati
  /// recursion.
  std::unique_ptr<OcpSolver> (*make_ocp)(std::span<const RiccatiSolver::StageKernels> fixed_stages);
};

/// Every registered solver, in the order tests and benchmarks list them.
std::span<const SolverEntry> Solvers();

/// The entry registered as name. Throws hector::ConfigError (key "solver") naming the known
/// solvers if there is none.
const SolverEntry& FindSolver(std::string_view name);

/// Creates the solver registered as `name` for dense QPs, not yet set up (FindSolver(name).make).
/// Throws hector::ConfigError naming the known solvers if `name` is unknown.
std::unique_ptr<Solver> MakeSolver(std::string_view name);

/// Creates the solver registered as `name` for the stage-wise form, not yet set up. Throws
/// hector::ConfigError if `name` is unknown or takes dense QPs only.
std::unique_ptr<OcpSolver> MakeOcpSolver(
    std::string_view name, std::span<const RiccatiSolver::StageKernels> fixed_stages = {});

/// Names of every registered solver, in registration order.
std::vector<std::string> SolverNames();

}  // namespace hector::qp

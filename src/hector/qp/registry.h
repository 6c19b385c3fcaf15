// The project's QP solvers by name (STYLE.md section 10: a new solver registers here).
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "hector/qp/qp_types.h"

namespace hector::qp {

/// Creates the solver registered as `name` ("dense", "riccati", ...), not yet set up.
/// Throws hector::ConfigError naming the known solvers if `name` is unknown.
std::unique_ptr<Solver> MakeSolver(std::string_view name);

/// Names of every registered solver, in registration order.
std::vector<std::string> SolverNames();

}  // namespace hector::qp

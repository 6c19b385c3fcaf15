// `hector qp solve FILE... [--solver NAME] [--reps N] [--json]` (SPEC sections 6 and 12).
#pragma once

namespace CLI {
class App;
}

namespace hector::app {

/// Adds the `qp` subcommand (with `qp solve`) to app. `qp solve` reads each FILE (QPS or the
/// dump format, told from the content), solves it with the named solver (default "dense") and
/// prints status, objective (including the QPS constant), scaled primal/dual residuals
/// (qp::ComputeKkt), iterations and solve time. solve_time_s is the median of --reps (default
/// 20) cold Solve() calls after one Setup(). --json prints one object per line with the keys
/// name, status, objective, primal_residual, dual_residual, iterations, solve_time_s.
/// Sets exit code 1 if any solve does not end "solved"; bad files and unknown solvers throw
/// hector::ConfigError (exit 2).
void AddQpCommand(CLI::App* app);

}  // namespace hector::app

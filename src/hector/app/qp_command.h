// `hector qp solve FILE... [--solver NAME] [--reps N] [--max-iterations N] [--json]` (SPEC
// sections 6 and 12).
#pragma once

namespace CLI {
class App;
}

namespace hector::app {

/// Adds the `qp` subcommand (with `qp solve`) to app. `qp solve` reads each FILE (QPS, the dense
/// dump or the OCP dump, told from the content; qp/qp_dump.h, docs/qp_formats.md), solves it
/// with the named solver of qp/registry.h (default "auto": riccati or dense by the problem's
/// structure, the other one when the first fails) and prints status, the solver that produced
/// the answer, objective (including the file's constant), scaled primal/dual residuals
/// (qp::ComputeKkt on the dense form), iterations and solve time. An OCP dump goes to solvers of
/// the stage-wise form as it is (with the MPC's compiled stage kernels, mpc/sparse_qp.h) and to
/// the others as its dense form (qp/ocp_qp.h OcpToQp). solve_time_s is the median of --reps
/// (default 20) cold solves after one setup, at tolerances 1e-9 and --max-iterations (default 0:
/// each solver's own limit). --json prints one object per line with the keys
/// name, format, solver, status, objective, primal_residual, dual_residual, iterations,
/// solve_time_s. Sets exit code 1 if any solve does not end "solved"; bad files and unknown
/// solvers throw hector::ConfigError (exit 2).
void AddQpCommand(CLI::App* app);

}  // namespace hector::app

// "auto": the dense dual active-set solver and the Riccati interior point behind one solver, for
// callers that do not know which fits their problems (the default of `hector qp solve`). On the
// Maros-Meszaros set each of the two fails where the other succeeds (docs/qp_formats.md,
// docs/benchmarks.md), so auto picks one by the problem's structure and size and falls back to
// the other when the first fails.
//
// Choice:
//   - a stage-wise OCP with N >= 1 (SolveOcp): riccati first, its cost is linear in N; dense
//     second, on the OCP's dense form (ocp_qp.h OcpToQp);
//   - a dense QP (Solve, or SolveOcp with N = 0): riccati first when more than half of the
//     variables have no curvature (H_ii = 0: a linear program with a quadratic part, as most of
//     the Maros-Meszaros Q* problems; there the dense solver's proximal loop changes its working
//     set hundreds of times and may end at its iteration limit, while the interior point takes
//     20-40 iterations), dense first otherwise (it solves small and strictly convex problems
//     exactly and fastest).
// Fallback: a first solve that ends kMaxIterations or kNumericalError (a solver failure) is
// repeated by the other solver, cold. kSolved, kPrimalInfeasible, kDualInfeasible and
// kNonConvex are answers about the problem and are returned as they are. When both fail, the
// result with the smaller scaled residual (max of info's primal, dual and complementarity) is
// returned. info.solver names the solver whose result is returned, info.iterations are that
// solver's and info.solve_time_s covers both; attempts() lists what ran.
//
// Warm start (qp::Solver protocol): the warm-start point lives in the sub-solver that solved
// last (the other one is reset), or in both after SetWarmStart(); a warm solve runs that
// sub-solver first, warm, and falls back as above.
//
// Memory: Setup() / SetupOcp() set up both sub-solvers (and the OCP's dense form); no heap in a
// solve afterwards.
#pragma once

#include <array>
#include <span>
#include <string_view>

#include "hector/qp/dense_solver.h"
#include "hector/qp/ocp_qp.h"
#include "hector/qp/qp_types.h"
#include "hector/qp/riccati_solver.h"

namespace hector::qp {

/// What one sub-solver of AutoSolver did in the last solve.
struct AutoAttempt {
  std::string_view solver;  // "dense" or "riccati"
  QpStatus status = QpStatus::kNotSetUp;
  int iterations = 0;
  double solve_time_s = 0.0;
};

/// The "auto" solver (file comment); name() is "auto".
class AutoSolver : public OcpSolver {
 public:
  AutoSolver() = default;
  /// fixed_stages: Riccati stage kernels for the riccati sub-solver (riccati_kernels.h).
  explicit AutoSolver(std::span<const RiccatiSolver::StageKernels> fixed_stages);

  std::string_view name() const override { return "auto"; }
  /// Sets up both sub-solvers for dense QPs of dims.
  void Setup(const QpDims& dims, const QpOptions& options) override;
  /// Solves p by the rule and fallback of the file comment.
  QpStatus Solve(const QpProblem& p, bool warm_start, QpSolution* solution) override;
  /// Seeds both sub-solvers with guess.
  void SetWarmStart(const QpSolution& guess) override;
  /// Clears both sub-solvers' warm-start points.
  void Reset() override;

  /// Sets up riccati for OCPs of dims and dense for their dense form.
  void SetupOcp(const OcpDims& dims, const QpOptions& options) override;
  /// Solves qp by the rule and fallback of the file comment (dense on OcpToQp(qp)).
  QpStatus SolveOcp(const OcpQp& qp, bool warm_start, OcpSolution* solution) override;
  /// Seeds riccati with guess and dense with its dense form.
  void SetOcpWarmStart(const OcpSolution& guess) override;

  /// The sub-solver runs of the last solve, in order (one or two).
  std::span<const AutoAttempt> attempts() const {
    return std::span<const AutoAttempt>(attempts_.data(), num_attempts_);
  }

  /// True when the rule above runs riccati first on a dense QP with Hessian H (more than half
  /// of the diagonal exactly zero).
  static bool PrefersInteriorPoint(const Eigen::MatrixXd& H);

 private:
  enum Which { kNone = -1, kDense = 0, kRiccati = 1, kBoth = 2 };
  // order of the sub-solvers for a warm or cold solve whose rule says `first`
  Which FirstToRun(Which rule_first, bool warm) const;
  void Record(std::string_view solver, const SolveInfo& info);
  // after a solve that returned `status` from `winner`: which sub-solver keeps the warm point
  void KeepWarmPoint(QpStatus status, Which winner);

  DenseSolver dense_;
  RiccatiSolver riccati_;
  QpDims dims_;
  bool ocp_setup_ = false;
  Which warm_owner_ = kNone;
  // scratch for the second attempt (dense QPs) and the OCP's dense form
  QpSolution second_;
  QpProblem ocp_dense_;
  QpSolution ocp_dense_solution_;
  OcpSolution ocp_second_;
  std::array<AutoAttempt, 2> attempts_{};
  int num_attempts_ = 0;
};

}  // namespace hector::qp

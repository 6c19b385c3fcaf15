// QP problem, options, solution and status types shared by every solver (SPEC section 6).
//
// Problem (qpOASES form):
//   min 1/2 x' H x + g' x   s.t.  lb <= x <= ub,  lbA <= A x <= ubA
// H is n x n symmetric positive semidefinite (only the full matrix is read), A is m x n,
// equalities are rows with lbA == ubA, infinite bounds are +-kInf (or beyond +-1e20).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string_view>

namespace hector::qp {

/// Bounds at or beyond this magnitude are infinite (SPEC section 6 dump format uses 1e20).
inline constexpr double kInf = 1e20;

/// Sizes of a dense QP: n variables, m general constraint rows.
struct QpDims {
  int n = 0;
  int m = 0;
  bool operator==(const QpDims&) const = default;
};

/// Dense QP data. Matrices are column-major Eigen (row-major only in files).
struct QpProblem {
  Eigen::MatrixXd H;   // n x n, symmetric PSD
  Eigen::VectorXd g;   // n
  Eigen::MatrixXd A;   // m x n
  Eigen::VectorXd lb;  // n
  Eigen::VectorXd ub;  // n
  Eigen::VectorXd lbA; // m
  Eigen::VectorXd ubA; // m
  double objective_constant = 0.0;  // added to the reported objective (QPS c0)

  QpProblem() = default;
  /// Allocates all fields for dims with H = 0, g = 0, A = 0 and infinite bounds.
  explicit QpProblem(const QpDims& dims);
  QpDims dims() const { return {static_cast<int>(g.size()), static_cast<int>(A.rows())}; }
};

/// Outcome of a solve (STYLE.md section 7).
enum class QpStatus {
  kSolved = 0,
  kMaxIterations,
  kPrimalInfeasible,
  kDualInfeasible,  // unbounded below
  kNonConvex,
  kNumericalError,
  kNotSetUp,
};

/// snake_case name of a status, as printed by `hector qp solve --json` ("solved", ...).
std::string_view StatusName(QpStatus status);

/// Tolerances and limits. Residuals are scaled as in ComputeKkt() below.
struct QpOptions {
  double primal_tolerance = 1e-9;       // scaled primal residual at "solved"
  double dual_tolerance = 1e-9;         // scaled dual residual at "solved"
  double complementarity_tolerance = 1e-9;
  int max_iterations = 1000;            // iterations a solve may take; one that needs more
                                        // ends kMaxIterations (0 = solver default)
  bool verbose = false;
};

/// Per-solve report.
struct SolveInfo {
  QpStatus status = QpStatus::kNotSetUp;
  std::string_view solver;         // registered name of the solver that produced this result
                                   // ("dense", "riccati"; what "auto" picked), static storage
  int iterations = 0;
  double primal_residual = 0.0;    // scaled, see ComputeKkt
  double dual_residual = 0.0;      // scaled
  double complementarity = 0.0;    // scaled
  double objective = 0.0;          // 1/2 x'Hx + g'x + objective_constant
  double solve_time_s = 0.0;       // wall time of this Solve() call
};

/// Primal-dual solution. Multiplier sign convention (one multiplier per bound pair):
///   H x + g + y_bound + A' y_constraint = 0,
///   y_bound(i) < 0 when x(i) sits at lb(i), > 0 at ub(i), 0 when inactive; same for rows.
/// Never holds NaN: on failure x is the best finite iterate (or 0).
struct QpSolution {
  Eigen::VectorXd x;              // n
  Eigen::VectorXd y_bound;        // n
  Eigen::VectorXd y_constraint;   // m
  SolveInfo info;

  QpSolution() = default;
  explicit QpSolution(const QpDims& dims) { Resize(dims); }
  void Resize(const QpDims& dims);
};

/// Scaled KKT measures of (x, y) for problem p (used by every solver and every test):
///   primal = max violation of bounds and rows / max(1, max |finite bound|, max |A x|)
///   dual   = ||H x + g + y_bound + A' y_constraint||_inf / max(1, ||Hx||, ||g||, ||A'y||)
///   compl  = max_i |y_i| * dist(x_i, bound it claims) / max(1, |y_i|...) (sign-consistent)
/// Also reports sign violations of the multipliers as part of `dual`.
struct KktResiduals {
  double primal = 0.0;
  double dual = 0.0;
  double complementarity = 0.0;
};
KktResiduals ComputeKkt(const QpProblem& p, const QpSolution& s);

/// Objective 1/2 x'Hx + g'x + objective_constant.
double Objective(const QpProblem& p, const Eigen::VectorXd& x);

/// Common interface of the project's QP solvers (STYLE.md section 10) and their one warm-start
/// protocol. Setup() allocates for the given dims; Solve() and SetWarmStart() never touch the
/// heap afterwards.
///
/// Warm start. A solver keeps at most one warm-start point, in its own form (the dense solver's
/// working set and x, the interior point's primal-dual iterate):
///   - every Solve() that ends kSolved makes its solution the warm-start point;
///   - SetWarmStart(guess) makes an external primal-dual point the warm-start point (a caller
///     that keeps several solver instances, one per problem shape, carries a solution across
///     them this way);
///   - Setup(), Reset() and a Solve() that ends in any other status clear it.
/// Solve(p, warm_start = true, ...) starts from the warm-start point if there is one, even when
/// H and A changed since, and cold otherwise; Solve(p, warm_start = false, ...) starts cold, and
/// a cold solve's result depends on p and the options only, never on what was solved or seeded
/// before. A warm solve meets the same tolerances and reports the same statuses as a cold one
/// (a solver may repeat a failed warm solve cold; SolveInfo::iterations then counts both).
class Solver {
 public:
  virtual ~Solver() = default;
  virtual std::string_view name() const = 0;
  /// Allocates the workspace for problems of size dims. May be called again to resize. Clears
  /// the warm-start point.
  virtual void Setup(const QpDims& dims, const QpOptions& options) = 0;
  /// Solves p (dims must match Setup), warm or cold as the class comment says. solution must be
  /// sized for dims (QpSolution(dims)); it is filled, never with NaN, and info.solver names the
  /// solver that produced it. Returns solution->info.status.
  virtual QpStatus Solve(const QpProblem& p, bool warm_start, QpSolution* solution) = 0;
  /// Makes guess the warm-start point of the next warm Solve(): x, and the multipliers y_bound
  /// and y_constraint in the QpSolution sign convention (y < 0 at a lower bound, y > 0 at an
  /// upper bound, 0 inactive), sized for the dims of Setup(). Non-finite entries count as 0.
  virtual void SetWarmStart(const QpSolution& guess) = 0;
  /// Clears the warm-start point.
  virtual void Reset() = 0;
};

}  // namespace hector::qp

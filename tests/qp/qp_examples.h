// QP test problems for the shared solver suite (STYLE.md section 9, as DR's
// quadratic_program_examples): random feasible QPs of MPC sizes with a known KKT point, and the
// infeasible, unbounded, non-convex and degenerate cases. Every generator takes a seed and uses
// a local RNG.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "hector/qp/qp_types.h"

namespace hector::qp::test {

/// A problem with what a solver must report for it.
struct QpExample {
  std::string name;
  QpProblem problem;
  QpStatus expected = QpStatus::kSolved;
  /// Optimal point and value (when expected == kSolved). x_star is the unique minimizer only
  /// if x_unique; otherwise only f_star is unique.
  Eigen::VectorXd x_star;
  double f_star = 0.0;
  bool x_unique = false;
};

/// Parameters of RandomFeasibleQp().
struct RandomQpSpec {
  int n = 12;                       // variables
  int m = 24;                       // general rows
  int num_equalities = 0;           // the first rows are equalities (lbA == ubA)
  double active_probability = 0.25; // chance that a bound or inequality row is active at x*
  double infinite_probability = 0.3;  // chance that an inactive side is infinite
  int hessian_rank = -1;            // < n: H = M M' is only semidefinite with this rank
  double row_scale_decades = 1.0;   // rows are scaled by 10^U(-d, d)
  unsigned seed = 1;
};

/// Random convex QP whose KKT point (x*, y*) is built first: active constraints get strictly
/// signed multipliers, inactive ones slack, and g = -(H x* + y_bound + A' y_constraint). With a
/// positive definite H, x* is the unique minimizer. At most 0.7 n constraints are active.
QpExample RandomFeasibleQp(const RandomQpSpec& spec);

/// Random equality-constrained QP (no bounds, all rows equalities, m < n, H positive definite).
QpExample EqualityOnlyQp(int n, int m, unsigned seed);

/// Problems whose constraints contradict each other: rows (x1 + x2 >= 2, x1 + x2 <= 1), rows
/// against bounds (sum x >= n + 1 with x in [0, 1]), and inconsistent equalities.
std::vector<QpExample> InfeasibleExamples();

/// Problems unbounded below (dual infeasible): a PSD H with a zero-curvature direction along
/// which g decreases and nothing bounds x, and an unbounded LP (H = 0).
std::vector<QpExample> UnboundedExamples();

/// Problems with an indefinite H (on a bounded box, so only convexity is wrong).
std::vector<QpExample> NonConvexExamples();

/// Degenerate but solvable problems with a known optimum: duplicate active rows, linearly
/// dependent equalities, all-zero rows with right-hand sides +-1e-17 (LIPMWALK: "0 <= h", h
/// about -1e-17, must count as feasible), weakly active constraints (zero multiplier), and
/// fixed variables (lb == ub).
std::vector<QpExample> DegenerateExamples();

/// A sequence of problems around `base` with H, A and g perturbed by `relative` each step (H
/// stays positive definite), as consecutive MPC ticks. Finite row bounds move with A so that
/// `feasible_point` (e.g. the base's x*) keeps its slacks: every problem stays feasible.
std::vector<QpProblem> PerturbedSequence(const QpProblem& base, int steps, double relative,
                                         unsigned seed, const Eigen::VectorXd& feasible_point);

}  // namespace hector::qp::test

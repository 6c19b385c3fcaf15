#include "hector/qp/auto_solver.h"

#include <algorithm>
#include <chrono>

namespace hector::qp {

namespace {

// a solver failure: the other solver gets the problem (the other statuses are answers)
bool IsFailure(QpStatus status) {
  return status == QpStatus::kMaxIterations || status == QpStatus::kNumericalError;
}

// the worst scaled residual a solve reports
double WorstResidual(const SolveInfo& info) {
  return std::max({info.primal_residual, info.dual_residual, info.complementarity});
}

// the second attempt's result replaces the first's when it solved, or gave an answer where the
// first failed, or failed with a smaller residual
bool SecondIsBetter(QpStatus second, const SolveInfo& second_info, const SolveInfo& first_info) {
  if (!IsFailure(second)) return true;
  return WorstResidual(second_info) < WorstResidual(first_info);
}

// more than half of the n diagonal entries diag(i) exactly zero
template <class Diagonal>
bool MostlyLinear(const Diagonal& diag, int n) {
  int zero = 0;
  for (int i = 0; i < n; ++i) zero += diag(i) == 0.0;
  return n > 0 && 2 * zero > n;
}

double Seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

AutoSolver::AutoSolver(std::span<const RiccatiSolver::StageKernels> fixed_stages)
    : riccati_(fixed_stages) {}

bool AutoSolver::PrefersInteriorPoint(const Eigen::MatrixXd& H) {
  return MostlyLinear(H.diagonal(), static_cast<int>(H.rows()));
}

void AutoSolver::Setup(const QpDims& dims, const QpOptions& options) {
  dense_.Setup(dims, options);
  riccati_.Setup(dims, options);
  second_ = QpSolution(dims);
  dims_ = dims;
  ocp_setup_ = false;
  warm_owner_ = kNone;
  num_attempts_ = 0;
}

void AutoSolver::SetupOcp(const OcpDims& dims, const QpOptions& options) {
  riccati_.SetupOcp(dims, options);
  const QpDims dense_dims = DenseFormDims(dims);
  dense_.Setup(dense_dims, options);
  ocp_dense_ = QpProblem(dense_dims);
  ocp_dense_solution_ = QpSolution(dense_dims);
  ocp_second_ = OcpSolution(dims);
  dims_ = dense_dims;
  ocp_setup_ = true;
  warm_owner_ = kNone;
  num_attempts_ = 0;
}

AutoSolver::Which AutoSolver::FirstToRun(Which rule_first, bool warm) const {
  // a warm solve continues with the sub-solver that holds the warm-start point
  if (warm && (warm_owner_ == kDense || warm_owner_ == kRiccati)) return warm_owner_;
  return rule_first;
}

void AutoSolver::Record(std::string_view solver, const SolveInfo& info) {
  AutoAttempt& a = attempts_[static_cast<std::size_t>(num_attempts_++)];
  a.solver = solver;
  a.status = info.status;
  a.iterations = info.iterations;
  a.solve_time_s = info.solve_time_s;
}

void AutoSolver::KeepWarmPoint(QpStatus status, Which winner) {
  // one warm-start point: the winner's after a solved call, none otherwise
  if (status == QpStatus::kSolved) {
    warm_owner_ = winner;
    if (winner == kDense) {
      riccati_.Reset();
    } else {
      dense_.Reset();
    }
  } else {
    Reset();
  }
}

void AutoSolver::Reset() {
  dense_.Reset();
  riccati_.Reset();
  warm_owner_ = kNone;
}

void AutoSolver::SetWarmStart(const QpSolution& guess) {
  dense_.SetWarmStart(guess);
  riccati_.SetWarmStart(guess);
  warm_owner_ = kBoth;
}

void AutoSolver::SetOcpWarmStart(const OcpSolution& guess) {
  riccati_.SetOcpWarmStart(guess);
  OcpSolutionToQp(guess, &ocp_dense_solution_);
  dense_.SetWarmStart(ocp_dense_solution_);
  warm_owner_ = kBoth;
}

QpStatus AutoSolver::Solve(const QpProblem& p, bool warm_start, QpSolution* solution) {
  const auto t0 = std::chrono::steady_clock::now();
  num_attempts_ = 0;
  if (ocp_setup_ || !(p.dims() == dims_)) {
    solution->info = SolveInfo{};
    solution->info.status = QpStatus::kNotSetUp;
    solution->info.solver = name();
    Reset();
    return QpStatus::kNotSetUp;
  }
  const Which first = FirstToRun(PrefersInteriorPoint(p.H) ? kRiccati : kDense, warm_start);
  Solver& a = first == kDense ? static_cast<Solver&>(dense_) : riccati_;
  Solver& b = first == kDense ? static_cast<Solver&>(riccati_) : dense_;
  const bool warm = warm_start && (warm_owner_ == first || warm_owner_ == kBoth);
  QpStatus status = a.Solve(p, warm, solution);
  Record(a.name(), solution->info);
  Which winner = first;
  if (IsFailure(status)) {
    const QpStatus second = b.Solve(p, false, &second_);
    Record(b.name(), second_.info);
    if (SecondIsBetter(second, second_.info, solution->info)) {
      solution->x = second_.x;
      solution->y_bound = second_.y_bound;
      solution->y_constraint = second_.y_constraint;
      solution->info = second_.info;
      status = second;
      winner = first == kDense ? kRiccati : kDense;
    }
  }
  KeepWarmPoint(status, winner);
  solution->info.solve_time_s = Seconds(t0);
  return status;
}

QpStatus AutoSolver::SolveOcp(const OcpQp& qp, bool warm_start, OcpSolution* solution) {
  const auto t0 = std::chrono::steady_clock::now();
  num_attempts_ = 0;
  if (!ocp_setup_ || !(qp.dims == riccati_.ocp_dims())) {
    solution->info = SolveInfo{};
    solution->info.status = QpStatus::kNotSetUp;
    solution->info.solver = name();
    Reset();
    return QpStatus::kNotSetUp;
  }
  // a single stage is a dense QP: the dense rule on its Hessian [R S; S' Q]
  Which rule = kRiccati;
  if (qp.dims.N == 0) {
    const OcpStage& s = qp.stages[0];
    const int nu = qp.dims.nu[0], nx = qp.dims.nx[0];
    int zero = 0;
    for (int i = 0; i < nu; ++i) zero += s.R(i, i) == 0.0;
    for (int i = 0; i < nx; ++i) zero += s.Q(i, i) == 0.0;
    rule = nu + nx > 0 && 2 * zero > nu + nx ? kRiccati : kDense;
  }
  const Which first = FirstToRun(rule, warm_start);
  const bool warm = warm_start && (warm_owner_ == first || warm_owner_ == kBoth);
  // dense attempts run on the OCP's dense form
  auto solve_dense = [&](bool warm_dense, OcpSolution* out) {
    OcpToQp(qp, &ocp_dense_);
    const QpStatus status = dense_.Solve(ocp_dense_, warm_dense, &ocp_dense_solution_);
    QpSolutionToOcp(ocp_dense_solution_, out);
    Record(dense_.name(), out->info);
    return status;
  };
  auto solve_riccati = [&](bool warm_riccati, OcpSolution* out) {
    const QpStatus status = riccati_.SolveOcp(qp, warm_riccati, out);
    Record(riccati_.name(), out->info);
    return status;
  };
  QpStatus status = first == kDense ? solve_dense(warm, solution) : solve_riccati(warm, solution);
  Which winner = first;
  if (IsFailure(status)) {
    const QpStatus second = first == kDense ? solve_riccati(false, &ocp_second_)
                                            : solve_dense(false, &ocp_second_);
    if (SecondIsBetter(second, ocp_second_.info, solution->info)) {
      *solution = ocp_second_;
      status = second;
      winner = first == kDense ? kRiccati : kDense;
    }
  }
  KeepWarmPoint(status, winner);
  solution->info.solve_time_s = Seconds(t0);
  return status;
}

}  // namespace hector::qp

#include "hector/qp/qp_types.h"

#include <algorithm>
#include <cmath>

namespace hector::qp {

QpProblem::QpProblem(const QpDims& d)
    : H(Eigen::MatrixXd::Zero(d.n, d.n)),
      g(Eigen::VectorXd::Zero(d.n)),
      A(Eigen::MatrixXd::Zero(d.m, d.n)),
      lb(Eigen::VectorXd::Constant(d.n, -kInf)),
      ub(Eigen::VectorXd::Constant(d.n, kInf)),
      lbA(Eigen::VectorXd::Constant(d.m, -kInf)),
      ubA(Eigen::VectorXd::Constant(d.m, kInf)) {}

void QpSolution::Resize(const QpDims& d) {
  x = Eigen::VectorXd::Zero(d.n);
  y_bound = Eigen::VectorXd::Zero(d.n);
  y_constraint = Eigen::VectorXd::Zero(d.m);
}

std::string_view StatusName(QpStatus s) {
  switch (s) {
    case QpStatus::kSolved: return "solved";
    case QpStatus::kMaxIterations: return "max_iterations";
    case QpStatus::kPrimalInfeasible: return "primal_infeasible";
    case QpStatus::kDualInfeasible: return "dual_infeasible";
    case QpStatus::kNonConvex: return "non_convex";
    case QpStatus::kNumericalError: return "numerical_error";
    case QpStatus::kNotSetUp: return "not_set_up";
  }
  return "unknown";
}

double Objective(const QpProblem& p, const Eigen::VectorXd& x) {
  return 0.5 * x.dot(p.H * x) + p.g.dot(x) + p.objective_constant;
}

namespace {

bool Finite(double b) { return std::abs(b) < kInf; }

// Violation of lo <= v <= hi, and complementarity of multiplier y with that pair.
void Accumulate(double v, double lo, double hi, double y, double* viol, double* compl_,
                double* sign_err) {
  if (Finite(lo)) *viol = std::max(*viol, lo - v);
  if (Finite(hi)) *viol = std::max(*viol, v - hi);
  if (y < 0) {  // claims lower bound active
    if (!Finite(lo)) *sign_err = std::max(*sign_err, -y);
    else *compl_ = std::max(*compl_, -y * std::abs(v - lo));
  } else if (y > 0) {
    if (!Finite(hi)) *sign_err = std::max(*sign_err, y);
    else *compl_ = std::max(*compl_, y * std::abs(hi - v));
  }
}

}  // namespace

KktResiduals ComputeKkt(const QpProblem& p, const QpSolution& s) {
  const int n = static_cast<int>(p.g.size());
  const int m = static_cast<int>(p.A.rows());
  const Eigen::VectorXd Hx = p.H * s.x;
  const Eigen::VectorXd Ax = p.A * s.x;
  const Eigen::VectorXd Aty = p.A.transpose() * s.y_constraint;
  const Eigen::VectorXd r = Hx + p.g + s.y_bound + Aty;

  double viol = 0.0, compl_ = 0.0, sign_err = 0.0, bound_scale = 1.0;
  for (int i = 0; i < n; ++i) {
    Accumulate(s.x(i), p.lb(i), p.ub(i), s.y_bound(i), &viol, &compl_, &sign_err);
    if (Finite(p.lb(i))) bound_scale = std::max(bound_scale, std::abs(p.lb(i)));
    if (Finite(p.ub(i))) bound_scale = std::max(bound_scale, std::abs(p.ub(i)));
  }
  for (int j = 0; j < m; ++j) {
    Accumulate(Ax(j), p.lbA(j), p.ubA(j), s.y_constraint(j), &viol, &compl_, &sign_err);
    if (Finite(p.lbA(j))) bound_scale = std::max(bound_scale, std::abs(p.lbA(j)));
    if (Finite(p.ubA(j))) bound_scale = std::max(bound_scale, std::abs(p.ubA(j)));
  }
  const double ax_scale = m > 0 ? Ax.lpNorm<Eigen::Infinity>() : 0.0;
  const double x_scale = n > 0 ? s.x.lpNorm<Eigen::Infinity>() : 0.0;
  const double primal_scale = std::max({bound_scale, ax_scale, x_scale});
  const double dual_scale = std::max(
      {1.0, n > 0 ? Hx.lpNorm<Eigen::Infinity>() : 0.0, n > 0 ? p.g.lpNorm<Eigen::Infinity>() : 0.0,
       n > 0 ? Aty.lpNorm<Eigen::Infinity>() : 0.0, n > 0 ? s.y_bound.lpNorm<Eigen::Infinity>() : 0.0});
  KktResiduals k;
  k.primal = viol / primal_scale;
  k.dual = (std::max(n > 0 ? r.lpNorm<Eigen::Infinity>() : 0.0, sign_err)) / dual_scale;
  k.complementarity = compl_ / (primal_scale * dual_scale);
  return k;
}

}  // namespace hector::qp

#include "hector/qp/ocp_qp.h"

#include "hector/common/error.h"

namespace hector::qp {

int OcpDims::num_variables() const {
  int total = 0;
  for (int k = 0; k <= N; ++k) total += nx[k] + nu[k];
  return total;
}

OcpQp::OcpQp(const OcpDims& d) : dims(d), stages(d.N + 1) {
  HECTOR_DEMAND(static_cast<int>(d.nx.size()) == d.N + 1);
  HECTOR_DEMAND(static_cast<int>(d.nu.size()) == d.N + 1);
  HECTOR_DEMAND(static_cast<int>(d.ng.size()) == d.N + 1);
  for (int k = 0; k <= d.N; ++k) {
    OcpStage& s = stages[k];
    const int nx = d.nx[k], nu = d.nu[k], ng = d.ng[k];
    const int nx1 = k < d.N ? d.nx[k + 1] : 0;
    s.A = Eigen::MatrixXd::Zero(nx1, nx);
    s.B = Eigen::MatrixXd::Zero(nx1, nu);
    s.b = Eigen::VectorXd::Zero(nx1);
    s.Q = Eigen::MatrixXd::Zero(nx, nx);
    s.S = Eigen::MatrixXd::Zero(nu, nx);
    s.R = Eigen::MatrixXd::Zero(nu, nu);
    s.q = Eigen::VectorXd::Zero(nx);
    s.r = Eigen::VectorXd::Zero(nu);
    s.lbx = Eigen::VectorXd::Constant(nx, -kInf);
    s.ubx = Eigen::VectorXd::Constant(nx, kInf);
    s.lbu = Eigen::VectorXd::Constant(nu, -kInf);
    s.ubu = Eigen::VectorXd::Constant(nu, kInf);
    s.C = Eigen::MatrixXd::Zero(ng, nx);
    s.D = Eigen::MatrixXd::Zero(ng, nu);
    s.lg = Eigen::VectorXd::Constant(ng, -kInf);
    s.ug = Eigen::VectorXd::Constant(ng, kInf);
  }
}

OcpSolution::OcpSolution(const OcpDims& d)
    : x(d.N + 1), u(d.N + 1), pi(d.N + 1), y_x(d.N + 1), y_u(d.N + 1), y_g(d.N + 1) {
  for (int k = 0; k <= d.N; ++k) {
    x[k] = Eigen::VectorXd::Zero(d.nx[k]);
    u[k] = Eigen::VectorXd::Zero(d.nu[k]);
    pi[k] = Eigen::VectorXd::Zero(k < d.N ? d.nx[k + 1] : 0);
    y_x[k] = Eigen::VectorXd::Zero(d.nx[k]);
    y_u[k] = Eigen::VectorXd::Zero(d.nu[k]);
    y_g[k] = Eigen::VectorXd::Zero(d.ng[k]);
  }
}

QpDims DenseFormDims(const OcpDims& d) {
  QpDims out;
  for (int k = 0; k <= d.N; ++k) {
    out.n += d.nu[k] + d.nx[k];
    out.m += d.ng[k] + (k < d.N ? d.nx[k + 1] : 0);
  }
  return out;
}

void OcpToQp(const OcpQp& ocp, QpProblem* p) {
  const OcpDims& d = ocp.dims;
  HECTOR_DEMAND(p->dims() == DenseFormDims(d));
  p->H.setZero();
  p->A.setZero();
  p->objective_constant = ocp.objective_constant;
  int oz = 0, row = 0;
  for (int k = 0; k <= d.N; ++k) {
    const OcpStage& s = ocp.stages[k];
    const int nu = d.nu[k], nx = d.nx[k], ng = d.ng[k];
    // cost [R S; S' Q] over [u_k; x_k]
    p->H.block(oz, oz, nu, nu) = s.R;
    p->H.block(oz, oz + nu, nu, nx) = s.S;
    p->H.block(oz + nu, oz, nx, nu) = s.S.transpose();
    p->H.block(oz + nu, oz + nu, nx, nx) = s.Q;
    p->g.segment(oz, nu) = s.r;
    p->g.segment(oz + nu, nx) = s.q;
    p->lb.segment(oz, nu) = s.lbu;
    p->ub.segment(oz, nu) = s.ubu;
    p->lb.segment(oz + nu, nx) = s.lbx;
    p->ub.segment(oz + nu, nx) = s.ubx;
    // general rows C x + D u
    p->A.block(row, oz, ng, nu) = s.D;
    p->A.block(row, oz + nu, ng, nx) = s.C;
    p->lbA.segment(row, ng) = s.lg;
    p->ubA.segment(row, ng) = s.ug;
    row += ng;
    // dynamics rows A x_k + B u_k - x_{k+1} = -b_k
    if (k < d.N) {
      const int nx1 = d.nx[k + 1];
      const int ox1 = oz + nu + nx + d.nu[k + 1];
      p->A.block(row, oz, nx1, nu) = s.B;
      p->A.block(row, oz + nu, nx1, nx) = s.A;
      p->A.block(row, ox1, nx1, nx1).diagonal().setConstant(-1.0);
      p->lbA.segment(row, nx1) = -s.b;
      p->ubA.segment(row, nx1) = -s.b;
      row += nx1;
    }
    oz += nu + nx;
  }
}

QpProblem OcpToQp(const OcpQp& ocp) {
  QpProblem p(DenseFormDims(ocp.dims));
  OcpToQp(ocp, &p);
  return p;
}

void OcpSolutionToQp(const OcpSolution& sol, QpSolution* out) {
  const int N = static_cast<int>(sol.x.size()) - 1;
  int oz = 0, row = 0;
  for (int k = 0; k <= N; ++k) {
    const int nu = static_cast<int>(sol.u[k].size()), nx = static_cast<int>(sol.x[k].size());
    const int ng = static_cast<int>(sol.y_g[k].size());
    HECTOR_DEMAND(oz + nu + nx <= out->x.size());
    out->x.segment(oz, nu) = sol.u[k];
    out->x.segment(oz + nu, nx) = sol.x[k];
    out->y_bound.segment(oz, nu) = sol.y_u[k];
    out->y_bound.segment(oz + nu, nx) = sol.y_x[k];
    out->y_constraint.segment(row, ng) = sol.y_g[k];
    row += ng;
    if (k < N) {
      const int nx1 = static_cast<int>(sol.pi[k].size());
      out->y_constraint.segment(row, nx1) = sol.pi[k];
      row += nx1;
    }
    oz += nu + nx;
  }
  HECTOR_DEMAND(oz == out->x.size() && row == out->y_constraint.size());
  out->info = sol.info;
}

void QpSolutionToOcp(const QpSolution& s, OcpSolution* out) {
  const int N = static_cast<int>(out->x.size()) - 1;
  int oz = 0, row = 0;
  for (int k = 0; k <= N; ++k) {
    const int nu = static_cast<int>(out->u[k].size()), nx = static_cast<int>(out->x[k].size());
    const int ng = static_cast<int>(out->y_g[k].size());
    HECTOR_DEMAND(oz + nu + nx <= s.x.size());
    out->u[k] = s.x.segment(oz, nu);
    out->x[k] = s.x.segment(oz + nu, nx);
    out->y_u[k] = s.y_bound.segment(oz, nu);
    out->y_x[k] = s.y_bound.segment(oz + nu, nx);
    out->y_g[k] = s.y_constraint.segment(row, ng);
    row += ng;
    if (k < N) {
      const int nx1 = static_cast<int>(out->pi[k].size());
      out->pi[k] = s.y_constraint.segment(row, nx1);
      row += nx1;
    }
    oz += nu + nx;
  }
  HECTOR_DEMAND(oz == s.x.size() && row == s.y_constraint.size());
  out->info = s.info;
}

}  // namespace hector::qp

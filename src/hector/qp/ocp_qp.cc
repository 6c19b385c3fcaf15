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

}  // namespace hector::qp

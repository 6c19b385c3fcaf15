#include "hector/mpc/contact_constraints.h"

#include <algorithm>
#include <cmath>

#include "hector/common/error.h"

namespace hector::mpc {

double ContactLimits::mu_inscribed() const { return mu / std::sqrt(2.0); }

double ContactLimits::mu_lateral_inscribed() const {
  return (mu_lateral > 0.0 ? mu_lateral : mu) / std::sqrt(2.0);
}

bool FootIsFlat(const Mat3& R_WF) { return std::abs(R_WF(2, 2) - 1.0) < 1e-12; }

Mat3 SoleContactFrame(const Mat3& R_WF, const Vec3& n_W) {
  const Vec3 x = R_WF.col(0).normalized();
  Vec3 z = n_W - n_W.dot(x) * x;
  const double norm = z.norm();
  if (!(norm > 1e-6 * n_W.norm())) return R_WF;
  z /= norm;
  Mat3 R;
  R.col(0) = x;
  R.col(1) = z.cross(x);
  R.col(2) = z;
  return R;
}

namespace {
// Rows on the foot-frame wrench (F_f (3), M_f (3)): 11 inequality rows, SPEC section 5.
// Row order: fx - mu'fz <= 0, fx + mu'fz >= 0, fy - mu_y'fz <= 0, fy + mu_y'fz >= 0,
// My + l_t Fz >= 0, My - l_h Fz <= 0, four lateral rows <= 0, F_min <= Fz <= F_max.
void FootFrameRows(const ContactLimits& lim, double inf_value,
                   Eigen::Matrix<double, kFootRowsSloped, 6>* W, FootRowBounds* lo,
                   FootRowBounds* hi) {
  const double mu = lim.mu_inscribed(), mu_y = lim.mu_lateral_inscribed();
  const double lt = lim.toe_length, lh = lim.heel_length;
  W->setZero();
  // friction pyramid
  (*W)(0, 0) = 1; (*W)(0, 2) = -mu;
  (*W)(1, 0) = 1; (*W)(1, 2) = mu;
  (*W)(2, 1) = 1; (*W)(2, 2) = -mu_y;
  (*W)(3, 1) = 1; (*W)(3, 2) = mu_y;
  // no toe or heel lift: -l_t Fz <= My <= l_h Fz
  (*W)(4, 2) = lt; (*W)(4, 4) = 1;
  (*W)(5, 2) = -lh; (*W)(5, 4) = 1;
  // toe/heel lateral friction (SPEC section 5 rows; rows 2 and 4 of the paper are negated)
  W->row(6) << 0, -lt, -mu_y * lt, 0, -mu_y, 1;
  W->row(7) << 0, lt, -mu_y * lt, 0, -mu_y, -1;
  W->row(8) << 0, -lh, -mu_y * lh, 0, mu_y, -1;
  W->row(9) << 0, lh, -mu_y * lh, 0, mu_y, 1;
  // normal force
  (*W)(10, 2) = 1;
  *lo << -inf_value, 0, -inf_value, 0, 0, -inf_value, -inf_value, -inf_value, -inf_value,
      -inf_value, lim.f_min;
  *hi << 0, inf_value, 0, inf_value, inf_value, 0, 0, 0, 0, 0, lim.f_max;
}
}  // namespace

void FootConstraintRows(const Mat3& R_WF, const ContactLimits& limits, int rows, double inf_value,
                        FootRows* C, FootRowBounds* lo, FootRowBounds* hi) {
  HECTOR_ASSERT(rows == kFootRowsFlat || rows == kFootRowsSloped);
  Eigen::Matrix<double, kFootRowsSloped, 6> W;
  FootFrameRows(limits, inf_value, &W, lo, hi);
  // F_f = R_WF^T F_W; M_f = [0, M_y, M_z] are the inputs themselves
  C->leftCols<3>().noalias() = W.leftCols<3>() * R_WF.transpose();
  C->rightCols<2>() = W.rightCols<2>();
  if (rows == kFootRowsFlat) {
    C->row(kFootRowsSloped - 1).setZero();
    (*lo)[kFootRowsSloped - 1] = -inf_value;
    (*hi)[kFootRowsSloped - 1] = inf_value;
  }
}

void PaperFootConstraintRows(const Mat3& R_WF, const ContactLimits& limits, double inf_value,
                             PaperFootRows* C, PaperFootBounds* lo, PaperFootBounds* hi) {
  Eigen::Matrix<double, kFootRowsSloped, 6> W;
  FootRowBounds l, h;
  FootFrameRows(limits, inf_value, &W, &l, &h);
  C->topLeftCorner<kFootRowsSloped, 3>().noalias() = W.leftCols<3>() * R_WF.transpose();
  C->topRightCorner<kFootRowsSloped, 3>().noalias() = W.rightCols<3>() * R_WF.transpose();
  lo->head<kFootRowsSloped>() = l;
  hi->head<kFootRowsSloped>() = h;
  // M_f,x = e_x' R_WF^T M_W = 0 (equality row)
  C->row(kFootRowsSloped).setZero();
  C->block<1, 3>(kFootRowsSloped, 3) = R_WF.col(0).transpose();
  (*lo)[kFootRowsSloped] = 0.0;
  (*hi)[kFootRowsSloped] = 0.0;
}

double FootConstraintViolation(const Vec3& F_f, const Vec3& M_f, const ContactLimits& limits) {
  Eigen::Matrix<double, kFootRowsSloped, 6> W;
  FootRowBounds lo, hi;
  const double inf = std::numeric_limits<double>::infinity();
  FootFrameRows(limits, inf, &W, &lo, &hi);
  Eigen::Matrix<double, 6, 1> w;
  w << F_f, M_f;
  const FootRowBounds r = W * w;
  double v = std::abs(M_f.x());
  for (int i = 0; i < kFootRowsSloped; ++i) v = std::max({v, lo[i] - r[i], r[i] - hi[i]});
  return v;
}

void SplitToeHeel(const Vec3& F_f, const Vec3& M_f, double lt, double lh, Vec3* f_toe,
                  Vec3* f_heel) {
  const double L = lt + lh;
  const double toe_z = (lh * F_f.z() - M_f.y()) / L;
  const double heel_z = (lt * F_f.z() + M_f.y()) / L;
  const double toe_y = (lh * F_f.y() + M_f.z()) / L;
  const double heel_y = (lt * F_f.y() - M_f.z()) / L;
  const double share = std::abs(F_f.z()) > 1e-12 ? toe_z / F_f.z() : 0.5;
  *f_toe = Vec3(share * F_f.x(), toe_y, toe_z);
  *f_heel = Vec3((1.0 - share) * F_f.x(), heel_y, heel_z);
}

}  // namespace hector::mpc

#include "hector/mpc/contact_constraints.h"

#include <gtest/gtest.h>

#include <random>

#include "hector/common/rotation.h"

namespace hector::mpc {
namespace {

// inside the pyramid |f_x| <= mu_x f_z, |f_y| <= mu_y f_z
bool InPyramid(const Vec3& f, double mu_x, double mu_y) {
  return f.z() >= -1e-12 && std::abs(f.x()) <= mu_x * f.z() + 1e-12 &&
         std::abs(f.y()) <= mu_y * f.z() + 1e-12;
}

// mu_lateral 0: the same friction along the sole and across it
ContactLimits Limits(double mu_lateral = 0.0) {
  ContactLimits lim;
  lim.mu = 0.6;
  lim.mu_lateral = mu_lateral;
  lim.f_min = 0.0;
  lim.f_max = 1e9;
  return lim;
}

// SPEC section 5, direction 1: any wrench the line-foot rows accept splits into toe and heel
// forces inside their pyramids (F_x split in proportion to the normal forces), with the same
// friction along and across the sole and with less across it.
TEST(ContactConstraintsTest, AcceptedWrenchSplitsIntoToeAndHeelPyramids) {
  for (const double mu_lateral : {0.0, 0.4}) {
    const ContactLimits lim = Limits(mu_lateral);
    const double mu = lim.mu_inscribed(), mu_y = lim.mu_lateral_inscribed();
    EXPECT_EQ(mu_y, mu_lateral > 0.0 ? mu_lateral / std::sqrt(2.0) : mu);
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int accepted = 0, lateral_beyond_mu_y = 0;
    for (int i = 0; i < 200000; ++i) {
      const double fz = 100.0 * (u(rng) + 1.0);
      const Vec3 F(mu * fz * u(rng), mu * fz * u(rng), fz);
      const Vec3 M(0.0, 0.1 * fz * u(rng), 0.1 * fz * u(rng));
      if (FootConstraintViolation(F, M, lim) > 0.0) {
        if (std::abs(F.y()) > mu_y * F.z()) ++lateral_beyond_mu_y;
        continue;
      }
      ++accepted;
      EXPECT_LE(std::abs(F.y()), mu_y * F.z() + 1e-9);
      Vec3 toe, heel;
      SplitToeHeel(F, M, lim.toe_length, lim.heel_length, &toe, &heel);
      EXPECT_TRUE(InPyramid(toe, mu, mu_y)) << toe.transpose();
      EXPECT_TRUE(InPyramid(heel, mu, mu_y)) << heel.transpose();
      // the split reproduces the wrench about the ankle projection
      const Vec3 Mr =
          Vec3(lim.toe_length, 0, 0).cross(toe) + Vec3(-lim.heel_length, 0, 0).cross(heel);
      EXPECT_NEAR((toe + heel - F).norm(), 0.0, 1e-9);
      EXPECT_NEAR((Mr - M).norm(), 0.0, 1e-9);
    }
    EXPECT_GT(accepted, 1000);
    // with less friction across the sole, lateral forces the isotropic pyramid takes are refused
    if (mu_lateral > 0.0) {
      EXPECT_GT(lateral_beyond_mu_y, 1000);
    }
  }
}

// Direction 2: any toe and heel forces inside their pyramids give an accepted wrench.
TEST(ContactConstraintsTest, ToeAndHeelPyramidForcesAreAccepted) {
  for (const double mu_lateral : {0.0, 0.4}) {
    const ContactLimits lim = Limits(mu_lateral);
    const double mu = lim.mu_inscribed(), mu_y = lim.mu_lateral_inscribed();
    std::mt19937 rng(19);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int i = 0; i < 100000; ++i) {
      const double tz = 50.0 * (u(rng) + 1.0), hz = 50.0 * (u(rng) + 1.0);
      const Vec3 toe(mu * tz * u(rng), mu_y * tz * u(rng), tz);
      const Vec3 heel(mu * hz * u(rng), mu_y * hz * u(rng), hz);
      const Vec3 F = toe + heel;
      const Vec3 M =
          Vec3(lim.toe_length, 0, 0).cross(toe) + Vec3(-lim.heel_length, 0, 0).cross(heel);
      EXPECT_NEAR(M.x(), 0.0, 1e-12);
      EXPECT_LE(FootConstraintViolation(F, M, lim), 1e-9) << F.transpose() << " " << M.transpose();
    }
  }
}

// The paper's printed rows 2 and 4 of eq. 15 exclude the nominal wrench; the SPEC rows accept it.
TEST(ContactConstraintsTest, NominalWrenchIsAccepted) {
  const ContactLimits lim = Limits();
  EXPECT_EQ(FootConstraintViolation(Vec3(0, 0, 80), Vec3::Zero(), lim), 0.0);
  // toe lift: M_y beyond l_h F_z
  EXPECT_GT(FootConstraintViolation(Vec3(0, 0, 80), Vec3(0, 0.06 * 80, 0), lim), 0.0);
  EXPECT_GT(FootConstraintViolation(Vec3(0, 0, 80), Vec3(0, -0.1 * 80, 0), lim), 0.0);
}

// The QP rows on the 5 inputs (world force, foot-frame M_y, M_z) equal the foot-frame checks
// for a rotated foot, in both the flat (F_z bound) and sloped (normal row) layouts, and the
// 12-input rows give the same answer on world wrenches.
TEST(ContactConstraintsTest, QpRowsMatchFootFrameCheck) {
  ContactLimits lim;
  lim.mu = 0.7;
  lim.mu_lateral = 0.5;  // less across the sole than along it
  lim.f_min = 2.0;
  lim.f_max = 250.0;
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 20000; ++i) {
    const bool flat = i % 2 == 0;
    const Mat3 R = RotationFromEulerZyx(Vec3(flat ? 0.0 : 0.3 * u(rng), flat ? 0.0 : 0.3 * u(rng),
                                             3.0 * u(rng)));
    const double fz = 150.0 * (u(rng) + 1.0);
    const Vec3 F_f(0.6 * fz * u(rng), 0.6 * fz * u(rng), fz - 2.0);
    const Vec3 M_f(0.0, 0.1 * fz * u(rng), 0.05 * fz * u(rng));
    const bool ok = FootConstraintViolation(F_f, M_f, lim) <= 0.0;
    FootInputVector z;
    z << R * F_f, M_f.y(), M_f.z();
    const int rows = FootIsFlat(R) ? kFootRowsFlat : kFootRowsSloped;
    EXPECT_EQ(rows, flat ? kFootRowsFlat : kFootRowsSloped);
    FootRows C;
    FootRowBounds lo, hi;
    FootConstraintRows(R, lim, rows, 1e20, &C, &lo, &hi);
    const FootRowBounds v = C * z;
    bool qp_ok = true;
    for (int r = 0; r < rows; ++r) qp_ok = qp_ok && v[r] >= lo[r] - 1e-9 && v[r] <= hi[r] + 1e-9;
    if (rows == kFootRowsFlat) qp_ok = qp_ok && z[kFz] >= lim.f_min && z[kFz] <= lim.f_max;
    PaperFootRows P;
    PaperFootBounds plo, phi;
    PaperFootConstraintRows(R, lim, 1e20, &P, &plo, &phi);
    Eigen::Matrix<double, 6, 1> w;
    w << R * F_f, R * M_f;
    const PaperFootBounds pv = P * w;
    bool paper_ok = true;
    for (int r = 0; r < kPaperFootRows; ++r)
      paper_ok = paper_ok && pv[r] >= plo[r] - 1e-9 && pv[r] <= phi[r] + 1e-9;
    // skip samples within round-off of a boundary
    if (std::abs(FootConstraintViolation(F_f, M_f, lim)) < 1e-7) continue;
    EXPECT_EQ(ok, qp_ok);
    EXPECT_EQ(ok, paper_ok);
  }
}

}  // namespace
}  // namespace hector::mpc

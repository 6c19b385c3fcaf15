// Contact constraints of one stance foot (SPEC section 5, P eqs. 12-15 corrected), written in
// the foot frame F: F_f = R_WF^T F_W, M_f = R_WF^T M_W.
//   friction pyramid (inscribed)  |F_f,x| <= mu' F_f,z, |F_f,y| <= mu_y' F_f,z,
//                                 mu' = mu / sqrt(2), mu_y' = mu_lateral / sqrt(2) (mu_lateral
//                                 is mu unless set: along the sole and across it the evidence
//                                 of friction can differ, control/friction_estimator.h)
//   normal force                  F_min <= F_f,z <= F_max
//   line foot                     M_f,x = 0 (by construction in the 5-input form)
//                                 -l_t F_f,z <= M_f,y <= l_h F_f,z (no toe or heel lift)
//   toe/heel lateral friction (SPEC section 5 rows, each <= 0):
//     [0, -l_t, -mu_y' l_t] F_f + [0, -mu_y',  1] M_f     heel, f_heel,y >= -mu_y' f_heel,z
//     [0,  l_t, -mu_y' l_t] F_f + [0, -mu_y', -1] M_f     heel, f_heel,y <=  mu_y' f_heel,z
//     [0, -l_h, -mu_y' l_h] F_f + [0,  mu_y', -1] M_f     toe,  f_toe,y  >= -mu_y' f_toe,z
//     [0,  l_h, -mu_y' l_h] F_f + [0,  mu_y',  1] M_f     toe,  f_toe,y  <=  mu_y' f_toe,z
// They are exactly "toe (x = +l_t) and heel (x = -l_h) point forces inside their pyramids":
//   f_toe,z = (l_h F_z - M_y) / L, f_heel,z = (l_t F_z + M_y) / L,
//   f_toe,y = (l_h F_y + M_z) / L, f_heel,y = (l_t F_y - M_z) / L, L = l_t + l_h.
#pragma once

#include "hector/common/types.h"
#include "hector/mpc/srbd_dynamics.h"

namespace hector::mpc {

/// Friction and foot geometry numbers of the constraints.
struct ContactLimits {
  double mu = 0.6;            // friction coefficient (mu' = mu / sqrt 2 is applied here)
  double mu_lateral = 0.0;    // across the sole (contact frame y); 0: mu
  double f_min = 1.0;         // N
  double f_max = 250.0;       // N
  double toe_length = 0.09;   // l_t [m]
  double heel_length = 0.05;  // l_h [m]
  double mu_inscribed() const;          // mu' = mu / sqrt(2)
  double mu_lateral_inscribed() const;  // mu_y' = (mu_lateral, or mu if 0) / sqrt(2)
};

/// Rows per stance foot in the 5-input form: 4 friction, 2 lift, 4 lateral, and (only when
/// the normal-force bound is not a simple bound on F_z, i.e. the foot is not flat) 1 normal.
inline constexpr int kFootRowsFlat = 10;
inline constexpr int kFootRowsSloped = 11;
using FootRows = Eigen::Matrix<double, kFootRowsSloped, kFootInputs>;
using FootRowBounds = Eigen::Matrix<double, kFootRowsSloped, 1>;

/// The contact frame of a line foot (the frame the constraints above are written in): x along
/// the sole (the foot's x axis, R_WF e_x), z the ground normal n_W made perpendicular to the
/// sole, y = z x x. The sole is a capsule segment, so it rests on the ground along a line and
/// its roll about that line says nothing about the ground: a leg spread sideways rolls the foot
/// by its abduction angle while the sole still touches flat ground with normal e_z. Taking the
/// roll from the foot frame instead tilted the friction pyramid by that angle and let the MPC
/// ask a wide stance foot for lateral forces beyond the ground's friction (issue #14, wet
/// grass). M about x is zero in both frames (same x), so the 5-input form is unchanged.
/// n_W need not be unit; if it is (nearly) parallel to the sole, R_WF is returned.
Mat3 SoleContactFrame(const Mat3& R_WF, const Vec3& n_W);

/// True if the foot's sole normal is the world z axis (then F_f,z = F_W,z and the normal
/// force bound is a simple bound on the variable F_z).
bool FootIsFlat(const Mat3& R_WF);

/// Rows C (first `rows` rows used) and bounds lo <= C z <= hi on the 5 inputs
/// z = [F_W (3); M_y; M_z] of a stance foot with orientation R_WF. rows = kFootRowsFlat
/// (normal bound left to the variable bounds) or kFootRowsSloped. Infinite bounds are +-inf_value.
void FootConstraintRows(const Mat3& R_WF, const ContactLimits& limits, int rows, double inf_value,
                        FootRows* C, FootRowBounds* lo, FootRowBounds* hi);

/// Rows of the paper's 12-input form for one foot on w = [F_W (3); M_W (3)]:
/// the 11 rows above with M_f = R_WF^T M_W, plus M_f,x = 0 as an equality (12 rows).
inline constexpr int kPaperFootRows = 12;
using PaperFootRows = Eigen::Matrix<double, kPaperFootRows, 6>;
using PaperFootBounds = Eigen::Matrix<double, kPaperFootRows, 1>;
void PaperFootConstraintRows(const Mat3& R_WF, const ContactLimits& limits, double inf_value,
                             PaperFootRows* C, PaperFootBounds* lo, PaperFootBounds* hi);

/// Largest violation of the stance-foot constraints by a foot-frame wrench (F_f, M_f), N or N m
/// (0 when all hold; includes |M_f,x|).
double FootConstraintViolation(const Vec3& F_f, const Vec3& M_f, const ContactLimits& limits);

/// Point forces (foot frame) at the toe (x = +l_t) and heel (x = -l_h) equivalent to a line-foot
/// wrench with M_f,x = 0: the normal and lateral parts as in SPEC section 5, F_x split in
/// proportion to the normal forces (equally when F_z = 0).
void SplitToeHeel(const Vec3& F_f, const Vec3& M_f, double toe_length, double heel_length,
                  Vec3* f_toe, Vec3* f_heel);

}  // namespace hector::mpc

// Single-rigid-body dynamics of the MPC (SPEC section 4, P eqs. 2-3, 5-6, corrected).
//
// State x = [p_c (3); Theta = (roll, pitch, yaw) Z-Y-X (3); v_c (3); omega_W (3); 1] (13),
// all in the world frame W. Input per STANCE foot (5): the ground's force on the robot F_W (3)
// and the foot-frame moments M_y, M_z (M_x = 0 by construction, M_W = R_WF [0; M_y; M_z]).
// Swing feet add no inputs. The paper's 12-input form u = [F1; F2; M1; M2] (world) is
// provided for comparison (DiscreteB12).
//
// Continuous dynamics at step k (linearized about Theta_lin[k] = current roll and pitch,
// predicted yaw):
//   dp/dt     = v
//   dTheta/dt = E^-1(Theta_lin) omega_W        exact Z-Y-X map, frozen at Theta_lin[k]
//   m dv/dt   = sum_m sigma_m F_m - (m + sigma_o m_o) g e_z + f_ext     (payload pulls DOWN)
//   I_W domega/dt = sum_m sigma_m (r_m x F_m + M_m) + sigma_o r_o x (-m_o g e_z) + m_ext
//                   + m_legs
// with I_W = R I_B R^T, R = R(Theta_lin[k]), r_m = p_foot,m - p_c, r_o = p_payload - p_c.
// m_legs = -dL_q/dt is the reaction of the legs' joint motion (issue #12): the centroidal
// momentum is I_C omega + L_q, with L_q the legs' angular momentum from their joint rates
// alone (control/leg_momentum_plan.h plans it, a known term per step; 0 when not modelled).
// omega x I omega is dropped (small angular velocity). The payload is an external force
// (P "External Force Model", mpc.payload_model external_force): its own inertia is ignored
// (8 kg at 0.2 m would add about 0.3 kg m^2 to I_yy).
// The combined rigid body (payload_model combined_body, P "Combined Rigid Body Model"):
// robot and payload as one body of mass M = m + m_o with CoM p_c + c, c = m_o r_o / M, and
// inertia I_W + m (|c|^2 I - c c^T) + m_o (|d|^2 I - d d^T), d = r_o - c (the payload a point
// mass). The state stays the robot CoM p_c, a point of that body (c held constant over the
// step, as r_o), so a pick or drop changes the parameters, not the state:
//   M dv/dt   = sum_m sigma_m F_m - M g e_z + f_ext
//   I_c domega/dt = sum_m sigma_m ((r_m - c) x F_m + M_m) + (-c) x f_ext + m_ext + m_legs
// Both models agree on the static balance (sum F = M g; about the combined CoM the foot
// moments balance the weight), and differ in the translational mass and the inertia.
// f_ext, m_ext: an estimated external wrench at the CoM (a sustained
// push, an unmodelled load; control/wrench_observer.h), held constant over the horizon.
// Discretization (forward Euler): A_k = I + A_c,k dt, B_k = B_c,k dt.
#pragma once

#include <array>

#include "hector/common/types.h"
#include "hector/mpc/mpc_config.h"

namespace hector::mpc {

/// Indices of the SRBD state (SPEC section 4).
enum SrbdState : int {
  kPx = 0, kPy = 1, kPz = 2,          // p_c, CoM position in W [m]
  kRoll = 3, kPitch = 4, kYaw = 5,    // Theta, Z-Y-X Euler angles [rad]
  kVx = 6, kVy = 7, kVz = 8,          // v_c, CoM velocity in W [m/s]
  kWx = 9, kWy = 10, kWz = 11,        // omega_W, angular velocity in W [rad/s]
  kOne = 12,                          // constant 1 (carries gravity and the payload moment)
};
inline constexpr int kStateSize = 13;       // x with the constant state
inline constexpr int kReducedStateSize = 12;  // x without it (sparse form folds it into b_k)
inline constexpr int kFootInputs = 5;       // F_W (3), M_y, M_z (foot frame)
inline constexpr int kPaperInputs = 12;     // [F1; F2; M1; M2] world
/// Indices inside a stance foot's 5 inputs.
enum FootInput : int { kFx = 0, kFy = 1, kFz = 2, kMy = 3, kMz = 4 };

using StateVector = Eigen::Matrix<double, kStateSize, 1>;
using StateMatrix = Eigen::Matrix<double, kStateSize, kStateSize>;
using FootInputVector = Eigen::Matrix<double, kFootInputs, 1>;
/// World wrench per foot in the paper's order [F1; F2; M1; M2] (12).
using WrenchVector = Eigen::Matrix<double, kPaperInputs, 1>;
/// Input matrix of one step, at most two stance feet (13 x 5 n_stance).
using StepInputMatrix =
    Eigen::Matrix<double, kStateSize, Eigen::Dynamic, 0, kStateSize, kNumLegs * kFootInputs>;

/// What the linearization of one step needs (all in W).
struct SrbdStepInput {
  Vec3 rpy_lin = Vec3::Zero();        // Theta_lin: current roll, pitch and predicted yaw
  std::array<bool, kNumLegs> stance{};  // sigma_m
  std::array<Vec3, kNumLegs> r_foot{};  // r_m = p_foot,m - p_c [m] (stance legs only)
  std::array<Mat3, kNumLegs> R_WF{Mat3::Identity(), Mat3::Identity()};  // foot orientation
  bool payload_held = false;          // sigma_o
  double payload_mass = 0.0;          // m_o [kg]
  Vec3 r_payload = Vec3::Zero();      // r_o = p_payload - p_c [m]
  PayloadModel payload_model = PayloadModel::kExternalForce;  // how the payload enters
  Vec3 f_ext_W = Vec3::Zero();        // external force on the robot at the CoM [N]
  Vec3 m_ext_W = Vec3::Zero();        // external moment about the CoM [N m]
  Vec3 m_legs_W = Vec3::Zero();       // -dL_q/dt over the step, about the CoM [N m]
};

/// Linearized, discretized dynamics of one horizon step in structured form.
/// A_k = I + dt [0 0 I 0 0; 0 0 0 T 0; 0 0 0 0 a_v; 0 0 0 0 a_w; 0 0 0 0 0] (block columns
/// p, Theta, v, omega, 1); B_k has rows only at v (dt/m per stance force) and omega (B_w).
struct SrbdStep {
  double dt = 0.0;                 // s
  Mat3 euler_rate_map = Mat3::Identity();  // T = E^-1(Theta_lin): Theta_dot = T omega_W
  Vec3 accel_affine = Vec3::Zero();        // a_v = f_ext / m - (m + sigma_o m_o) g / m e_z [m/s^2]
                                           // (combined body: f_ext / M - g e_z)
  Vec3 angular_affine = Vec3::Zero();      // a_w = I_W^-1 (sigma_o r_o x (-m_o g e_z) + m_ext
                                           //                + m_legs)
                                           // (combined: I_c^-1 ((-c) x f_ext + m_ext + m_legs))
  double mass = 0.0;                       // kg, the body's mass of this step (m, or M = m + m_o)
  Mat3 inertia_W_inv = Mat3::Identity();   // I_W^-1
  int num_stance = 0;                      // stance feet (0, 1, 2)
  std::array<int, kNumLegs> stance_leg{};  // leg of stance slot s (left before right)
  std::array<Mat3, kNumLegs> R_WF{Mat3::Identity(), Mat3::Identity()};  // per stance slot
  std::array<Vec3, kNumLegs> r_foot{};     // per stance slot, from the body's CoM (combined:
                                           // r_m - c)
  double velocity_gain = 0.0;              // dt / m: dv = (dt/m) F (combined: dt / M)
  /// omega rows of B per stance slot: dt I_W^-1 [ [r]x, R_WF e_y, R_WF e_z ] (3 x 5).
  std::array<Eigen::Matrix<double, 3, kFootInputs>, kNumLegs> B_omega{};
  /// Number of QP inputs of this step (5 per stance foot).
  int num_inputs() const { return kFootInputs * num_stance; }
};

/// The combined rigid body of the robot (params: mass m, inertia_B about its CoM) and a point
/// payload m_o at r_o_B from the robot CoM (B): mass M = m + m_o, the combined CoM at
/// c_B = m_o r_o_B / M from the robot CoM, inertia about it in B by the parallel-axis theorem.
struct CombinedBody {
  double mass = 0.0;                    // kg
  Vec3 c_B = Vec3::Zero();              // m, combined CoM from the robot CoM
  Mat3 inertia_B = Mat3::Identity();    // kg m^2, about the combined CoM
};
/// Robot plus point payload as one rigid body (see CombinedBody).
CombinedBody CombineWithPayload(double mass, const Mat3& inertia_B, double payload_mass,
                                const Vec3& r_o_B);

/// Linearizes the SRBD at one step (SPEC section 4), with the payload as in.payload_model
/// says (kOff: as if none is held).
void LinearizeSrbdStep(const SrbdParams& params, const SrbdStepInput& in, double dt,
                       SrbdStep* step);

/// Dense A_k = I + A_c,k dt (13 x 13).
void DiscreteA(const SrbdStep& step, StateMatrix* A);
/// Dense B_k (13 x 5 n_stance), columns per stance slot [F_W; M_y; M_z].
void DiscreteB(const SrbdStep& step, StepInputMatrix* B);
/// The paper's 12-input B_k (13 x 12) for u = [F1; F2; M1; M2] world; swing columns are 0.
void DiscreteB12(const SrbdStep& step, Eigen::Matrix<double, kStateSize, kPaperInputs>* B);
/// x_next = A_k x + B_k u in structured form (u: 5 n_stance), no dense matrices.
void StepForward(const SrbdStep& step, const StateVector& x, const double* u, StateVector* x_next);
/// Continuous-time SRBD right-hand side dx/dt for the full wrench u12 = [F1; F2; M1; M2]
/// (used by tests to check A_c, B_c): evaluated at x with the step's linearization data.
StateVector ContinuousDerivative(const SrbdStep& step, const StateVector& x, const WrenchVector& u12);

/// World wrench of a stance foot from its 5 inputs: F_W = u[0:3], M_W = R_WF [0; M_y; M_z].
void FootWrenchWorld(const Mat3& R_WF, const FootInputVector& u, Vec3* F_W, Vec3* M_W);

}  // namespace hector::mpc

// The linearized MPC problem over the horizon, before it is written as a QP (SPEC sections
// 4-6): per-step SRBD data, reference, weights, limits and the layout of the QP variables.
// Both QP forms (condensed, stage-wise) are built from one MpcHorizon.
#pragma once

#include <array>
#include <vector>

#include "hector/gait/contact_schedule.h"
#include "hector/mpc/contact_constraints.h"
#include "hector/mpc/mpc_config.h"
#include "hector/mpc/reference.h"
#include "hector/mpc/srbd_dynamics.h"

namespace hector::mpc {

/// The legs' planned joint-motion angular momentum about the CoM over the horizon (issue
/// #12), in W: L_W[k] at t + k dt for k = 0..steps (control/leg_momentum_plan.h fills it).
/// Step k of the MPC then sees the known moment m_legs = -(L_W[k + 1] - L_W[k]) / dt on the
/// SRBD (whose inertia is the whole robot's composite one), masked by `axes` (1 = modelled).
/// The first step's moment is taken over the time its input is actually applied before the
/// next solve (first_dt, the MPC's update period): -(L_first_W - L_W[0]) / first_dt, so that
/// the first input answers the legs' reaction now, not its average over a whole MPC step.
struct LegMomentumPlan {
  int steps = 0;                                  // valid entries: L_W[0..steps]
  Vec3 axes = Vec3::Zero();                       // per W axis, 1 modelled / 0 not
  std::array<Vec3, gait::kMaxHorizon + 1> L_W{};  // kg m^2/s
  double first_dt = 0.0;                          // s, 0: step 0 like the others
  Vec3 L_first_W = Vec3::Zero();                  // kg m^2/s, at t + first_dt
};

/// Everything one MPC tick needs (SPEC section 2). All pointers must stay valid for the call.
struct MpcInput {
  StateVector x0 = StateVector::Unit(kOne);  // measured state, x0[kOne] = 1
  MpcCommand command;
  StanceSetpoint setpoint;
  // sigma_1, sigma_2, sigma_o and the payload mass m_o per step
  const gait::HorizonSchedule* schedule = nullptr;
  const FootPlan* feet = nullptr;                   // p_WF, R_WF per leg and step
  // p_payload - p_c now, in W [m]; turns with the predicted yaw along the horizon
  Vec3 r_payload_W = Vec3::Zero();
  // estimated external wrench on the robot (force at the CoM, moment about it), in W, held
  // constant over the horizon (control/wrench_observer.h; zero when not estimated)
  Vec3 f_ext_W = Vec3::Zero();                      // N
  Vec3 m_ext_W = Vec3::Zero();                      // N m
  const Eigen::MatrixXd* x_ref = nullptr;           // optional 13 x (h+1) reference override
  const LegMomentumPlan* legs = nullptr;            // optional legs' momentum (else m_legs = 0)
  // optional SRBD inertia about the CoM in B for this tick (the model's at the current pose;
  // ignored when the config overrides the inertia); else the SrbdParams one
  const Mat3* inertia_B = nullptr;                  // kg m^2
  // friction coefficient of this update's contact constraints (the controller's estimate,
  // control/friction_estimator.h); 0: the config's mu
  double mu = 0.0;
  // across the sole (contact frame y); 0: mu
  double mu_lateral = 0.0;
};

/// Linearized problem over the horizon. Allocate(h_max) once; Build...() reuses memory.
struct MpcHorizon {
  int horizon = 0;                      // h
  double dt = 0.0;                      // s
  std::vector<SrbdStep> steps;          // h_max, step k maps x[k] -> x[k+1]
  Eigen::MatrixXd x_ref;                // 13 x (h_max + 1), column k = x_ref[k]
  StateVector x0 = StateVector::Unit(kOne);
  StateVector q = StateVector::Zero();  // Q diagonal
  std::array<FootInputVector, kNumLegs> r{};  // R diagonal per leg over [F_W; M_y; M_z]
  /// u_nom of step k: F_W,z of every stance foot in the R term ||u - u_nom||^2_R [N]
  /// ((m + sigma_o[0] m_o[0]) g - f_ext,z) / n_stance(k): the load held now, so that a pick-up
  /// or drop inside the horizon is anticipated; 0 with input_reference "zero"); other inputs 0.
  std::vector<double> nominal_fz;
  ContactLimits limits;
  int rows_per_foot = kFootRowsFlat;    // 10 (flat feet, F_z by bounds) or 11
  std::vector<int> input_offset;        // h_max + 1: first QP variable of step k (5-input form)
  std::vector<int> row_offset;          // h_max + 1: first constraint row of step k
  int num_inputs = 0;                   // n of the condensed QP
  int num_rows = 0;                     // m of the condensed QP

  /// Sizes every buffer for horizons up to h_max.
  void Allocate(int h_max);
  /// Recomputes input_offset/row_offset/num_inputs/num_rows from steps[k].num_stance.
  void UpdateLayout();
};

/// Fills hz from the input (no heap): reference (BuildReference unless x_ref is given),
/// linearization points (current roll and pitch; yaw and CoM along the reference, shifted to
/// start at x0), per-step SRBD data, weights and limits. hz must be allocated for h.
void BuildHorizon(const SrbdParams& params, const MpcConfig& config, const MpcInput& input,
                  MpcHorizon* hz);

/// Predicted states X (13 x (h+1), column 0 = x0) of inputs U (5-input layout, n).
void RolloutHorizon(const MpcHorizon& hz, const Eigen::VectorXd& U, Eigen::MatrixXd* X);

/// World wrench [F1; F2; M1; M2] of step k from U (swing feet zero).
void StepWrench(const MpcHorizon& hz, const Eigen::VectorXd& U, int k, WrenchVector* w);

/// Cost sum_k ||x[k+1] - x_ref[k+1]||^2_Q + ||u[k] - u_nom[k]||^2_R of U, by rollout.
double HorizonCost(const MpcHorizon& hz, const Eigen::VectorXd& U);

}  // namespace hector::mpc

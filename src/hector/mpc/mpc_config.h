// MPC configuration (config/mpc.yaml, STYLE.md section 8) and the SRBD parameters it uses.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "hector/common/types.h"
#include "hector/common/visit.h"

namespace hector::mpc {

/// QP form and solver of the MPC (mpc.solver): the condensed QP with the dense active-set
/// solver, or the stage-wise OCP QP with the Riccati interior-point solver.
enum class MpcSolver { kDense, kRiccati };
inline constexpr EnumName<MpcSolver> kMpcSolverNames[] = {{MpcSolver::kDense, "dense"},
                                                          {MpcSolver::kRiccati, "riccati"}};
/// Name table of MpcSolver (common/visit.h).
constexpr std::span<const EnumName<MpcSolver>> EnumNames(MpcSolver) { return kMpcSolverNames; }

/// What the R term of the MPC cost weighs (mpc.input_reference): u - u_nom with u_nom the
/// static weight split over the stance feet (kGravity), or u itself (kZero, the paper's cost).
enum class InputReference { kGravity, kZero };
inline constexpr EnumName<InputReference> kInputReferenceNames[] = {
    {InputReference::kGravity, "gravity"}, {InputReference::kZero, "zero"}};
/// Name table of InputReference (common/visit.h).
constexpr std::span<const EnumName<InputReference>> EnumNames(InputReference) {
  return kInputReferenceNames;
}

/// Which axes of the legs' joint-motion momentum the MPC predicts (mpc.leg_momentum).
enum class LegMomentum { kOff, kYaw, kFull };
inline constexpr EnumName<LegMomentum> kLegMomentumNames[] = {
    {LegMomentum::kOff, "off"}, {LegMomentum::kYaw, "yaw"}, {LegMomentum::kFull, "full"}};
/// Name table of LegMomentum (common/visit.h).
constexpr std::span<const EnumName<LegMomentum>> EnumNames(LegMomentum) {
  return kLegMomentumNames;
}

/// How the MPC models a held payload (mpc.payload_model; issue #15 item 3, P "Loco-manipulation
/// Dynamics"): kExternalForce, the paper's choice, keeps the robot's SRBD and adds the
/// payload's weight m_o g at r_o as an external force (its inertia ignored); kCombinedBody
/// treats robot and payload as one rigid body (mass m + m_o, CoM shifted towards the payload,
/// inertia by the parallel-axis theorem, the payload a point mass); kOff ignores the payload
/// (the external-wrench observer then sees its weight as an unknown load).
enum class PayloadModel { kExternalForce, kCombinedBody, kOff };
inline constexpr EnumName<PayloadModel> kPayloadModelNames[] = {
    {PayloadModel::kExternalForce, "external_force"},
    {PayloadModel::kCombinedBody, "combined_body"},
    {PayloadModel::kOff, "off"}};
/// Name table of PayloadModel (common/visit.h).
constexpr std::span<const EnumName<PayloadModel>> EnumNames(PayloadModel) {
  return kPayloadModelNames;
}

/// Single-rigid-body parameters (SPEC sections 3-4). The lead fills them from the MJCF-derived
/// robot model (total robot mass, composite inertia about the CoM at the nominal stance);
/// MpcConfig can override them (with a warning from ResolveSrbdParams).
struct SrbdParams {
  double mass = 16.0;                                           // m, total robot mass [kg]
  Mat3 inertia_B = Vec3(0.541, 0.520, 0.069).asDiagonal();      // I_B about the CoM, body frame
  double toe_length = 0.09;                                     // l_t, ankle projection to toe [m]
  double heel_length = 0.05;                                    // l_h, ankle projection to heel [m]
};

/// Force-and-moment MPC settings (SPEC section 6, P Table 3).
struct MpcConfig {
  int horizon = 10;                 // h, prediction steps
  double dt = 0.04;                 // s, MPC step
  MpcSolver solver = MpcSolver::kDense;  // condensed QP (DenseSolver) | stage-wise (OcpQp)
  // Q = diag over x = [p; Theta; v; omega; 1] (SPEC section 6 defaults, P section Control Tuning)
  Eigen::Matrix<double, 13, 1> q_weights =
      (Eigen::Matrix<double, 13, 1>() << 500, 500, 500, 150, 150, 150, 1, 1, 3, 1, 1, 1, 0)
          .finished();
  // R = diag over u = [F1; F2; M1; M2] (paper's 12-input order) x 1; the 5-input form uses the
  // force weights of each foot and its M_y, M_z weights.
  Eigen::Matrix<double, 12, 1> r_weights =
      (Eigen::Matrix<double, 12, 1>() << 1, 1, 1, 1, 1, 1, 5, 5, 5, 5, 5, 5).finished() * 1e-3;
  double mu = 0.6;                  // ground friction coefficient; the QP uses mu' = mu / sqrt(2)
  double f_min = 1.0;               // N, smallest normal force of a stance foot (> 0);
                                    // config/mpc.yaml sets 5 N for the robot (see there)
  double f_max = 250.0;             // N, largest normal force of a stance foot
  double toe_length = 0.0;          // m, l_t override (0 = from the robot model)
  double heel_length = 0.0;         // m, l_h override (0 = from the robot model)
  double mass_override = 0.0;       // kg, SRBD mass override (0 = from the robot model)
  Vec3 inertia_override = Vec3::Zero();  // kg m^2, diag I_B override (zeros = from the model)
  // solver settings
  double qp_tolerance = 1e-9;       // primal/dual/complementarity tolerance of the QP solver
  // tolerance of the riccati solver (0 = qp_tolerance); config/mpc.yaml sets 1e-6 (why there)
  double riccati_tolerance = 0.0;
  int qp_max_iterations = 0;        // 0 = solver default; a solve stopped here counts as failed
  bool warm_start = true;           // reuse the previous active set / iterate
  int dense_shape_cache = 4;        // condensed QP shapes (n, m) kept allocated
  int sparse_shape_cache = 32;      // stage-wise QP shapes (nu_k pattern) kept allocated
  bool hold_yaw_when_walking = true;  // yaw reference held at the set point when yaw rate = 0
  // input reference of the R term: kGravity weighs u - u_nom (u_nom: each stance foot
  // carries (m + sigma_o[0] m_o) g / n_stance in F_z, the load held now), kZero weighs u
  // itself (the paper's cost,
  // which makes the first force of a standing robot at its set point about 12 % above its
  // weight at h = 10, dt = 0.04: the horizon's last inputs are nearly free to drop)
  InputReference input_reference = InputReference::kGravity;
  // the legs' joint motion (issue #12, control/leg_momentum_plan.h): kOff treats the legs as
  // welded to the trunk (the composite inertia alone); kYaw adds the reaction of their
  // planned joint-motion momentum about z as a known moment; kFull about all three axes
  LegMomentum leg_momentum = LegMomentum::kFull;
  // the held payload in the dynamics (see PayloadModel)
  PayloadModel payload_model = PayloadModel::kExternalForce;

  template <typename Archive>
  void Visit(Archive* a) {
    a->Visit("horizon", &horizon, "prediction steps h", Range{1, 100});
    a->Visit("dt", &dt, "MPC step [s]", Range{1e-3, 0.2});
    a->Visit("solver", &solver, "QP form and solver");
    a->Visit("q_weights", &q_weights, "Q diagonal over [p; Theta; v; omega; 1]",
             Range{0.0, 1e8});
    a->Visit("r_weights", &r_weights, "R diagonal over [F1; F2; M1; M2]", Range{1e-12, 1e8});
    a->Visit("mu", &mu, "ground friction coefficient (QP uses mu / sqrt 2)", Range{0.01, 3.0});
    a->Visit("f_min", &f_min, "minimum stance normal force [N]", Range{0.0, 1e4});
    a->Visit("f_max", &f_max, "maximum stance normal force [N]", Range{1.0, 1e5});
    a->Visit("toe_length", &toe_length, "l_t override [m] (0 = robot model)", Range{0.0, 0.5});
    a->Visit("heel_length", &heel_length, "l_h override [m] (0 = robot model)", Range{0.0, 0.5});
    a->Visit("mass_override", &mass_override, "SRBD mass override [kg] (0 = robot model)",
             Range{0.0, 1000.0});
    a->Visit("inertia_override", &inertia_override,
             "SRBD body inertia diagonal override [kg m^2] (zeros = robot model)",
             Range{0.0, 100.0});
    a->Visit("qp_tolerance", &qp_tolerance, "QP solver tolerance", Range{1e-14, 1e-2});
    a->Visit("riccati_tolerance", &riccati_tolerance,
             "tolerance of the riccati solver (0 = qp_tolerance)", Range{0.0, 1e-2});
    a->Visit("qp_max_iterations", &qp_max_iterations, "QP iteration limit (reaching it fails)",
             Range{0, 1000000});
    a->Visit("warm_start", &warm_start, "warm-start the QP solver across ticks");
    a->Visit("dense_shape_cache", &dense_shape_cache,
             "condensed QP shapes kept allocated (a new shape allocates once)", Range{1, 64});
    a->Visit("sparse_shape_cache", &sparse_shape_cache,
             "stage-wise QP shapes kept allocated (a new shape allocates once)", Range{1, 512});
    a->Visit("hold_yaw_when_walking", &hold_yaw_when_walking,
             "while walking with zero yaw rate, the yaw reference holds the set point");
    a->Visit("input_reference", &input_reference,
             "R weighs u - u_nom with u_nom the static weight split ('gravity') or u ('zero')");
    a->Visit("leg_momentum", &leg_momentum,
             "legs' joint-motion momentum as a known moment (off: legs welded to the SRBD)");
    a->Visit("payload_model", &payload_model,
             "held payload in the MPC: external_force (weight at r_o) | combined_body (one "
             "rigid body with the robot) | off (ignored)");
  }
};

/// Applies the config overrides to the model's SRBD parameters. Returns one warning per
/// overridden value (setup time only; the caller logs them).
std::vector<std::string> ResolveSrbdParams(const SrbdParams& model, const MpcConfig& config,
                                           SrbdParams* out);

/// Throws hector::ConfigError if the config is inconsistent (f_min > f_max, horizon too long).
void ValidateMpcConfig(const MpcConfig& config);

}  // namespace hector::mpc

// Online payload estimation (issue #15 item 4; the paper leaves it as future work): the held
// mass m_o and its CoM p_BO from the arm joint torques.
//
// Why the arms and not the trunk's wrench observer (wrench_observer.h): the arm torques are
// local to the load. Each arm's balance,
//   tau_i - D qd_i - A qdd_i - sum_k J_c,ik^T m_k phi_k = J_v,i^T F_i,
// (tau_i the applied joint torques, D the viscous damping, A the rotor inertia, m_k and
// J_c,ik the arm's link masses and the linear Jacobians of their CoMs, phi_k each link CoM's
// specific force, J_v,i the linear hand Jacobian in B, F_i the force hand i exerts on the load,
// in B) gives the hand forces without the legs' contact errors, the SRBD's model errors or
// pushes on the trunk, all of which the momentum observer mixes into its estimate.
//
// The load moves with the hands, so
//   sum_i F_i = m_o phi_B                        (3 rows: the mass)
//   sum_i p_BEi x F_i = c x phi_B, c = m_o p_BO  (3 rows: the first moment, CoM offset)
// with phi_B the specific force (inertial acceleration minus gravity, in B) at the hands'
// centre. For a point p (B) moving at v_rel, a_rel relative to the trunk:
//   phi(p) = f_B + alpha_B x p + w_B x (w_B x p) + 2 w_B x v_rel + a_rel,
// f_B = R_WB^T (a_W - g) the specific force at the trunk origin (the IMU's reading, at the
// trunk origin; or R_WB^T g e_z alone with use_imu_acceleration false), w_B the gyro rate and
// alpha_B its derivative (the trunk's rotation terms, use_trunk_rotation). The same phi(p) at
// each arm link's CoM gives the links' own gravity and inertial forces (their rotational
// inertia, ~1e-4 kg m^2, is neglected). Accelerations come without differentiating twice:
// every signal goes through the same first-order low pass 1 / (filter_time_constant s + 1),
// and the filtered derivative of a velocity v is (v - v_filtered) / filter_time_constant (a
// filtered regressor: the relations above hold between the filtered signals). Without the
// hands' acceleration the estimate is not stable in closed loop: the arm's load compensation
// lifts the hands, their acceleration reads as mass; without the rotation terms the trunk's
// pitch and roll rocking while stepping (alpha up to ~10 rad/s^2, 0.2 m in front) reads as
// mass. Both are solved by least squares with exponential forgetting (recursive least
// squares, forgetting factor lambda = exp(-dt / time_constant)): the mass from the force rows
// alone, so a CoM error never biases it; the first moment from the moment rows plus a prior
// row along phi_B, phi_B . (c - m_o p_mid) = 0 (p_mid the hands' centre), because the
// component of c along phi_B is not observable from the moments. The hands act on the load at
// two points side by side, so in practice the lateral (B y) offset follows the force imbalance
// between the hands, the other components stay near the hands' centre.
//
// What the model assumes: the hands hold the load at two points (forces, no moments, as the
// plant's point grasp, sim/payload.h); a squeeze between the hands cancels in sum_i F_i. A
// hand pressing on a support (a table before the pick) pushes along -phi: its force reads as
// a negative mass and the estimate, clamped at 0, counts no load; a load partly resting on a
// support reads as the part the hands carry.
//
// Pick and drop: the load counts as held once the estimate exceeds pick_mass and until it
// falls below drop_mass (hysteresis). Frames: B trunk, W world; SI units. No heap after
// construction.
#pragma once

#include <array>
#include <span>

#include "hector/common/types.h"
#include "hector/common/visit.h"
#include "hector/model/kinematics.h"
#include "hector/model/robot_model.h"

namespace hector::control {

/// Where the controller's payload (held, m_o, r_o) comes from (scenario control.payload_source):
/// the scenario's payload entries (their times and masses), or the online estimate (no mass
/// or time from the scenario).
enum class PayloadSource { kScenario, kEstimated };
inline constexpr EnumName<PayloadSource> kPayloadSourceNames[] = {
    {PayloadSource::kScenario, "scenario"}, {PayloadSource::kEstimated, "estimated"}};
/// Name table of PayloadSource (common/visit.h).
constexpr std::span<const EnumName<PayloadSource>> EnumNames(PayloadSource) {
  return kPayloadSourceNames;
}

/// Estimator settings (config/controller.yaml, group payload_estimator).
struct PayloadEstimatorConfig {
  double time_constant = 0.1;    // s, memory of the least squares (forgetting factor)
  double filter_time_constant = 0.02;  // s, low pass of the signals (filtered derivatives)
  double pick_mass = 0.25;       // kg, estimate above which the load counts as held
  double drop_mass = 0.12;       // kg, estimate below which a held load counts as dropped
  bool use_imu_acceleration = true;  // f_B from the IMU (false: gravity alone, R_WB^T g e_z)
  bool use_trunk_rotation = true;    // the trunk's rotation terms in phi (gyro and its rate)
  double offset_prior_weight = 1.0;  // weight of the prior c = m_o p_mid along phi_B
  double jacobian_damping = 0.001;   // m, damped least squares of the hand force
  double max_mass = 30.0;        // kg, estimates are clamped to [0, max_mass]

  template <typename Archive>
  void Visit(Archive* a) {
    a->Visit("time_constant", &time_constant, "memory of the mass least squares [s]",
             Range{1e-3, 100.0});
    a->Visit("filter_time_constant", &filter_time_constant,
             "low pass of the torques, velocities and specific force [s]", Range{1e-3, 10.0});
    a->Visit("pick_mass", &pick_mass, "estimate above which a load counts as held [kg]",
             Range{0.0, 50.0});
    a->Visit("drop_mass", &drop_mass, "estimate below which a held load counts as dropped [kg]",
             Range{0.0, 50.0});
    a->Visit("use_imu_acceleration", &use_imu_acceleration,
             "the load's specific force from the IMU (false: gravity alone)");
    a->Visit("use_trunk_rotation", &use_trunk_rotation,
             "the trunk's angular rate and acceleration in the load's and links' acceleration");
    a->Visit("offset_prior_weight", &offset_prior_weight,
             "weight of the prior 'CoM at the hands' centre' along the load's specific force",
             Range{1e-6, 100.0});
    a->Visit("jacobian_damping", &jacobian_damping,
             "damping of the hand-force least squares [m]", Range{0.0, 1.0});
    a->Visit("max_mass", &max_mass, "largest mass estimate [kg]", Range{0.0, 1000.0});
  }
};

/// One tick of what the estimator reads.
struct PayloadEstimatorInput {
  std::array<Vec3, kNumArms> q{Vec3::Zero(), Vec3::Zero()};    // rad, arm joint angles
  std::array<Vec3, kNumArms> qd{Vec3::Zero(), Vec3::Zero()};   // rad/s
  std::array<Vec3, kNumArms> tau{Vec3::Zero(), Vec3::Zero()};  // N m, applied arm torques
  Mat3 R_WB = Mat3::Identity();  // trunk orientation (the gravity direction in B)
  Vec3 accel_B = Vec3::Zero();   // m/s^2, IMU specific force in B (a - g), used with
                                 // use_imu_acceleration
  Vec3 gyro_B = Vec3::Zero();    // rad/s, trunk angular velocity in B, used with
                                 // use_trunk_rotation
};

/// The estimate after a tick.
struct PayloadEstimate {
  bool held = false;            // pick detected and no drop since
  double mass = 0.0;            // kg, least-squares mass, clamped to [0, max_mass]
  Vec3 p_BO = Vec3::Zero();     // m, load CoM from the trunk origin, in B (the hands' centre
                                // while nothing is held)
  Vec3 p_B_hands = Vec3::Zero();     // m, the hands' centre in B
  Vec3 F_hands_B = Vec3::Zero();     // N, this tick's total force of the hands on the load, B
  Vec3 phi_B = Vec3::Zero();         // m/s^2, the load's specific force used this tick, B
};

/// Recursive least-squares payload estimator on the arm torques (see the file comment).
class PayloadEstimator {
 public:
  /// model must have arms; dt [s] is the update period.
  PayloadEstimator(const model::RobotModel& model, const PayloadEstimatorConfig& config,
                   double dt);

  /// Forgets everything: zero mass, nothing held.
  void Reset();
  /// One tick. No heap.
  void Update(const PayloadEstimatorInput& input);

  const PayloadEstimate& estimate() const { return estimate_; }
  const PayloadEstimatorConfig& config() const { return config_; }

 private:
  // a link's CoM (B) and the linear Jacobian of that point, columns the arm's joints
  struct LinkComJacobian {
    Vec3 p_BC = Vec3::Zero();
    Mat3 J = Mat3::Zero();
  };
  // of link `link` of arm `arm` from the kinematics in kin_ (computed for that arm)
  LinkComJacobian LinkCom(int arm, int link) const;

  const model::RobotModel* model_;
  PayloadEstimatorConfig config_;
  double lambda_ = 0.99;          // forgetting factor per tick
  double beta_ = 0.05;            // low-pass gain per tick
  bool first_ = true;             // the filters start at the first input
  // filtered signals per arm: joint torque minus damping, joint rate, hand velocity and the
  // links' CoM velocities (B, relative to the trunk)
  std::array<Vec3, kNumArms> tau_f_{Vec3::Zero(), Vec3::Zero()};
  std::array<Vec3, kNumArms> qd_f_{Vec3::Zero(), Vec3::Zero()};
  std::array<Vec3, kNumArms> v_f_{Vec3::Zero(), Vec3::Zero()};
  std::array<std::array<Vec3, kArmJoints>, kNumArms> v_link_f_{};
  Vec3 f_f_ = Vec3::Zero();       // filtered specific force of the trunk origin
  Vec3 w_f_ = Vec3::Zero();       // filtered trunk rate
  // decayed sums of the least squares: mass (scalar), first moment (3 x 3)
  double s_ff_ = 0.0;             // sum |phi|^2
  double s_fy_ = 0.0;             // sum phi . F
  Mat3 a_c_ = Mat3::Zero();       // sum [phi]x^T [phi]x + w^2 phi phi^T
  Vec3 b_c_ = Vec3::Zero();       // sum -[phi]x^T M
  Vec3 b_prior_ = Vec3::Zero();   // sum w^2 phi phi^T p_mid
  model::ArmKinematics kin_;
  PayloadEstimate estimate_;
};

}  // namespace hector::control

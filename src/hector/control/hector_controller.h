// The product controller (SPEC sections 2, 7, 8): state machine, gait scheduler, the
// force-and-moment MPC at a configurable rate (latest plan held in between), stance legs by
// tau = -J^T w, swing legs by Raibert footholds and Cartesian PD, arms by Cartesian PD, and the
// torque limits last. It reads only robot::Sensors and writes robot::JointCommand: it never
// sees the simulator. Compute() does not allocate after Setup().
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include "hector/common/types.h"
#include "hector/common/visit.h"
#include "hector/control/arm_control.h"
#include "hector/control/contact_estimator.h"
#include "hector/control/friction_estimator.h"
#include "hector/control/fsm/fsm.h"
#include "hector/control/step_recovery.h"
#include "hector/control/gains_config.h"
#include "hector/control/ground_plane.h"
#include "hector/control/joint_limits.h"
#include "hector/control/leg_momentum_plan.h"
#include "hector/control/payload_estimator.h"
#include "hector/control/swing_leg.h"
#include "hector/estimation/state_source.h"
#include "hector/control/wrench_observer.h"
#include "hector/gait/gait_scheduler.h"
#include "hector/gait/load_schedule.h"
#include "hector/model/kinematics.h"
#include "hector/model/robot_model.h"
#include "hector/mpc/force_mpc.h"
#include "hector/mpc/mpc_config.h"
#include "hector/robot/robot_interface.h"

namespace hector::control {

/// Controller settings (config/controller.yaml).
struct ControllerConfig {
  double mpc_rate_hz = 200.0;      // MPC solves per second (100 to 1000), plan held between
  // MPC compute latency (SPEC section 14): a plan solved at tick k is applied from the first
  // tick at or after k + mpc_latency_s (whole ticks, rounded up); the MPC then predicts from
  // the state expected at that time (SRBD over the delay with the wrenches applied meanwhile)
  double mpc_latency_s = 0.001;    // s; 0.001 = one tick, the measured solve time rounded up
  bool mpc_latency_prediction = true;  // predict the state over the latency
  // false: the yaw rate (W z) is held at its measured value over the delay, the rest is
  // predicted. Measured at 5 ms (docs/mpc_model.md section 5): the SRBD's yaw-rate prediction
  // is only 7 % closer than holding it (RMS error 0.062 against 0.067 rad/s, biped_turn) and
  // costs the yaw loop 0.02 rad/s of RMSE (biped_turn 0.257 against 0.238)
  bool mpc_latency_predict_yaw_rate = false;
  double start_time = 0.0;         // s, passive until then, then stand up
  double stand_up_time = 1.0;      // s, joint blend to the nominal stance
  double stand_up_kp = 500.0;      // N m/rad, joint PD during the stand-up (legs)
  double stand_up_kd = 8.0;        // N m s/rad
  double damping_kd = 3.0;         // N m s/rad, damping state
  int max_mpc_failures = 25;       // consecutive failed MPC solves before damping
  // stale state: damping when the sensors' time has not advanced for longer than this (a
  // robot link that stopped sending); 0 = off
  double max_state_age_s = 0.005;  // s
  double fall_tilt = 0.6;          // rad, |roll| or |pitch| of the estimate (SPEC section 10)
  double fall_height = 0.30;       // m, trunk height above the stance feet (SPEC section 10)
  double walk_speed_deadband = 0.02;  // m/s, |v| below which no walking is requested
  double max_vx = 0.8;             // m/s, command limits
  double max_vy = 0.3;
  double max_yaw_rate = 2.5;       // rad/s
  double com_height = 0.0;         // m, CoM height above the feet; 0 = model's nominal
  // contact handling: a scheduled touchdown counts only once the foot is down, a scheduled
  // liftoff waits until the other foot is down (the MPC and the legs use the actual phases)
  bool touchdown_detection = true;
  double contact_height = 0.01;    // m, foot above the stance foot's height that counts as down
  double max_touchdown_delay = 0.08;  // s, a late foot counts as down after this long
  // walking: integral action on the horizontal speed error (yaw frame); the MPC and the
  // footholds get v_cmd + k_i * integral of (v_cmd - v), which removes the 8 % steady speed
  // deficit of the MPC's small velocity weight
  double speed_integral_gain = 1.0;   // 1/s
  double speed_integral_limit = 0.2;  // m/s, largest speed correction
  // the same for the yaw rate (W z): the MPC's yaw reference restarts at the measured yaw
  // every update, so a steady yaw-rate deficit (8 % turning at 2 rad/s) is not corrected
  // otherwise
  double yaw_rate_integral_gain = 1.0;   // 1/s
  double yaw_rate_integral_limit = 0.4;  // rad/s, largest yaw-rate correction
  // balance: CoM set point ahead of the feet's midpoint (yaw frame). The support of a line
  // foot is [-l_h, l_t] = [-0.05, 0.09] m about the ankle (0 keeps the CoM above the feet)
  double stance_com_offset_x = 0.0;  // m
  // external-wrench observer (sustained pushes): estimate, MPC use and balance lean
  ExternalWrenchConfig external_wrench;
  // the ground under the feet, estimated blind from the footholds (slopes, slats)
  GroundPlaneConfig ground_plane;
  // the MPC's friction coefficient, lowered when stance feet slip (wet grass)
  FrictionEstimatorConfig friction;
  // stepping when a push moves the capture point out of the feet's support (standing)
  StepRecoveryConfig step_recovery;
  // online payload estimate from the arm torques (payload_estimator.h)
  PayloadEstimatorConfig payload_estimator;

  template <typename Archive>
  void Visit(Archive* a) {
    a->Visit("mpc_rate_hz", &mpc_rate_hz, "MPC solve rate [Hz]", Range{10, 1000});
    a->Visit("mpc_latency_s", &mpc_latency_s,
             "MPC compute latency: a plan is applied this long after its solve [s]",
             Range{0.0, 0.1});
    a->Visit("mpc_latency_prediction", &mpc_latency_prediction,
             "the MPC starts from the state predicted over the latency");
    a->Visit("mpc_latency_predict_yaw_rate", &mpc_latency_predict_yaw_rate,
             "the prediction over the latency includes the yaw rate (false: held)");
    a->Visit("start_time", &start_time, "passive until this time [s]", Range{0, 1e4});
    a->Visit("stand_up_time", &stand_up_time, "stand-up blend duration [s]", Range{0, 20});
    a->Visit("stand_up_kp", &stand_up_kp, "stand-up joint stiffness [N m/rad]", Range{0, 5000});
    a->Visit("stand_up_kd", &stand_up_kd, "stand-up joint damping [N m s/rad]", Range{0, 200});
    a->Visit("damping_kd", &damping_kd, "damping-state joint damping [N m s/rad]",
             Range{0, 200});
    a->Visit("max_mpc_failures", &max_mpc_failures,
             "consecutive failed MPC solves before damping", Range{1, 100000});
    a->Visit("max_state_age_s", &max_state_age_s,
             "damping when no new robot state arrived for longer than this [s] (0: off)",
             Range{0, 10});
    a->Visit("fall_tilt", &fall_tilt, "fall detector tilt limit [rad]", Range{0.05, 3.2});
    a->Visit("fall_height", &fall_height, "fall detector trunk height above feet [m]",
             Range{0.0, 2.0});
    a->Visit("walk_speed_deadband", &walk_speed_deadband,
             "speed below which no walking is requested [m/s]", Range{0, 1});
    a->Visit("max_vx", &max_vx, "forward speed limit [m/s]", Range{0, 5});
    a->Visit("max_vy", &max_vy, "lateral speed limit [m/s]", Range{0, 5});
    a->Visit("max_yaw_rate", &max_yaw_rate, "yaw rate limit [rad/s]", Range{0, 10});
    a->Visit("com_height", &com_height, "CoM height above the feet [m] (0: nominal)",
             Range{0, 2});
    a->Visit("touchdown_detection", &touchdown_detection,
             "stance starts at the detected touchdown, liftoff waits for the other foot");
    a->Visit("contact_height", &contact_height,
             "foot height above the stance foot counted as touchdown [m]", Range{0, 0.2});
    a->Visit("max_touchdown_delay", &max_touchdown_delay,
             "a late foot counts as down after this long [s]", Range{0, 1});
    a->Visit("speed_integral_gain", &speed_integral_gain,
             "walking speed error integral gain [1/s]", Range{0, 100});
    a->Visit("yaw_rate_integral_gain", &yaw_rate_integral_gain,
             "walking yaw-rate error integral gain [1/s]", Range{0, 100});
    a->Visit("yaw_rate_integral_limit", &yaw_rate_integral_limit,
             "largest walking yaw-rate correction [rad/s]", Range{0, 5});
    a->Visit("speed_integral_limit", &speed_integral_limit,
             "largest walking speed correction [m/s]", Range{0, 2});
    a->Visit("stance_com_offset_x", &stance_com_offset_x,
             "balance CoM set point ahead of the feet's midpoint [m]", Range{-0.2, 0.2});
    a->Visit("external_wrench", &external_wrench,
             "external-wrench observer: estimate, use in the MPC, lean into pushes");
    a->Visit("friction", &friction,
             "friction estimate: the MPC's mu drops when stance feet slip, then recovers");
    a->Visit("ground_plane", &ground_plane,
             "ground plane estimated from the footholds: height and pitch reference, foot tilt");
    a->Visit("step_recovery", &step_recovery,
             "recovery steps when the capture point leaves the support polygon (standing)");
    a->Visit("payload_estimator", &payload_estimator,
             "online payload mass and CoM estimate from the arm joint torques");
  }
};

/// Operator command (yaw frame Y velocities).
struct OperatorCommand {
  double vx = 0.0;        // m/s
  double vy = 0.0;        // m/s
  double yaw_rate = 0.0;  // rad/s
  double height = 0.0;    // m, CoM height above the feet; 0 = nominal
  gait::GaitId gait = gait::GaitId::kStanding;  // kStanding with a nonzero velocity = walk
  bool damp = false;      // e-stop
  bool reset = false;     // the way back from damping: damping -> passive -> stand up ->
                          // balance (a key, a gamepad button, the link's reset mode)
};

/// Arm command (humanoid form): hand targets in the trunk frame B, set each tick beside the
/// OperatorCommand (from the scenario's command script, scenario/command_script.h). A hand
/// without a target holds its nominal pose. Targets beyond the arm's reach are pulled back
/// onto it (ArmController::ClampToReach) and counted in the telemetry.
struct ArmCommand {
  std::array<bool, kNumArms> active{false, false};               // the hand has a target
  std::array<Vec3, kNumArms> p_BE{Vec3::Zero(), Vec3::Zero()};   // m, hand target, B
  std::array<Vec3, kNumArms> v_BE{Vec3::Zero(), Vec3::Zero()};   // m/s, feed-forward, B
};

/// The payload as the controller uses it in one tick (SPEC section 4, issue #15 item 3): the
/// MPC (m_o, r_o and sigma_o of step 0), the wrench observer's known wrench, the latency
/// prediction, the arms' load and the balance set point all read this one struct, which
/// HectorController::UpdatePayload() fills each tick from the load schedule (held, m_o) and
/// the hands' forward kinematics (r_o). An online estimate replaces held and mass there.
struct PayloadState {
  bool held = false;          // sigma_o now
  double mass = 0.0;          // m_o now [kg]
  Vec3 r_o_B = Vec3::Zero();  // m, payload CoM from the robot CoM (the MPC's p_c), in B
  Vec3 v_o_B = Vec3::Zero();  // m/s, the hands' midpoint velocity relative to the trunk, in B
  int entry = -1;             // the load schedule's entry held now (-1: none)
};

/// What the controller did this tick, for logs and plots.
struct ControllerTelemetry {
  FsmState state = FsmState::kPassive;
  mpc::WrenchVector wrench_W = mpc::WrenchVector::Zero();  // MPC [F1; F2; M1; M2], W
  Vec3 p_WC = Vec3::Zero();       // estimated CoM
  Vec3 v_WC = Vec3::Zero();
  Vec3 rpy = Vec3::Zero();
  Vec3 p_ref_W = Vec3::Zero();    // reference CoM of the first MPC step
  Vec3 v_ref_W = Vec3::Zero();
  double yaw_ref = 0.0;
  double yaw_rate_W = 0.0;
  std::array<bool, kNumLegs> stance{true, true};
  std::array<Vec3, kNumLegs> foothold_W{Vec3::Zero(), Vec3::Zero()};
  std::array<Vec3, kNumLegs> p_WF{Vec3::Zero(), Vec3::Zero()};
  std::array<double, kNumLegs> foot_pitch{0.0, 0.0};  // rad, Z-Y-X pitch of each foot (W)
  Vec3 L_legs_W = Vec3::Zero();   // legs' joint-motion angular momentum (leg_momentum_plan.h),
                                  // measured [kg m^2/s]
  Vec3 L_legs_plan_W = Vec3::Zero();  // the same, as planned for now by the last MPC update
  Vec3 m_legs_W = Vec3::Zero();   // known leg moment of the last MPC's first step [N m]
  Vec2 ground_gradient = Vec2::Zero();  // estimated ground dz/dx, dz/dy (W)
  double ground_height = 0.0;     // m, estimated ground height under the CoM
  double mu = 0.0;                // friction coefficient of the last MPC update, along the soles
  double mu_lateral = 0.0;        // ... and across them
  bool step_recovery = false;     // stepping to recover (step_recovery.h)
  double cp_outside = 0.0;        // m, capture point outside the stance feet's support
  Vec3 f_ext_W = Vec3::Zero();    // observer's external force estimate [N] (0 when off)
  Vec3 m_ext_W = Vec3::Zero();    // observer's external moment estimate [N m]
  PayloadState payload;           // the payload as the controller used it this tick
  bool f_ext_used = false;        // the estimate entered this tick's MPC
  double mpc_solve_s = 0.0;       // total time of the last MPC update
  std::int64_t mpc_updates = 0;   // MPC updates so far (one per solve attempt)
  int mpc_status = 0;             // mpc::MpcStatus of the last update
  std::int64_t mpc_failures = 0;
  LimitsReport limits;
  // arms (humanoid form): hand targets after the reach clamp and the hands, both in B
  std::array<Vec3, kNumArms> p_BE_des{Vec3::Zero(), Vec3::Zero()};  // m
  std::array<Vec3, kNumArms> p_BE{Vec3::Zero(), Vec3::Zero()};      // m, from the joint angles
  std::int64_t hand_target_clamps = 0;  // ticks x hands with a target beyond reach so far
  PayloadEstimate payload_estimate;  // online payload estimate (mass 0 without arms)
};

class HectorController {
 public:
  HectorController() = default;
  HectorController(const HectorController&) = delete;
  HectorController& operator=(const HectorController&) = delete;

  /// Allocates everything. Throws ConfigError on inconsistent configs.
  void Setup(const model::RobotModel& model, const ControllerConfig& config,
             const mpc::MpcConfig& mpc_config, const GainsConfig& gains,
             const gait::GaitLibrary& gaits, double control_period);

  void SetCommand(const OperatorCommand& command) { command_ = command; }
  /// The payloads of the run in time order (pick and drop times, masses, offsets from the
  /// hands); the MPC's horizon sees them (sigma_o[k], m_o[k]). Setup-time only.
  void SetLoadSchedule(const gait::LoadSchedule& schedule) { load_ = schedule; }
  const gait::LoadSchedule& load_schedule() const { return load_; }
  /// The payload of the last tick (UpdatePayload()).
  const PayloadState& payload() const { return payload_; }
  /// Hand targets from now on (ignored by the biped form).
  void SetArmCommand(const ArmCommand& command) { arm_command_ = command; }
  /// The arm controller (null in the biped form).
  const ArmController* arms() const { return arms_.get(); }
  /// Where the payload comes from: the load schedule (kScenario, the default) or the online
  /// estimate, each tick (kEstimated; needs arms, else ConfigError). Setup-time only.
  void SetPayloadSource(PayloadSource source);

  /// One 1 kHz tick: the sensors and the trunk state of the state source in (the estimator's
  /// on a robot), command out. No heap allocation.
  void Compute(const robot::Sensors& sensors, const estimation::BaseState& base,
               robot::JointCommand* command);
  /// The contact trust of each foot after the last tick, for the state source's next update.
  const estimation::FootContactHint& contact_hint() const { return contact_hint_; }

  FsmState state() const { return state_; }
  /// Why the controller is in damping (kNone in any other state).
  DampingCause damping_cause() const { return damping_cause_; }
  /// Control ticks since the sensors' time last advanced (0 while the state is fresh).
  std::int64_t stale_ticks() const { return stale_ticks_; }
  const ControllerTelemetry& telemetry() const { return telemetry_; }
  const mpc::ForceMpc& mpc() const { return *mpc_; }
  const model::RobotModel& model() const { return model_; }
  /// Dump folder for every QP the MPC builds (empty: none). Setup-time only.
  void SetQpDumpFolder(const std::string& folder) { dump_folder_ = folder; }

 private:
  /// The pose-dependent quantities of this tick: legs, CoM, composite inertia, Euler angles.
  void UpdateKinematics(const robot::Sensors& sensors, const estimation::BaseState& base);
  bool InputsFinite(const robot::Sensors& sensors, const estimation::BaseState& base) const;
  /// Actual stance of each leg from the schedule and the detected touchdowns; true when a
  /// leg changed phase this tick.
  bool UpdateContacts(double t);
  void UpdateMpc(double t);
  /// payload_ at time t: held and m_o from the load schedule; r_o from the hands' forward
  /// kinematics at the measured arm joints (their midpoint plus the entry's offset_B, or the
  /// offset from the trunk origin without arms), relative to the robot CoM p_BC_, in B.
  void UpdatePayload(double t);
  /// The payload's sigma_o[k] and m_o[k] over the horizon from time t: the load schedule's,
  /// with step 0 (and the rest of the hold in progress) from payload_ (now).
  void FillPayloadHorizon(double t, double dt, int steps);
  /// Moves the CoM reference x_ref_ (steps 0..h) against the payload: the robot CoM goes
  /// back by c_k = m_o[k] / (m + m_o[k]) r_o so that the combined CoM of robot and payload
  /// stays above the feet (balance), or changes with the load only (walking). Not with
  /// payload_model off.
  void ShiftReferenceForPayload(int h);
  /// The payload as the MPC's model sees it now (none with payload_model off).
  bool PayloadModelled() const;
  void CommandLegs(double t, JointVector* tau);
  void CommandArms(double t, JointVector* tau);
  void EnterBalance();
  /// Whether the external-wrench estimate enters the MPC in the current state.
  bool UseExternalWrench() const;
  /// Feeds the observer the wrench commanded this tick (after CommandLegs).
  void UpdateObserver(double t);
  /// The MPC's start state and time: now, or predicted over the latency.
  void PredictOverLatency(double t, mpc::StateVector* x0) const;
  /// The legs' known moment -dL_q/dt at time t from the last plan (zero without one).
  Vec3 PlannedLegMoment(double t) const;
  /// Queues the MPC's new first wrench for tick tick_ + delay; applies what is due.
  void QueueWrench(const mpc::WrenchVector& wrench);
  void ApplyDueWrench();
  /// The legs' measured joint-motion angular momentum about the CoM (telemetry).
  Vec3 MeasuredLegMomentum() const;
  /// The ground normal the feet land with (the plane's, scaled by foot_gain) and the trunk
  /// pitch reference on the estimated ground at heading yaw.
  Vec3 FootGroundNormal() const;
  double GroundPitchReference(double yaw) const;
  /// Runs the payload estimator on this tick's arm torques; with PayloadSource::kEstimated
  /// the tick's payload (held, m_o, r_o) is the estimate (after UpdateKinematics).
  void UpdatePayloadEstimate(const robot::Sensors& sensors);
  /// Swing apex of the gait in effect at t [m].
  double SwingApex(double t) const;

  model::RobotModel model_;
  ControllerConfig config_;
  GainsConfig gains_;
  std::unique_ptr<mpc::ForceMpc> mpc_;
  gait::GaitScheduler gait_;
  gait::HorizonSchedule schedule_;
  mpc::FootPlan foot_plan_;
  std::array<std::unique_ptr<SwingLeg>, kNumLegs> swing_;
  std::unique_ptr<ArmController> arms_;
  std::unique_ptr<JointLimiter> limiter_;
  std::array<Vec3, kNumArms> hand_target_B_{Vec3::Zero(), Vec3::Zero()};  // nominal, B
  ArmCommand arm_command_;
  double control_period_ = 0.001;
  int mpc_every_ = 5;
  // MPC latency: wrenches solved but not applied yet (ring buffer, oldest first)
  static constexpr int kMaxLatencyTicks = 128;
  struct PendingWrench {
    std::int64_t tick = 0;  // first tick it applies
    mpc::WrenchVector wrench_W = mpc::WrenchVector::Zero();
  };
  int latency_ticks_ = 1;
  std::array<PendingWrench, kMaxLatencyTicks + 1> pending_{};
  int pending_head_ = 0, pending_count_ = 0;
  mpc::WrenchVector applied_wrench_W_ = mpc::WrenchVector::Zero();  // the one applied now
  bool have_wrench_ = false;
  int num_joints_ = 0;
  std::int64_t tick_ = 0;
  std::string dump_folder_;

  FsmState state_ = FsmState::kPassive;
  double state_entry_time_ = 0.0;
  double last_sensor_time_ = -1e300;   // s, the newest sensors' time seen
  std::int64_t stale_ticks_ = 0;       // ticks since it last advanced
  JointVector q_stand_start_ = JointVector::Zero();
  OperatorCommand command_;
  gait::LoadSchedule load_;
  DampingCause damping_cause_ = DampingCause::kNone;
  StepRecovery recovery_;
  PayloadState payload_;
  PayloadSource payload_source_ = PayloadSource::kScenario;
  std::unique_ptr<PayloadEstimator> payload_estimator_;  // null without arms
  mpc::StanceSetpoint setpoint_;
  Vec3 balance_p_W_ = Vec3::Zero();  // balance CoM set point before the lean into pushes
  WrenchObserver observer_;

  // estimated state of this tick
  estimation::BaseState base_;  // the state source's trunk state of this tick
  estimation::FootContactHint contact_hint_;
  JointVector q_ = JointVector::Zero();
  JointVector qd_ = JointVector::Zero();
  Vec3 p_WC_ = Vec3::Zero();
  Vec3 v_WC_ = Vec3::Zero();
  Vec3 rpy_ = Vec3::Zero();
  Vec3 p_BC_ = Vec3::Zero();           // m, whole-robot CoM in B at the current pose
  Mat3 inertia_B_ = Mat3::Identity();  // kg m^2, the MPC's SRBD inertia at the current pose
  Eigen::MatrixXd x_ref_;              // 13 x (h + 1), this update's MPC reference
  mpc::LegMomentumPlan leg_plan_;      // the legs' planned momentum over the horizon
  double leg_plan_time_ = 0.0;         // s, the time leg_plan_.L_W[0] refers to
  double leg_plan_dt_ = 0.02;          // s, its step
  std::array<model::LegKinematics, kNumLegs> legs_{};
  std::array<bool, kNumLegs> stance_{true, true};
  std::array<Vec3, kNumLegs> foothold_W_{Vec3::Zero(), Vec3::Zero()};
  std::array<double, kNumLegs> touchdown_yaw_{0.0, 0.0};
  std::array<gait::LegPhase, kNumLegs> phase_{};
  std::array<double, kNumLegs> late_s_{0.0, 0.0};       // s, past a scheduled touchdown
  std::array<bool, kNumLegs> liftoff_{false, false};     // lifted off this tick
  ContactEstimator contact_;                             // touchdown and liftoff of each foot
  GroundPlaneEstimator ground_;                          // the ground plane under the feet
  FrictionEstimator friction_;                           // the MPC's friction coefficient
  std::array<FootContact, kNumLegs> contacts_;
  JointVector tau_applied_ = JointVector::Zero();        // N m, the torques of the last tick
  Vec2 speed_correction_Y_ = Vec2::Zero();  // m/s, integral of the walking speed error
  double yaw_rate_correction_ = 0.0;        // rad/s, integral of the walking yaw-rate error
  double last_mpc_time_ = -1.0;             // s, time of the last MPC update
  double com_height_ = 0.46;
  ControllerTelemetry telemetry_;
};

}  // namespace hector::control

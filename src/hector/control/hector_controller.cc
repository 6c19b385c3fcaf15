#include "hector/control/hector_controller.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <cstdio>

#include "hector/common/error.h"
#include "hector/common/rotation.h"
#include "hector/control/balance_setpoint.h"
#include "hector/control/stance_leg.h"
#include "hector/control/yaw_frame.h"
#include "hector/model/leg_motion.h"
#include "hector/model/srbd_params.h"
#include "hector/mpc/contact_constraints.h"
#include "hector/mpc/reference.h"

namespace hector::control {
namespace {

bool AllFinite(const JointVector& v, int n) {
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(v(i))) return false;
  }
  return true;
}

template <typename Derived>
bool AllFinite(const Eigen::MatrixBase<Derived>& v) {
  return v.allFinite();
}

}  // namespace

void HectorController::Setup(const model::RobotModel& model, const ControllerConfig& config,
                             const mpc::MpcConfig& mpc_config, const GainsConfig& gains,
                             const gait::GaitLibrary& gaits, double control_period) {
  model_ = model;
  config_ = config;
  gains_ = gains;
  recovery_ = StepRecovery(config.step_recovery);
  control_period_ = control_period;
  num_joints_ = model_.num_joints();
  mpc_every_ = std::max(1, static_cast<int>(std::lround(1.0 / (config.mpc_rate_hz * control_period))));

  // SRBD parameters from the MJCF-derived model (SPEC section 3), overridable in config
  const model::SrbdParameters srbd = model::ComputeSrbdParameters(model_);
  mpc::SrbdParams from_model;
  from_model.mass = srbd.mass;
  from_model.inertia_B = srbd.inertia_B;
  from_model.toe_length = model_.toe_length;
  from_model.heel_length = model_.heel_length;
  mpc::SrbdParams params;
  for (const std::string& w : mpc::ResolveSrbdParams(from_model, mpc_config, &params)) {
    std::fprintf(stderr, "warning: %s\n", w.c_str());
  }
  mpc_ = std::make_unique<mpc::ForceMpc>();
  mpc_->Setup(mpc_config, params);
  x_ref_ = Eigen::MatrixXd::Zero(mpc::kStateSize, mpc_config.horizon + 1);
  // MPC latency in whole control ticks, rounded up
  latency_ticks_ = static_cast<int>(std::ceil(config.mpc_latency_s / control_period - 1e-9));
  if (latency_ticks_ > kMaxLatencyTicks) {
    throw ConfigError("", 0, "controller.mpc_latency_s",
                      "more than " + std::to_string(kMaxLatencyTicks) + " control ticks");
  }
  pending_count_ = 0;
  have_wrench_ = false;
  // which axes the legs' momentum covers (the SRBD inertia leaves the legs out there)
  leg_plan_ = mpc::LegMomentumPlan{};
  if (mpc_config.leg_momentum == mpc::LegMomentum::kYaw) leg_plan_.axes = Vec3(0.0, 0.0, 1.0);
  if (mpc_config.leg_momentum == mpc::LegMomentum::kFull) leg_plan_.axes = Vec3::Ones();

  gait_.Setup(gaits, 0.0);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    swing_[leg] = std::make_unique<SwingLeg>(model_, leg, gains_.swing);
  }
  if (model_.has_arms) {
    arms_ = std::make_unique<ArmController>(model_, gains_.arm);
    for (int arm = 0; arm < kNumArms; ++arm) {
      hand_target_B_[arm] = arms_->HandPosition(arm, model::ArmJointsOf(model_.q_nominal, arm));
    }
  }
  if (model_.has_arms) {
    payload_estimator_ =
        std::make_unique<PayloadEstimator>(model_, config.payload_estimator, control_period);
  }
  limiter_ = std::make_unique<JointLimiter>(model_, gains_.limits);
  com_height_ = config.com_height > 0.0 ? config.com_height : model_.nominal_com_height;
  ContactEstimatorConfig contact_config;
  contact_config.detection = config.touchdown_detection;
  contact_config.contact_height = config.contact_height;
  contact_config.max_touchdown_delay = config.max_touchdown_delay;
  contact_config.robot_mass = model_.total_mass;
  contact_.Setup(contact_config, control_period);
  ground_.Setup(config.ground_plane);
  friction_.Setup(config.friction, mpc_config.mu, 0.5 * model_.total_mass * kGravity);
  contact_hint_ = estimation::FootContactHint{};
  state_ = FsmState::kPassive;
  last_sensor_time_ = -1e300;
  stale_ticks_ = 0;
  tick_ = 0;
}

bool HectorController::InputsFinite(const robot::Sensors& s,
                                    const estimation::BaseState& base) const {
  return AllFinite(s.joints.q, num_joints_) && AllFinite(s.joints.qd, num_joints_) &&
         AllFinite(s.imu.gyro_B) && AllFinite(s.imu.accel_B) && AllFinite(base.p_WB) &&
         AllFinite(base.R_WB) && AllFinite(base.v_WB) && AllFinite(base.w_W) &&
         std::isfinite(s.time);
}

void HectorController::UpdateKinematics(const robot::Sensors& s,
                                        const estimation::BaseState& base) {
  base_ = base;
  q_ = s.joints.q;
  qd_ = s.joints.qd;
  tau_applied_ = s.joints.tau;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    model::ComputeLegKinematics(model_, leg, model::LegJointsOf(q_, leg), base_.p_WB,
                                base_.R_WB, &legs_[leg]);
  }
  // CoM from the joint angles and the base pose (legs' own motion neglected in v_WC)
  const model::MassProperties mp = model::ComputeMassProperties(model_, q_);
  p_BC_ = mp.p_BC;
  // the MPC's inertia: the whole robot's composite inertia at this pose (the legs' motion
  // relative to the trunk is the known term of leg_momentum_plan.h)
  inertia_B_ = mp.inertia_B;
  const Vec3 r_W = base_.R_WB * mp.p_BC;
  p_WC_ = base_.p_WB + r_W;
  v_WC_ = base_.v_WB + base_.w_W.cross(r_W);
  rpy_ = EulerZyxFromRotation(base_.R_WB);
}

void HectorController::SetPayloadSource(PayloadSource source) {
  if (source == PayloadSource::kEstimated && !payload_estimator_) {
    throw ConfigError("", 0, "control.payload_source",
                      "estimated needs the arms' torques (humanoid form); the biped has none");
  }
  payload_source_ = source;
}

void HectorController::UpdatePayloadEstimate(const robot::Sensors& s) {
  if (!payload_estimator_) return;
  PayloadEstimatorInput in;
  for (int arm = 0; arm < kNumArms; ++arm) {
    in.q[arm] = model::ArmJointsOf(q_, arm);
    in.qd[arm] = model::ArmJointsOf(qd_, arm);
    in.tau[arm] = model::ArmJointsOf(s.joints.tau, arm);
  }
  in.R_WB = base_.R_WB;
  in.accel_B = s.imu.accel_B;
  in.gyro_B = s.imu.gyro_B;
  payload_estimator_->Update(in);
  const PayloadEstimate& e = payload_estimator_->estimate();
  telemetry_.payload_estimate = e;
}

void HectorController::EnterBalance() {
  // stance set point: CoM above the middle of the feet at the commanded height, current yaw
  const double height = command_.height > 0.0 ? command_.height : com_height_;
  setpoint_.p_W = StanceComSetpoint({legs_[kLeft].p_WE, legs_[kRight].p_WE}, rpy_.z(), height,
                                    config_.stance_com_offset_x);
  // from the stand-up the ground starts at the feet; from walking it is kept (a slope)
  if (state_ != FsmState::kWalk) ground_.Reset({legs_[kLeft].p_WE, legs_[kRight].p_WE});
  setpoint_.rpy = Vec3(0.0, GroundPitchReference(rpy_.z()), rpy_.z());
  setpoint_.ground_gradient.setZero();
  balance_p_W_ = setpoint_.p_W;
  contact_.Reset(stance_, {legs_[kLeft].p_WE, legs_[kRight].p_WE});
  for (int leg = 0; leg < kNumLegs; ++leg) swing_[leg]->Reset();
  // the observer starts (again) at the current momentum with a zero estimate
  const Mat3 inertia_W = base_.R_WB * mpc_->params().inertia_B * base_.R_WB.transpose();
  observer_.Reset(mpc_->params().mass, v_WC_, inertia_W, base_.w_W);
}

bool HectorController::UseExternalWrench() const {
  const ExternalWrenchUse use = config_.external_wrench.use;
  if (use == ExternalWrenchUse::kOff || !observer_.active()) return false;
  if (use == ExternalWrenchUse::kAlways) {
    return state_ == FsmState::kBalance || state_ == FsmState::kWalk;
  }
  return state_ == FsmState::kBalance;
}

bool HectorController::PayloadModelled() const {
  return payload_.held && payload_.mass > 0.0 &&
         mpc_->config().payload_model != mpc::PayloadModel::kOff;
}

void HectorController::UpdatePayload(double t) {
  if (payload_source_ == PayloadSource::kEstimated && payload_estimator_) {
    // the online estimate (payload_estimator.h): held from its pick detection on, with no
    // known drop (the estimator cannot see the future); its CoM from the robot's CoM
    const PayloadEstimate& e = payload_estimator_->estimate();
    payload_.entry = -1;
    payload_.held = e.held;
    payload_.mass = e.held ? e.mass : 0.0;
    payload_.v_o_B.setZero();
    for (int arm = 0; arm < kNumArms; ++arm) {
      model::ArmKinematics kin;
      model::ComputeArmKinematics(model_, arm, model::ArmJointsOf(q_, arm), &kin);
      payload_.v_o_B += kin.J_B.topRows<3>() * model::ArmJointsOf(qd_, arm) / kNumArms;
    }
    payload_.r_o_B = e.p_BO - p_BC_;
    return;
  }
  const int entry = load_.EntryAt(t);
  payload_.entry = entry;
  payload_.held = entry >= 0;
  payload_.mass = entry >= 0 ? load_.entry(entry).MassAt(t) : 0.0;
  const Vec3 offset_B = entry >= 0 ? load_.entry(entry).offset_B : Vec3::Zero();
  // the payload's centre in B: the hands' midpoint (measured arm joints) plus the grasp
  // offset, or the strap offset from the trunk origin on a robot without arms
  Vec3 p_BO = offset_B;
  payload_.v_o_B.setZero();
  if (arms_) {
    for (int arm = 0; arm < kNumArms; ++arm) {
      model::ArmKinematics kin;
      model::ComputeArmKinematics(model_, arm, model::ArmJointsOf(q_, arm), &kin);
      p_BO += kin.p_BE / kNumArms;
      payload_.v_o_B += kin.J_B.topRows<3>() * model::ArmJointsOf(qd_, arm) / kNumArms;
    }
  }
  // from the robot CoM the MPC uses (p_c = p_WB + R_WB p_BC)
  payload_.r_o_B = p_BO - p_BC_;
}

void HectorController::FillPayloadHorizon(double t, double dt, int steps) {
  load_.FillHorizon(t, dt, steps, &schedule_);
  // step 0 is the payload now; the hold in progress keeps now's mass (an estimate's) plus the
  // schedule's change over the horizon; without any entry (an estimate only) it holds
  const double scheduled_now = load_.MassAt(t);
  for (int k = 0; k < steps; ++k) {
    const double tk = t + k * dt + 1e-9;
    const bool same_hold = load_.size() == 0 || (k == 0) ||
                           (payload_.entry >= 0 && load_.EntryAt(tk) == payload_.entry);
    if (!same_hold) continue;
    schedule_.sigma_o[k] = payload_.held ? 1 : 0;
    schedule_.m_o[k] =
        payload_.held ? std::max(0.0, payload_.mass + (load_.MassAt(tk) - scheduled_now)) : 0.0;
  }
}

void HectorController::ShiftReferenceForPayload(int h) {
  if (mpc_->config().payload_model == mpc::PayloadModel::kOff) return;
  // the combined CoM c_k = m_o[k] / (m + m_o[k]) r_o from the robot CoM, r_o turning with
  // the reference yaw; the robot CoM reference moves by -c_k (horizontal) so that the
  // combined CoM stays where the set point puts the CoM: absolutely in balance, by the change
  // from now while walking (whose reference starts at the measured CoM)
  const double m = mpc_->params().mass;
  const Vec3 r_o_W = base_.R_WB * payload_.r_o_B;
  auto shift = [&](int k) -> Vec2 {
    const int j = std::min(k, h - 1);
    const double m_o = schedule_.sigma_o[j] ? schedule_.m_o[j] : 0.0;
    const Vec3 c_W = RotZ(x_ref_(mpc::kYaw, k) - rpy_.z()) * (m_o / (m + m_o) * r_o_W);
    return c_W.head<2>();
  };
  const Vec2 c_now = state_ == FsmState::kBalance ? Vec2::Zero() : shift(0);
  for (int k = 0; k <= h; ++k) {
    x_ref_.block<2, 1>(mpc::kPx, k) -= shift(k) - c_now;
  }
}

void HectorController::UpdateObserver(double t) {
  // the known wrench on the SRBD this tick: the commanded stance wrenches, gravity and the
  // payload's weight (the same terms as the MPC's model, SPEC section 4)
  // (with payload_model off the payload is not known: the observer sees its weight)
  const mpc::SrbdParams& params = mpc_->params();
  const bool held = PayloadModelled();
  const double m_o = held ? payload_.mass : 0.0;
  Vec3 force = Vec3(0.0, 0.0, -(params.mass + m_o) * kGravity);
  Vec3 moment = Vec3::Zero();
  if (held) moment += (base_.R_WB * payload_.r_o_B).cross(Vec3(0.0, 0.0, -m_o * kGravity));
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (!stance_[leg]) continue;
    const Vec3 F = telemetry_.wrench_W.segment<3>(3 * leg);
    const Vec3 M = telemetry_.wrench_W.segment<3>(6 + 3 * leg);
    force += F;
    moment += (legs_[leg].p_WE - p_WC_).cross(F) + M;
  }
  // the held payload moves with the robot: its momentum is the robot's, not an external
  // force (without this the observer reads -m_o a as a push whenever the CoM accelerates,
  // and its lean and force feed back into an oscillation: 8 kg fell at 8 s in carry_8kg)
  // and it swings on the arms (a stiff spring of the hands' PD): the observer tracks the
  // momentum of both, (m + m_o) times the velocity of their combined CoM
  Mat3 inertia_W = base_.R_WB * params.inertia_B * base_.R_WB.transpose();
  const Vec3 r_o_W = base_.R_WB * payload_.r_o_B;
  Vec3 v_W = v_WC_;
  if (held) {
    // the point payload's inertia about the robot CoM
    inertia_W += m_o * (r_o_W.squaredNorm() * Mat3::Identity() - r_o_W * r_o_W.transpose());
    const Vec3 v_WO = v_WC_ + base_.w_W.cross(r_o_W) + base_.R_WB * payload_.v_o_B;
    v_W = (params.mass * v_WC_ + m_o * v_WO) / (params.mass + m_o);
  }
  observer_.SetMass(params.mass + m_o, v_W);
  observer_.Update(config_.external_wrench, control_period_, v_W, inertia_W, base_.w_W, force,
                   moment);
}

Vec3 HectorController::FootGroundNormal() const {
  const Vec2 g = config_.ground_plane.foot_gain * ground_.plane().gradient;
  return Vec3(-g.x(), -g.y(), 1.0).normalized();
}

double HectorController::GroundPitchReference(double yaw) const {
  // ground rising ahead: nose up, a negative Z-Y-X pitch
  return -config_.ground_plane.pitch_gain * ground_.plane().RiseAlong(yaw);
}

double HectorController::SwingApex(double t) const {
  const double h = gait_.ScheduleAt(t).gait().swing_height;
  return h > 0.0 ? h : gains_.swing.apex_height;
}

Vec3 HectorController::MeasuredLegMomentum() const {
  model::TrunkMotion trunk;
  trunk.p_WB = base_.p_WB;
  trunk.R_WB = base_.R_WB;
  trunk.v_WB = base_.v_WB;
  trunk.w_W = base_.w_W;
  // the joint-rate part alone, as the plan (leg_momentum_plan.h): trunk and point at rest
  trunk.v_WB.setZero();
  trunk.w_W.setZero();
  Vec3 L = Vec3::Zero();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    L += model::ComputeLegMomentum(model_, leg, model::LegJointsOf(q_, leg),
                                   model::LegJointsOf(qd_, leg), trunk, p_WC_, Vec3::Zero())
             .angular_W;
  }
  return L;
}

bool HectorController::UpdateContacts(double t) {
  // one observation per foot: the schedule, the foot's motion from the state and the
  // encoders, the force its joint torques imply (contact_estimator.h)
  std::array<FootObservation, kNumLegs> obs;
  const bool standing = gait_.GaitAt(t) == gait::GaitId::kStanding;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    phase_[leg] = gait_.PhaseOf(leg, t);
    const gait::LegPhase& ph = phase_[leg];
    FootObservation& o = obs[leg];
    o.scheduled_contact = ph.contact;
    o.phase = ph.contact ? ph.stance_phase : ph.swing_phase;
    o.phase_duration = standing ? 0.0 : (ph.contact ? ph.stance_duration : ph.swing_duration);
    o.p_WF = legs_[leg].p_WE;
    o.v_WF = base_.v_WB + base_.w_W.cross(legs_[leg].p_WE - base_.p_WB) +
             legs_[leg].J_W.topRows<3>() * model::LegJointsOf(qd_, leg);
    o.f_W = FootForceFromTorques(model_, leg, model::LegJointsOf(q_, leg),
                                 model::LegJointsOf(tau_applied_, leg), base_.R_WB);
    if (config_.ground_plane.use && !standing) {
      o.expected_ground_W = ground_.plane().HeightAt(o.p_WF.x(), o.p_WF.y());
    }
  }
  contact_.Update(obs, &contacts_);
  std::array<bool, kNumLegs> contact{};
  for (int leg = 0; leg < kNumLegs; ++leg) contact[leg] = contacts_[leg].contact;
  ground_.Update(control_period_, contact, {legs_[kLeft].p_WE, legs_[kRight].p_WE},
                 {legs_[kLeft].R_WE, legs_[kRight].R_WE});
  std::array<double, kNumLegs> slip_speed{};
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec3 w_WF = base_.w_W + legs_[leg].J_W.bottomRows<3>() * model::LegJointsOf(qd_, leg);
    slip_speed[leg] = SoleSlipSpeed(obs[leg].v_WF, w_WF, legs_[leg].R_WE, model_.toe_length,
                                    model_.heel_length);
  }
  // the slope the robot stands on, along the soles and across them: the estimated plane's
  // (along and across the heading) and each stance sole's
  const Vec2& g = ground_.plane().gradient;
  const Vec2 g_Y = YawFrame(rpy_.z()).ToYaw(g);  // along the heading, across it
  const SoleSlope plane_slope{std::abs(g_Y.x()), std::abs(g_Y.y()), g.norm()};
  const Vec3 ground_normal = FootGroundNormal();
  std::array<SoleSlope, kNumLegs> sole_slopes{};
  for (int leg = 0; leg < kNumLegs; ++leg) {
    sole_slopes[leg] = SoleSlopes(mpc::SoleContactFrame(legs_[leg].R_WE, ground_normal));
  }
  std::array<double, kNumLegs> normal_force{};
  for (int leg = 0; leg < kNumLegs; ++leg) normal_force[leg] = obs[leg].f_W.z();
  friction_.Update(control_period_, contact, slip_speed, normal_force, plane_slope, sole_slopes);
  bool changed = false;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    liftoff_[leg] = contacts_[leg].liftoff;
    late_s_[leg] = contacts_[leg].late_s;
    changed = changed || contacts_[leg].contact != stance_[leg];
    stance_[leg] = contacts_[leg].contact;
    // the state estimator trusts a foot only in firm contact (ramps at touchdown and liftoff)
    contact_hint_.trust[leg] = contacts_[leg].contact ? contacts_[leg].trust : 0.0;
  }
  return changed;
}

void HectorController::PredictOverLatency(double t, mpc::StateVector* x0) const {
  x0->setZero();
  x0->segment<3>(mpc::kPx) = p_WC_;
  x0->segment<3>(mpc::kRoll) = rpy_;
  x0->segment<3>(mpc::kVx) = v_WC_;
  x0->segment<3>(mpc::kWx) = base_.w_W;
  (*x0)(mpc::kOne) = 1.0;
  if (!config_.mpc_latency_prediction || latency_ticks_ == 0 || !have_wrench_) return;
  // the SRBD of the MPC over the delay, one control tick at a time, with the wrench applied
  // at each tick (the one applied now, then the queued ones as they come due), the current
  // contacts and feet, the payload and the external-wrench estimate as the MPC sees them
  mpc::SrbdParams params = mpc_->params();
  if (mpc_->config().inertia_override.isZero()) params.inertia_B = inertia_B_;
  mpc::SrbdStepInput si;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    si.stance[leg] = stance_[leg];
    si.R_WF[leg] = mpc::SoleContactFrame(legs_[leg].R_WE, FootGroundNormal());
  }
  si.payload_held = payload_.held;
  si.payload_mass = payload_.mass;
  si.r_payload = base_.R_WB * payload_.r_o_B;
  si.payload_model = mpc_->config().payload_model;
  if (UseExternalWrench()) {
    si.f_ext_W = observer_.force_W();
    si.m_ext_W = observer_.moment_W();
  }
  mpc::WrenchVector u = applied_wrench_W_;
  int next = 0;  // next queued wrench
  mpc::SrbdStep step;
  for (int i = 0; i < latency_ticks_; ++i) {
    while (next < pending_count_ &&
           pending_[(pending_head_ + next) % pending_.size()].tick <= tick_ + i) {
      u = pending_[(pending_head_ + next) % pending_.size()].wrench_W;
      ++next;
    }
    si.rpy_lin = x0->segment<3>(mpc::kRoll);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      si.r_foot[leg] = legs_[leg].p_WE - x0->segment<3>(mpc::kPx);
    }
    si.m_legs_W = PlannedLegMoment(t + i * control_period_);
    mpc::LinearizeSrbdStep(params, si, control_period_, &step);
    mpc::StateVector dx = mpc::ContinuousDerivative(step, *x0, u);
    if (!config_.mpc_latency_predict_yaw_rate) dx(mpc::kWz) = 0.0;  // held (see the key)
    *x0 += control_period_ * dx;
  }
}

Vec3 HectorController::PlannedLegMoment(double t) const {
  // the last plan's -dL_q/dt at time t: its first interval, then its steps
  const mpc::LegMomentumPlan& p = leg_plan_;
  if (p.axes.isZero() || p.steps == 0 || t < leg_plan_time_) return Vec3::Zero();
  const double tau = t - leg_plan_time_;
  Vec3 m;
  if (p.first_dt > 0.0 && tau < p.first_dt) {
    m = -(p.L_first_W - p.L_W[0]) / p.first_dt;
  } else {
    const int k = static_cast<int>(tau / leg_plan_dt_);
    if (k >= p.steps) return Vec3::Zero();
    m = -(p.L_W[k + 1] - p.L_W[k]) / leg_plan_dt_;
  }
  return m.cwiseProduct(p.axes);
}

void HectorController::QueueWrench(const mpc::WrenchVector& wrench) {
  if (latency_ticks_ == 0 || !have_wrench_) {
    // no latency, or nothing applied yet (the first plan of a stance): apply at once
    pending_count_ = 0;
    applied_wrench_W_ = wrench;
    have_wrench_ = true;
    return;
  }
  if (pending_count_ == static_cast<int>(pending_.size())) {
    // cannot happen with at most one solve per tick; keep the newest
    pending_head_ = (pending_head_ + 1) % pending_.size();
    --pending_count_;
  }
  PendingWrench& p = pending_[(pending_head_ + pending_count_) % pending_.size()];
  p.tick = tick_ + latency_ticks_;
  p.wrench_W = wrench;
  ++pending_count_;
}

void HectorController::ApplyDueWrench() {
  while (pending_count_ > 0 && pending_[pending_head_].tick <= tick_) {
    applied_wrench_W_ = pending_[pending_head_].wrench_W;
    pending_head_ = (pending_head_ + 1) % pending_.size();
    --pending_count_;
  }
}

void HectorController::UpdateMpc(double t_now) {
  const mpc::MpcConfig& mc = mpc_->config();
  const int h = mc.horizon;
  const double dt = mc.dt;
  // the MPC plans from the time its plan will be applied (with the latency prediction)
  mpc::StateVector x0;
  PredictOverLatency(t_now, &x0);
  const double t = config_.mpc_latency_prediction && have_wrench_
                       ? t_now + latency_ticks_ * control_period_
                       : t_now;
  gait_.FillHorizon(t, dt, h, &schedule_);
  // the first step sees the actual contacts (late touchdown, delayed liftoff)
  for (int leg = 0; leg < kNumLegs; ++leg) schedule_.sigma[leg][0] = stance_[leg] ? 1 : 0;
  FillPayloadHorizon(t, dt, h);

  // footholds: current stance feet stay; swing feet land on their Raibert footholds; later
  // steps advance by one gait period of the commanded velocity
  const double yaw = rpy_.z();
  const gait::ContactSchedule& cs = gait_.ScheduleAt(t);
  const double period = cs.gait().standing ? 0.0 : cs.gait().period;
  const YawFrame yaw_frame(yaw);
  const Vec2 v_cmd_xy_W = yaw_frame.ToWorld(Vec2(command_.vx, command_.vy));
  const Vec3 v_cmd_W(v_cmd_xy_W.x(), v_cmd_xy_W.y(), 0.0);
  const Vec2& grad = ground_.plane().gradient;
  const Vec3 step_xy_W = v_cmd_W * period;
  // later footholds follow the ground plane
  const Vec3 step_W(step_xy_W.x(), step_xy_W.y(), grad.dot(step_xy_W.head<2>()));
  const double step_yaw = command_.yaw_rate * period;
  const Vec3 foot_normal = FootGroundNormal();
  std::array<Vec3, kNumLegs> p_now, next;
  std::array<Mat3, kNumLegs> R_now;
  std::array<double, kNumLegs> td_yaw;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    // a late foot is planned at its foothold, not in the air
    const bool late = !stance_[leg] && phase_[leg].contact;
    p_now[leg] = late ? foothold_W_[leg] : legs_[leg].p_WE;
    // a stance foot's constraints in its sole's contact frame (the sole's line on the
    // estimated ground, not the foot's roll); a foot in the air lands on the estimated ground
    // (reference.h keeps R_now's tilt)
    R_now[leg] = stance_[leg] ? mpc::SoleContactFrame(legs_[leg].R_WE, foot_normal)
                              : PlaneFrame(YawOf(legs_[leg].R_WE), foot_normal);
    if (stance_[leg]) {
      next[leg] = p_now[leg] + step_W;
      td_yaw[leg] = yaw + step_yaw;
    } else {
      next[leg] = foothold_W_[leg];
      td_yaw[leg] = touchdown_yaw_[leg];
    }
  }
  mpc::FillFootPlan(cs, t, dt, h, p_now, R_now, next, td_yaw, step_W, step_yaw, &foot_plan_);

  mpc::MpcInput in;
  in.x0 = x0;
  in.command.walking = state_ == FsmState::kWalk;
  if (in.command.walking) {
    // speed integral in the yaw frame (only while a speed is commanded)
    const Vec2 v_Y = yaw_frame.ToYaw(v_WC_);
    const Vec2 v_cmd_Y(command_.vx, command_.vy);
    if (v_cmd_Y.norm() > config_.walk_speed_deadband) {
      const double mpc_period = mpc_every_ * control_period_;
      speed_correction_Y_ += config_.speed_integral_gain * mpc_period * (v_cmd_Y - v_Y);
      const double n = speed_correction_Y_.norm();
      if (n > config_.speed_integral_limit) {
        speed_correction_Y_ *= config_.speed_integral_limit / n;
      }
    } else {
      speed_correction_Y_.setZero();
    }
  } else {
    speed_correction_Y_.setZero();
  }
  in.command.vx = in.command.walking ? command_.vx + speed_correction_Y_.x() : 0.0;
  in.command.vy = in.command.walking ? command_.vy + speed_correction_Y_.y() : 0.0;
  // yaw-rate integral over the time since the last update (only while a turn is commanded)
  const double since = last_mpc_time_ >= 0.0 ? std::clamp(t_now - last_mpc_time_, 0.0, 0.1) : 0.0;
  last_mpc_time_ = t_now;
  if (in.command.walking && std::abs(command_.yaw_rate) > 1e-3) {
    yaw_rate_correction_ = std::clamp(
        yaw_rate_correction_ + config_.yaw_rate_integral_gain * since *
                                   (command_.yaw_rate - base_.w_W.z()),
        -config_.yaw_rate_integral_limit, config_.yaw_rate_integral_limit);
  } else {
    yaw_rate_correction_ = 0.0;
  }
  in.command.yaw_rate = in.command.walking ? command_.yaw_rate + yaw_rate_correction_ : 0.0;
  if (in.command.walking) {
    // walking: the reference starts at the current state; keep height, roll and pitch
    setpoint_.p_W.x() = p_WC_.x();
    setpoint_.p_W.y() = p_WC_.y();
    if (std::abs(command_.yaw_rate) > 1e-6) setpoint_.rpy.z() = yaw;
    const double height = command_.height > 0.0 ? command_.height : com_height_;
    double ground = stance_[kLeft] && stance_[kRight]
                        ? 0.5 * (p_now[kLeft].z() + p_now[kRight].z())
                        : (stance_[kLeft] ? p_now[kLeft].z() : p_now[kRight].z());
    if (config_.ground_plane.use) ground = ground_.plane().HeightAt(p_WC_.x(), p_WC_.y());
    setpoint_.p_W.z() = ground + height;
    setpoint_.rpy.y() = GroundPitchReference(yaw);
    setpoint_.ground_gradient = grad;
  }
  const bool use_ext = UseExternalWrench();
  if (use_ext) {
    in.f_ext_W = observer_.force_W();
    in.m_ext_W = observer_.moment_W();
  }
  if (state_ == FsmState::kBalance) {
    // lean into a sustained horizontal push, inside the feet's support (balance_setpoint.h)
    Vec2 lean = Vec2::Zero();
    if (use_ext) {
      const double h_com = setpoint_.p_W.z() - 0.5 * (p_now[kLeft].z() + p_now[kRight].z());
      const mpc::SrbdParams& pr = mpc_->params();
      lean = PushLean(balance_p_W_, p_now, yaw, observer_.force_W(), pr.mass, h_com,
                      pr.heel_length, pr.toe_length, config_.external_wrench);
    }
    setpoint_.p_W.x() = balance_p_W_.x() + lean.x();
    setpoint_.p_W.y() = balance_p_W_.y() + lean.y();
  }
  telemetry_.f_ext_used = use_ext;
  in.setpoint = setpoint_;
  in.schedule = &schedule_;
  in.feet = &foot_plan_;
  in.inertia_B = &inertia_B_;
  // the reference, built here so that the legs' plan follows it (the MPC takes it as given)
  mpc::BuildReference(in.x0, in.command, in.setpoint, dt, h, mc.hold_yaw_when_walking, x_ref_);
  ShiftReferenceForPayload(h);
  in.x_ref = &x_ref_;
  if (!leg_plan_.axes.isZero()) {
    LegMomentumPlanInput lp;
    lp.schedule = &cs;
    lp.t = t;
    lp.dt = dt;
    lp.steps = h;
    lp.x_ref = &x_ref_;
    lp.x0 = in.x0;
    lp.p_BC = p_BC_;
    lp.stance = stance_;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      lp.q[leg] = model::LegJointsOf(q_, leg);
      lp.p_WF[leg] = legs_[leg].p_WE;
      lp.R_WF[leg] = legs_[leg].R_WE;
      // a swing in progress started where its controller says; one starting now, here
      const bool swinging = !stance_[leg] && !liftoff_[leg] && swing_[leg]->active();
      lp.liftoff_W[leg] = swinging ? swing_[leg]->liftoff_W() : legs_[leg].p_WE;
      lp.liftoff_yaw[leg] = swinging ? swing_[leg]->liftoff_yaw() : YawOf(legs_[leg].R_WE);
      lp.next_foothold_W[leg] = next[leg];
      lp.touchdown_yaw[leg] = td_yaw[leg];
    }
    lp.step_W = step_W;
    lp.step_yaw = step_yaw;
    lp.apex_height = SwingApex(t);
    lp.first_dt = mpc_every_ * control_period_;
    PlanLegMomentum(model_, lp, &leg_plan_);
    leg_plan_time_ = t;
    leg_plan_dt_ = dt;
    in.legs = &leg_plan_;
    telemetry_.L_legs_plan_W = leg_plan_.L_W[0];
  }
  in.mu = friction_.mu();
  in.mu_lateral = friction_.mu_lateral();
  telemetry_.mu = in.mu;
  telemetry_.mu_lateral = in.mu_lateral;
  in.r_payload_W = base_.R_WB * payload_.r_o_B;
  const mpc::MpcStatus status = mpc_->Update(in);
  QueueWrench(mpc_->plan().valid ? mpc_->plan().wrench_W : mpc::WrenchVector::Zero());
  if (!dump_folder_.empty()) mpc_->DumpQp(dump_folder_, tick_);
  telemetry_.mpc_status = static_cast<int>(status);
  telemetry_.mpc_solve_s = mpc_->timings().total_s;
  ++telemetry_.mpc_updates;
  telemetry_.mpc_failures = mpc_->failures();
  if (!leg_plan_.axes.isZero() && h > 0) {
    telemetry_.m_legs_W =
        -(leg_plan_.L_first_W - leg_plan_.L_W[0]).cwiseProduct(leg_plan_.axes) /
        leg_plan_.first_dt;
  } else {
    telemetry_.m_legs_W.setZero();
  }
  const Eigen::MatrixXd& xr = mpc_->horizon().x_ref;
  if (xr.cols() > 1) {
    telemetry_.p_ref_W = xr.col(1).segment<3>(mpc::kPx);
    telemetry_.v_ref_W = xr.col(1).segment<3>(mpc::kVx);
    telemetry_.yaw_ref = xr(mpc::kYaw, 1);
  }
}

void HectorController::CommandLegs(double t, JointVector* tau) {
  const mpc::WrenchVector wrench = applied_wrench_W_;
  telemetry_.wrench_W = wrench;
  const double yaw = rpy_.z();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const gait::LegPhase& phase = phase_[leg];
    Vec5 tau_leg = Vec5::Zero();
    if (stance_[leg]) {
      const Vec6 w = LegWrenchOf(wrench, leg);
      const Vec5 qd_leg = model::LegJointsOf(qd_, leg);
      tau_leg = StanceLegTorque(gains_.stance, model_, leg, legs_[leg], base_.R_WB, w, qd_leg);
      foothold_W_[leg] = legs_[leg].p_WE;
    } else {
      if (liftoff_[leg]) swing_[leg]->Reset();
      const bool late = phase.contact;  // scheduled stance, not down yet
      SwingInput in;
      in.base = base_;
      in.v_com_W = v_WC_;
      in.v_cmd_Y = Vec2(command_.vx, command_.vy) + speed_correction_Y_;
      in.yaw_rate_cmd = command_.yaw_rate + yaw_rate_correction_;
      in.q = model::LegJointsOf(q_, leg);
      in.qd = model::LegJointsOf(qd_, leg);
      in.swing_phase = late ? 1.0 : phase.swing_phase;
      in.swing_duration = phase.swing_duration;
      in.stance_duration = phase.stance_duration;
      in.time_to_touchdown = late ? 0.0 : phase.time_to_touchdown;
      in.late_s = late ? late_s_[leg] : 0.0;
      const int other = 1 - leg;
      in.ground_height = legs_[other].p_WE.z();
      in.ground = config_.ground_plane.use ? &ground_.plane() : nullptr;
      in.ground_normal_W = FootGroundNormal();
      in.apex_height = SwingApex(t);
      in.p_WC = p_WC_;
      in.p_WS = legs_[other].p_WE;
      in.step_duration = 0.5 * (phase.stance_duration + phase.swing_duration);
      if (recovery_.stepping()) {
        // recovery steps reach wider than walking's (step_recovery.h)
        in.max_step_width = recovery_.config().max_step_width;
        in.max_step_length = recovery_.config().max_step_length;
      }
      SwingOutput out;
      swing_[leg]->Compute(in, &out);
      tau_leg = out.tau;
      foothold_W_[leg] = out.foothold_W;
      touchdown_yaw_[leg] = out.touchdown_yaw;
    }
    tau->segment<kLegJoints>(leg * kLegJoints) = tau_leg;
  }
  (void)yaw;
  telemetry_.stance = stance_;
  telemetry_.foothold_W = foothold_W_;
}

void HectorController::CommandArms(double t, JointVector* tau) {
  if (!arms_) return;
  ArmInput in;
  in.R_WB = base_.R_WB;
  (void)t;
  for (int arm = 0; arm < kNumArms; ++arm) {
    in.q[arm] = model::ArmJointsOf(q_, arm);
    in.qd[arm] = model::ArmJointsOf(qd_, arm);
    in.q_des[arm] = model::ArmJointsOf(model_.q_nominal, arm);
    // the commanded hand target, or the nominal pose; beyond reach: onto the reach sphere
    if (arm_command_.active[arm]) {
      in.p_BE_des[arm] = arm_command_.p_BE[arm];
      in.v_BE_des[arm] = arm_command_.v_BE[arm];
      if (arms_->ClampToReach(arm, &in.p_BE_des[arm])) {
        in.v_BE_des[arm].setZero();
        ++telemetry_.hand_target_clamps;
      }
    } else {
      in.p_BE_des[arm] = hand_target_B_[arm];
    }
    // the held payload's weight, half per hand
    in.load_mass[arm] = payload_.held ? 0.5 * payload_.mass : 0.0;
  }
  ArmOutput out;
  arms_->Compute(in, &out);
  for (int arm = 0; arm < kNumArms; ++arm) {
    tau->segment<kArmJoints>(kLegJointsTotal + arm * kArmJoints) = out.tau[arm];
    telemetry_.p_BE_des[arm] = in.p_BE_des[arm];
    telemetry_.p_BE[arm] = out.p_BE[arm];
  }
}

void HectorController::Compute(const robot::Sensors& sensors,
                               const estimation::BaseState& base, robot::JointCommand* cmd) {
  const double t = sensors.time;
  const bool finite = InputsFinite(sensors, base);
  if (finite) {
    UpdateKinematics(sensors, base);
    UpdatePayloadEstimate(sensors);
    UpdatePayload(t);
  }
  // staleness: ticks since the robot's state last moved on (the link delivers no new state)
  if (sensors.time > last_sensor_time_) {
    last_sensor_time_ = sensors.time;
    stale_ticks_ = 0;
  } else {
    ++stale_ticks_;
  }
  const bool stale = config_.max_state_age_s > 0.0 &&
                     stale_ticks_ * control_period_ > config_.max_state_age_s + 1e-9;
  gait_.Update(t);

  // command limits
  command_.vx = std::clamp(command_.vx, -config_.max_vx, config_.max_vx);
  command_.vy = std::clamp(command_.vy, -config_.max_vy, config_.max_vy);
  command_.yaw_rate = std::clamp(command_.yaw_rate, -config_.max_yaw_rate, config_.max_yaw_rate);
  const bool moving = std::hypot(command_.vx, command_.vy) > config_.walk_speed_deadband ||
                      std::abs(command_.yaw_rate) > 1e-3;
  const bool operator_walk = command_.gait != gait::GaitId::kStanding || moving;

  // stepping recovery (step_recovery.h): standing on the MPC, a capture point out of the feet
  StepRecoveryOutput recovery;
  if (finite) {
    const std::array<Vec3, kNumLegs> p_feet{legs_[kLeft].p_WE, legs_[kRight].p_WE};
    const Vec2 p_mid = 0.5 * (p_feet[kLeft].head<2>() + p_feet[kRight].head<2>());
    const double h_com = p_WC_.z() - 0.5 * (p_feet[kLeft].z() + p_feet[kRight].z());
    const Vec2 cp = CapturePoint(p_WC_.head<2>(), v_WC_.head<2>(), h_com);
    const mpc::SrbdParams& pr = mpc_->params();
    const SupportPolygon support =
        LineFeetSupport(p_feet, {legs_[kLeft].R_WE, legs_[kRight].R_WE}, stance_,
                        pr.toe_length, pr.heel_length);
    const bool on_mpc = state_ == FsmState::kBalance || state_ == FsmState::kWalk;
    const bool balancing = state_ == FsmState::kBalance && !operator_walk &&
                           gait_.current_gait() == gait::GaitId::kStanding &&
                           !gait_.switch_pending();
    recovery = recovery_.Update(t, balancing, on_mpc && !operator_walk, support, cp, p_mid,
                                v_WC_.head<2>(), rpy_.z());
  }
  telemetry_.step_recovery = recovery.stepping;
  telemetry_.cp_outside = recovery.cp_outside;
  const bool walk_requested = operator_walk || recovery.stepping;

  // gait requests while on the MPC
  if (state_ == FsmState::kWalk || state_ == FsmState::kBalance) {
    gait::GaitId wanted = gait::GaitId::kStanding;
    if (operator_walk) {
      wanted = command_.gait == gait::GaitId::kStanding ? gait::GaitId::kWalk : command_.gait;
    } else if (recovery.stepping) {
      wanted = gait::GaitId::kStepInPlace;
    }
    const gait::GaitId target = gait_.switch_pending() ? *gait_.pending_gait() : gait_.current_gait();
    if (wanted != target && (state_ == FsmState::kWalk || walk_requested)) {
      gait_.RequestGait(wanted, t, recovery.started ? recovery.first_swing_leg : -1);
    }
  }

  // fall detector on the estimated state (SPEC section 10), only used in balance and walk
  double feet_z = 0.0;
  int n_stance = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (stance_[leg]) {
      feet_z += legs_[leg].p_WE.z();
      ++n_stance;
    }
  }
  feet_z = n_stance > 0 ? feet_z / n_stance : std::min(legs_[0].p_WE.z(), legs_[1].p_WE.z());
  FsmInputs in;
  in.start_requested = t >= config_.start_time;
  in.stand_up_done = t - state_entry_time_ >= config_.stand_up_time;
  in.walk_requested = walk_requested;
  in.both_feet_down = gait_.current_gait() == gait::GaitId::kStanding && !gait_.switch_pending();
  in.fall_detected = finite && (std::abs(rpy_.x()) > config_.fall_tilt ||
                                std::abs(rpy_.y()) > config_.fall_tilt ||
                                base_.p_WB.z() - feet_z < config_.fall_height);
  in.inputs_non_finite = !finite;
  in.mpc_failed_repeatedly = mpc_->consecutive_failures() >= config_.max_mpc_failures;
  in.damping_requested = command_.damp;
  in.state_stale = stale;
  in.reset_requested = command_.reset;
  const FsmState next = NextState(state_, in);
  if (next != state_) {
    state_entry_time_ = t;
    damping_cause_ = next == FsmState::kDamping ? DampingCauseOf(in) : DampingCause::kNone;
    if (next == FsmState::kStandUp) q_stand_start_ = q_;
    if (next == FsmState::kBalance) EnterBalance();
    if (next == FsmState::kWalk) {
      for (int leg = 0; leg < kNumLegs; ++leg) swing_[leg]->Reset();
    }
    state_ = next;
  }
  telemetry_.state = state_;
  if (state_ != FsmState::kBalance && state_ != FsmState::kWalk) {
    // no MPC reference off the MPC states: NaN, so logs and plots show a gap, not zeros
    const double nan = std::numeric_limits<double>::quiet_NaN();
    telemetry_.p_ref_W.setConstant(nan);
    telemetry_.v_ref_W.setConstant(nan);
    telemetry_.yaw_ref = nan;
  }

  cmd->tau_ff.setZero();
  cmd->q_des.setZero();
  cmd->qd_des.setZero();
  cmd->kp.setZero();
  cmd->kd.setZero();
  switch (state_) {
    case FsmState::kPassive:
      break;
    case FsmState::kStandUp: {
      // cosine blend of the joint targets from the start pose to the nominal stance
      const double s = config_.stand_up_time > 0.0
                           ? std::clamp((t - state_entry_time_) / config_.stand_up_time, 0.0, 1.0)
                           : 1.0;
      const double blend = 0.5 - 0.5 * std::cos(M_PI * s);
      for (int j = 0; j < num_joints_; ++j) {
        cmd->q_des(j) = q_stand_start_(j) + blend * (model_.q_nominal(j) - q_stand_start_(j));
        cmd->kp(j) = config_.stand_up_kp;
        cmd->kd(j) = config_.stand_up_kd;
      }
      break;
    }
    case FsmState::kBalance:
    case FsmState::kWalk: {
      const bool contacts_changed = UpdateContacts(t);
      if (tick_ % mpc_every_ == 0 || contacts_changed || !mpc_->plan().valid) UpdateMpc(t);
      ApplyDueWrench();
      JointVector tau = JointVector::Zero();
      CommandLegs(t, &tau);
      UpdateObserver(t);
      CommandArms(t, &tau);
      limiter_->Apply(q_, qd_, &tau, &telemetry_.limits);
      cmd->tau_ff = tau;
      break;
    }
    case FsmState::kDamping:
      for (int j = 0; j < num_joints_; ++j) cmd->kd(j) = config_.damping_kd;
      break;
  }
  if (state_ != FsmState::kBalance && state_ != FsmState::kWalk) {
    observer_.Deactivate();
    // a later stance starts with a fresh plan, applied at once
    pending_count_ = 0;
    have_wrench_ = false;
    applied_wrench_W_.setZero();
  }
  telemetry_.f_ext_W = observer_.force_W();
  telemetry_.m_ext_W = observer_.moment_W();
  telemetry_.payload = payload_;
  telemetry_.ground_gradient = ground_.plane().gradient;
  telemetry_.ground_height = ground_.plane().HeightAt(p_WC_.x(), p_WC_.y());
  telemetry_.p_WC = p_WC_;
  telemetry_.v_WC = v_WC_;
  telemetry_.L_legs_W = MeasuredLegMomentum();
  telemetry_.rpy = rpy_;
  telemetry_.yaw_rate_W = base_.w_W.z();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    telemetry_.p_WF[leg] = legs_[leg].p_WE;
    telemetry_.foot_pitch[leg] = EulerZyxFromRotation(legs_[leg].R_WE).y();
  }
  ++tick_;
}

}  // namespace hector::control

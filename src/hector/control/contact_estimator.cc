#include "hector/control/contact_estimator.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

#include "hector/common/error.h"
#include "hector/control/chain_gravity.h"
#include "hector/model/kinematics.h"

namespace hector::control {
namespace {

// the schedule prior stays inside [kPriorMin, 1 - kPriorMin] (finite log-odds)
constexpr double kPriorMin = 0.02;
// limits of the measured cues' log-odds: no single cue decides alone
constexpr double kHeightLogOddsMax = 4.0;
constexpr double kSpeedLogOddsMax = 2.0;
constexpr double kForceLogOddsMax = 4.0;
// time in contact given to a foot that is in contact at Reset (firm at once)
constexpr double kFirmAtReset = 1e3;  // s

double LogOdds(double p) { return std::log(p / (1.0 - p)); }
double Logistic(double l) { return 1.0 / (1.0 + std::exp(-l)); }

}  // namespace

void ContactEstimator::Setup(const ContactEstimatorConfig& config, double dt) {
  HECTOR_DEMAND(dt > 0.0);
  HECTOR_DEMAND(!config.detection || config.robot_mass > 0.0);
  config_ = config;
  dt_ = dt;
  // SPEC section 4: each foot carries half the weight in double stance
  const double share = 0.5 * config.robot_mass * kGravity;
  force_on_ = config.contact_force_fraction * share;
  force_scale_ = std::max(config.force_scale_fraction * share, 1e-6);
  Reset({true, true}, {Vec3::Zero(), Vec3::Zero()});
}

void ContactEstimator::Reset(const std::array<bool, kNumLegs>& contact,
                             const std::array<Vec3, kNumLegs>& p_WF) {
  for (int leg = 0; leg < kNumLegs; ++leg) {
    FootState& f = feet_[leg];
    f = FootState{};
    f.contact = contact[leg];
    f.time_in_contact = contact[leg] ? kFirmAtReset : 0.0;
    f.ground_height_W = p_WF[leg].z();
  }
  // a foot in the air takes the ground of a foot in contact
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const int other = 1 - leg;
    if (!contact[leg] && contact[other]) feet_[leg].ground_height_W = p_WF[other].z();
  }
}

double ContactEstimator::FusedLogOdds(const FootObservation& o, double height) const {
  // schedule prior: 0.5 at the phase edges, near 1 (stance) or 0 (swing) in between
  double edge = 0.0;
  if (o.phase_duration > 0.0) {
    const double w = config_.schedule_phase_width;
    const double s = std::clamp(o.phase, 0.0, 1.0);
    edge = 0.5 * (std::exp(-s / w) + std::exp(-(1.0 - s) / w));
  }
  const double prior =
      std::clamp(o.scheduled_contact ? 1.0 - edge : edge, kPriorMin, 1.0 - kPriorMin);
  // height, vertical speed and normal force, each saturated
  const double l_height =
      std::clamp((config_.contact_height - height) / config_.height_scale, -kHeightLogOddsMax,
                 kHeightLogOddsMax);
  const double l_speed =
      std::clamp((config_.contact_speed - std::abs(o.v_WF.z())) / config_.speed_scale,
                 -kSpeedLogOddsMax, kSpeedLogOddsMax);
  const double l_force = std::clamp((o.f_W.z() - force_on_) / force_scale_, -kForceLogOddsMax,
                                    kForceLogOddsMax);
  return LogOdds(prior) + l_height + l_speed + l_force;
}

void ContactEstimator::Update(const std::array<FootObservation, kNumLegs>& obs,
                              std::array<FootContact, kNumLegs>* out) {
  const ContactEstimatorConfig& c = config_;
  std::array<bool, kNumLegs> next;
  std::array<double, kNumLegs> height, probability;
  // cues of both feet against the ground reference of the last tick
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const FootState& other = feet_[1 - leg];
    const double ground = std::isfinite(obs[leg].expected_ground_W) ? obs[leg].expected_ground_W
                          : other.contact ? other.ground_height_W
                                          : feet_[leg].ground_height_W;
    height[leg] = obs[leg].p_WF.z() - ground;
    probability[leg] = Logistic(FusedLogOdds(obs[leg], height[leg]));
    next[leg] = feet_[leg].contact;
  }
  // touchdowns: late (scheduled, waits until the foot is down or too late) and early
  for (int leg = 0; leg < kNumLegs; ++leg) {
    FootState& f = feet_[leg];
    const FootObservation& o = obs[leg];
    if (f.contact) continue;
    if (!c.detection) {
      next[leg] = o.scheduled_contact;
      continue;
    }
    const bool loaded = o.f_W.z() > force_on_;
    if (o.scheduled_contact) {
      f.late_s = f.late_active ? f.late_s + dt_ : 0.0;
      f.late_active = true;
      const bool still = std::abs(o.v_WF.z()) < c.contact_speed;
      f.cue_ticks = loaded && still ? f.cue_ticks + 1 : 0;
      next[leg] = height[leg] < c.contact_height || f.cue_ticks >= c.debounce_ticks ||
                  f.late_s + 1e-9 >= c.max_touchdown_delay;
    } else {
      f.late_s = 0.0;
      f.late_active = false;
      const bool cue = c.early_touchdown && o.phase >= c.early_min_phase && loaded &&
                       probability[leg] > c.early_probability;
      f.cue_ticks = cue ? f.cue_ticks + 1 : 0;
      next[leg] = f.cue_ticks >= c.debounce_ticks;
      f.early = next[leg];
    }
  }
  // liftoffs: scheduled (an early foot holds until its stance has passed), and the other foot
  // is in contact after this tick's touchdowns
  for (int leg = 0; leg < kNumLegs; ++leg) {
    FootState& f = feet_[leg];
    const FootObservation& o = obs[leg];
    if (!f.contact) continue;
    if (!c.detection) {
      next[leg] = o.scheduled_contact;
      continue;
    }
    if (o.scheduled_contact) {
      f.early = false;
    } else if (!f.early && next[1 - leg]) {
      next[leg] = false;
    }
  }
  // events, trust and ground
  for (int leg = 0; leg < kNumLegs; ++leg) {
    FootState& f = feet_[leg];
    const FootObservation& o = obs[leg];
    FootContact& r = (*out)[leg];
    r.touchdown = !f.contact && next[leg];
    r.liftoff = f.contact && !next[leg];
    if (r.touchdown) {
      f.time_in_contact = 0.0;
      f.ground_height_W = o.p_WF.z();
      f.late_s = 0.0;
      f.late_active = false;
      f.cue_ticks = 0;
    } else if (next[leg]) {
      f.time_in_contact += dt_;
    }
    if (r.liftoff) {
      f.early = false;
      f.cue_ticks = 0;
      f.time_in_contact = 0.0;
    }
    f.contact = next[leg];
    double trust = 0.0;
    if (f.contact) {
      const double rise = c.trust_rise_time > 0.0
                              ? std::min(1.0, f.time_in_contact / c.trust_rise_time)
                              : 1.0;
      double fall = 1.0;
      if (o.scheduled_contact && o.phase_duration > 0.0 && c.trust_fall_time > 0.0) {
        fall = std::clamp((1.0 - o.phase) * o.phase_duration / c.trust_fall_time, 0.0, 1.0);
      } else if (!o.scheduled_contact && !f.early && c.detection) {
        fall = c.liftoff_wait_trust;  // held past the scheduled liftoff
      }
      const double slip =
          c.slip_speed > 0.0 ? std::clamp(2.0 - o.v_WF.norm() / c.slip_speed, 0.0, 1.0) : 1.0;
      trust = std::min(rise, fall) * slip;
      // firm contact: the ground follows the foot
      if (trust >= 1.0) {
        const double a = dt_ / (c.ground_time_constant + dt_);
        f.ground_height_W += a * (o.p_WF.z() - f.ground_height_W);
      }
    }
    r.contact = f.contact;
    r.probability = probability[leg];
    r.trust = trust;
    r.ground_height_W = f.ground_height_W;
    r.early = f.early;
    r.late_s = f.late_active ? f.late_s : 0.0;
    r.height = height[leg];
  }
}

Vec3 FootForceFromTorques(const model::RobotModel& model, int leg, const Vec5& q,
                          const Vec5& tau, const Mat3& R_WB) {
  HECTOR_ASSERT(leg == kLeft || leg == kRight);
  model::LegKinematics kin;
  model::ComputeLegKinematics(model, leg, q, &kin);
  // the leg's own weight is not the ground's doing
  const Vec5 b = tau - ChainGravityTorque(model.legs[leg], kin, R_WB);
  // stance_leg.h: tau - g = -J_W^T [F_W; M_W], with M_W = R_WF (0, M_y, M_z) (line foot)
  const Eigen::Matrix<double, 3, kLegJoints> Jv_W = R_WB * kin.J_B.topRows<3>();
  const Eigen::Matrix<double, 3, kLegJoints> Jw_W = R_WB * kin.J_B.bottomRows<3>();
  const Mat3 R_WF = R_WB * kin.R_BE;
  Eigen::Matrix<double, kLegJoints, 5> A;
  A.leftCols<3>() = -Jv_W.transpose();
  A.col(3) = -Jw_W.transpose() * R_WF.col(1);
  A.col(4) = -Jw_W.transpose() * R_WF.col(2);
  // damped least squares: a near-singular leg (straight knee) gives a bounded answer
  Eigen::Matrix<double, 5, 5> H;
  H.noalias() = A.transpose() * A;
  const double damping = 1e-12 * H.trace() + 1e-15;
  H.diagonal().array() += damping;
  Eigen::Matrix<double, 5, 1> rhs;
  rhs.noalias() = A.transpose() * b;
  const Eigen::Matrix<double, 5, 1> x = H.ldlt().solve(rhs);
  return x.head<3>();
}

}  // namespace hector::control

#include "hector/control/friction_estimator.h"

#include <algorithm>
#include <cmath>

namespace hector::control {

double SoleSlipSpeed(const Vec3& v_WF, const Vec3& w_W, const Mat3& R_WF, double toe_length,
                     double heel_length) {
  const Vec3 x_W = R_WF.col(0);
  const Vec3 v_toe = v_WF + w_W.cross(toe_length * x_W);
  const Vec3 v_heel = v_WF - w_W.cross(heel_length * x_W);
  return std::min(v_toe.head<2>().norm(), v_heel.head<2>().norm());
}

SoleSlope SoleSlopes(const Mat3& R_WC) {
  const double nz = R_WC(2, 2);
  if (!(nz > 0.1)) return {};
  return {std::abs(R_WC(2, 0)) / nz, std::abs(R_WC(2, 1)) / nz,
          std::sqrt(std::max(1.0 - nz * nz, 0.0)) / nz};
}

void FrictionEstimator::Setup(const FrictionEstimatorConfig& config, double nominal_mu,
                              double half_weight_N) {
  config_ = config;
  nominal_ = nominal_mu;
  slip_force_N_ = config.slip_force_fraction * half_weight_N;
  slips_ = 0;
  Reset();
}

void FrictionEstimator::Reset() {
  mu_along_ = nominal_;
  mu_lateral_ = nominal_;
  in_contact_s_ = {0.0, 0.0};
  fast_ticks_ = {0, 0};
  slid_m_ = {0.0, 0.0};
  slipped_this_stance_ = {false, false};
}

void FrictionEstimator::Update(double dt, const std::array<bool, kNumLegs>& contact,
                               const std::array<double, kNumLegs>& slip_speed,
                               const std::array<double, kNumLegs>& normal_force_N,
                               SoleSlope plane, const std::array<SoleSlope, kNumLegs>& soles) {
  if (!config_.use) {
    mu_along_ = mu_lateral_ = nominal_;
    return;
  }
  bool slip = false;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (!contact[leg]) {
      in_contact_s_[leg] = 0.0;
      fast_ticks_[leg] = 0;
      slid_m_[leg] = 0.0;
      slipped_this_stance_[leg] = false;
      continue;
    }
    in_contact_s_[leg] += dt;
    const bool fast = in_contact_s_[leg] >= config_.settle_time &&
                      slip_speed[leg] > config_.slip_speed &&
                      (slip_force_N_ <= 0.0 || normal_force_N[leg] >= slip_force_N_);
    fast_ticks_[leg] = fast ? fast_ticks_[leg] + 1 : 0;
    slid_m_[leg] = fast ? slid_m_[leg] + slip_speed[leg] * dt : 0.0;
    if (fast_ticks_[leg] >= config_.slip_ticks && slid_m_[leg] >= config_.slip_distance &&
        !slipped_this_stance_[leg]) {
      slipped_this_stance_[leg] = true;
      slip = true;
    }
  }
  // each estimate: down at a slip, back towards the nominal without; and standing on the slope
  // proves its tangent, in the direction the robot would slide
  const auto step = [&](double mu, double tangent) {
    if (slip) {
      mu = std::max(config_.mu_min, config_.decrease * mu);
    } else {
      mu += std::min(1.0, dt / config_.recovery_time) * (nominal_ - mu);
    }
    return std::max(mu, std::min(nominal_, std::sqrt(2.0) * config_.slope_margin * tangent));
  };
  if (slip) ++slips_;
  // the slope: the plane's (with sole_slopes, or steeper under a stance sole); along and
  // across the sole, or the full tilt (tan = |tangential| / normal of a vertical force) for both
  SoleSlope slope = plane;
  for (int leg = 0; config_.sole_slopes && leg < kNumLegs; ++leg) {
    if (!contact[leg]) continue;
    slope.along = std::max(slope.along, soles[leg].along);
    slope.lateral = std::max(slope.lateral, soles[leg].lateral);
    slope.tilt = std::max(slope.tilt, soles[leg].tilt);
  }
  if (!config_.anisotropic) slope.along = slope.lateral = slope.tilt;
  mu_along_ = step(mu_along_, slope.along);
  mu_lateral_ = step(mu_lateral_, slope.lateral);
}

}  // namespace hector::control

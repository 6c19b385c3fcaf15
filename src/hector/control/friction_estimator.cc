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

void FrictionEstimator::Setup(const FrictionEstimatorConfig& config, double nominal_mu) {
  config_ = config;
  nominal_ = nominal_mu;
  slips_ = 0;
  Reset();
}

void FrictionEstimator::Reset() {
  mu_ = nominal_;
  in_contact_s_ = {0.0, 0.0};
  fast_ticks_ = {0, 0};
  slid_m_ = {0.0, 0.0};
  slipped_this_stance_ = {false, false};
}

void FrictionEstimator::Update(double dt, const std::array<bool, kNumLegs>& contact,
                               const std::array<double, kNumLegs>& slip_speed,
                               double slope) {
  if (!config_.use) {
    mu_ = nominal_;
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
                      slip_speed[leg] > config_.slip_speed;
    fast_ticks_[leg] = fast ? fast_ticks_[leg] + 1 : 0;
    slid_m_[leg] = fast ? slid_m_[leg] + slip_speed[leg] * dt : 0.0;
    if (fast_ticks_[leg] >= config_.slip_ticks && slid_m_[leg] >= config_.slip_distance &&
        !slipped_this_stance_[leg]) {
      slipped_this_stance_[leg] = true;
      slip = true;
    }
  }
  if (slip) {
    ++slips_;
    mu_ = std::max(config_.mu_min, config_.decrease * mu_);
  } else {
    mu_ += std::min(1.0, dt / config_.recovery_time) * (nominal_ - mu_);
  }
  // standing on the slope proves its tangent
  mu_ = std::max(mu_, std::min(nominal_, std::sqrt(2.0) * config_.slope_margin * slope));
}

}  // namespace hector::control

#include "hector/control/friction_estimator.h"

#include <algorithm>
#include <cmath>

namespace hector::control {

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
  slipped_this_stance_ = {false, false};
}

void FrictionEstimator::Update(double dt, const std::array<bool, kNumLegs>& contact,
                               const std::array<Vec3, kNumLegs>& v_WF, double slope) {
  if (!config_.use) {
    mu_ = nominal_;
    return;
  }
  bool slip = false;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (!contact[leg]) {
      in_contact_s_[leg] = 0.0;
      fast_ticks_[leg] = 0;
      slipped_this_stance_[leg] = false;
      continue;
    }
    in_contact_s_[leg] += dt;
    const bool fast = in_contact_s_[leg] >= config_.settle_time &&
                      v_WF[leg].head<2>().norm() > config_.slip_speed;
    fast_ticks_[leg] = fast ? fast_ticks_[leg] + 1 : 0;
    if (fast_ticks_[leg] >= config_.slip_ticks && !slipped_this_stance_[leg]) {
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

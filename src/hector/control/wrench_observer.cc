#include "hector/control/wrench_observer.h"

#include <algorithm>

namespace hector::control {
namespace {

Vec3 ClampEach(const Vec3& v, double limit) {
  return v.cwiseMax(Vec3::Constant(-limit)).cwiseMin(Vec3::Constant(limit));
}

}  // namespace

void WrenchObserver::Reset(double mass, const Vec3& v_WC, const Mat3& inertia_W,
                           const Vec3& w_W) {
  mass_ = mass;
  p_hat_ = mass * v_WC;
  l_hat_ = inertia_W * w_W;
  f_ext_.setZero();
  m_ext_.setZero();
  active_ = true;
}

void WrenchObserver::Update(const ExternalWrenchConfig& config, double dt, const Vec3& v_WC,
                            const Mat3& inertia_W, const Vec3& w_W, const Vec3& force_W,
                            const Vec3& moment_W) {
  if (!active_) return;
  // p_hat integrates the known forces plus the current estimate; the estimate is the gain
  // times the momentum the known forces do not explain (semi-implicit: the estimate of this
  // step sees the momentum integrated with it, so a constant f_ext is a fixed point)
  p_hat_ += dt * (force_W + f_ext_);
  f_ext_ = ClampEach(config.force_bandwidth * (mass_ * v_WC - p_hat_), config.max_force);
  if (config.moment_bandwidth > 0.0) {
    l_hat_ += dt * (moment_W + m_ext_);
    m_ext_ = ClampEach(config.moment_bandwidth * (inertia_W * w_W - l_hat_), config.max_moment);
  } else {
    l_hat_ = inertia_W * w_W;
    m_ext_.setZero();
  }
}

}  // namespace hector::control

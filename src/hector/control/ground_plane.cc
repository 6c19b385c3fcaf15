#include "hector/control/ground_plane.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "hector/common/rotation.h"

namespace hector::control {

double GroundPlane::RiseAlong(double yaw) const {
  return std::atan(gradient.x() * std::cos(yaw) + gradient.y() * std::sin(yaw));
}

void GroundPlaneEstimator::Setup(const GroundPlaneConfig& config) {
  config_ = config;
  Reset({Vec3::Zero(), Vec3::Zero()});
}

void GroundPlaneEstimator::Reset(const std::array<Vec3, kNumLegs>& p_WF) {
  last_p_W_ = p_WF;
  in_contact_s_ = {0.0, 0.0};
  g_fwd_ = 0.0;
  g_lat_ = 0.0;
  plane_.gradient.setZero();
  plane_.point_W = 0.5 * (p_WF[kLeft] + p_WF[kRight]);
}

void GroundPlaneEstimator::Update(double dt, const std::array<bool, kNumLegs>& contact,
                                  const std::array<Vec3, kNumLegs>& p_WF,
                                  const std::array<Mat3, kNumLegs>& R_WF) {
  // heading: the mean of the feet's x axes in the horizontal plane
  Vec2 h_sum = Vec2::Zero();
  for (int leg = 0; leg < kNumLegs; ++leg) h_sum += R_WF[leg].col(0).head<2>().normalized();
  if (h_sum.norm() > 1e-6) heading_ = std::atan2(h_sum.y(), h_sum.x());
  const Vec2 h(std::cos(heading_), std::sin(heading_));
  const Vec2 l(-h.y(), h.x());

  // soles in firm contact: the slope along each one's x axis
  std::array<bool, kNumLegs> firm{};
  double slope_sum = 0.0;
  int n_firm = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    in_contact_s_[leg] = contact[leg] ? in_contact_s_[leg] + dt : 0.0;
    firm[leg] = contact[leg] && in_contact_s_[leg] >= config_.settle_time;
    if (!firm[leg]) continue;
    last_p_W_[leg] = p_WF[leg];
    const Vec3 f = R_WF[leg].col(0);
    const double f_xy = f.head<2>().norm();
    if (f_xy < 1e-6) continue;
    // the slope along f, turned into the slope along h: f's horizontal direction is within a
    // few degrees of h, so its slope is taken as the slope along h
    slope_sum += f.z() / f_xy;
    ++n_firm;
  }
  const double max_g = std::tan(config_.max_slope_deg * std::numbers::pi / 180.0);
  auto low_pass = [dt](double y, double u, double tc) {
    return tc > 0.0 ? y + std::min(1.0, dt / tc) * (u - y) : u;
  };
  if (config_.use && n_firm > 0) {
    const double target = std::clamp(slope_sum / n_firm, -max_g, max_g);
    g_fwd_ = low_pass(g_fwd_, target, config_.time_constant);
  }
  if (config_.use && firm[kLeft] && firm[kRight]) {
    const Vec3 d = last_p_W_[kLeft] - last_p_W_[kRight];
    const double dx = h.dot(d.head<2>());
    const double dy = l.dot(d.head<2>());
    if (std::abs(dx) < config_.lateral_max_dx && std::abs(dy) > config_.lateral_min_dy) {
      const double target = std::clamp((d.z() - g_fwd_ * dx) / dy, -max_g, max_g);
      g_lat_ = low_pass(g_lat_, target, config_.lateral_time_constant);
    }
  }
  if (!config_.use) {
    g_fwd_ = 0.0;
    g_lat_ = 0.0;
  }
  Vec2 g = g_fwd_ * h + g_lat_ * l;
  const double n = g.norm();
  if (n > max_g) g *= max_g / n;
  plane_.gradient = g;
  plane_.point_W = 0.5 * (last_p_W_[kLeft] + last_p_W_[kRight]);
}

}  // namespace hector::control

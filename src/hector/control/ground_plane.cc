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
  reading_sum_ = {0.0, 0.0};
  reading_count_ = {0, 0};
  dropped_ = {false, false};
  finished_ = {0.0, 0.0};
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

  // soles in firm contact: the slope along each one's x axis, one reading per stance
  std::array<bool, kNumLegs> firm{};
  bool new_reading = false;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (!contact[leg] && reading_count_[leg] > 0) {
      // a stance ended: its reading joins the finished ones
      finished_[1] = finished_[0];
      finished_[0] = reading_sum_[leg] / reading_count_[leg];
      reading_sum_[leg] = 0.0;
      reading_count_[leg] = 0;
    }
    in_contact_s_[leg] = contact[leg] ? in_contact_s_[leg] + dt : 0.0;
    firm[leg] = contact[leg] && in_contact_s_[leg] >= config_.settle_time;
    if (!contact[leg]) dropped_[leg] = false;
    if (!firm[leg]) continue;
    if (reading_count_[leg] == 0) {
      // the first firm tick: did the sole settle below the plane's height under it?
      const double below = plane_.HeightAt(p_WF[leg].x(), p_WF[leg].y()) - p_WF[leg].z();
      dropped_[leg] = config_.drop_height > 0.0 && below > config_.drop_height;
    }
    last_p_W_[leg] = p_WF[leg];
    const Vec3 f = R_WF[leg].col(0);
    const double f_xy = f.head<2>().norm();
    if (f_xy < 1e-6) continue;
    // the slope along f, taken as the slope along h: f's horizontal direction is within a few
    // degrees of h
    reading_sum_[leg] += f.z() / f_xy;
    ++reading_count_[leg];
    new_reading = true;
  }
  // the stance in progress: the newer of the legs' readings in progress (double stance: mean)
  double current = 0.0;
  int n_current = 0;
  bool dropped = false;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (reading_count_[leg] > 0) {
      current += reading_sum_[leg] / reading_count_[leg];
      ++n_current;
      dropped = dropped || dropped_[leg];
    }
  }
  const double max_g = std::tan(config_.max_slope_deg * std::numbers::pi / 180.0);
  auto low_pass = [dt](double y, double u, double tc) {
    return tc > 0.0 ? y + std::min(1.0, dt / tc) * (u - y) : u;
  };
  if (config_.use && new_reading && n_current > 0) {
    const double a = current / n_current, b = finished_[0], c = finished_[1];
    // a sole that settled below the plane is believed at once: the ground fell away ahead
    const double median =
        dropped ? a : std::max(std::min(a, b), std::min(std::max(a, b), c));
    g_fwd_ = low_pass(g_fwd_, std::clamp(median, -max_g, max_g), config_.time_constant);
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

#include "hector/control/step_recovery.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hector::control {
namespace {

double Cross(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// distance from p to the segment [a, b]
double SegmentDistance(const Vec2& a, const Vec2& b, const Vec2& p) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double s = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + s * ab - p).norm();
}

}  // namespace

Vec2 CapturePoint(const Vec2& p_xy, const Vec2& v_xy, double height, double gravity) {
  const double omega = std::sqrt(gravity / std::max(height, 1e-3));
  return p_xy + v_xy / omega;
}

SupportPolygon LineFeetSupport(const std::array<Vec3, 2>& p_WF, const std::array<Mat3, 2>& R_WF,
                               const std::array<bool, 2>& stance, double toe_length,
                               double heel_length) {
  std::array<Vec2, 4> pts{};
  int n = 0;
  for (int leg = 0; leg < 2; ++leg) {
    if (!stance[leg]) continue;
    Vec2 axis = R_WF[leg].col(0).head<2>();
    const double len = axis.norm();
    axis = len > 1e-9 ? Vec2(axis / len) : Vec2(1.0, 0.0);
    const Vec2 p = p_WF[leg].head<2>();
    pts[n++] = p + toe_length * axis;
    pts[n++] = p - heel_length * axis;
  }
  // convex hull (Andrew's monotone chain) of at most 4 points, counter-clockwise
  const auto before = [](const Vec2& a, const Vec2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  };
  for (int i = 1; i < n; ++i) {  // insertion sort of <= 4 points
    for (int j = i; j > 0 && before(pts[j], pts[j - 1]); --j) std::swap(pts[j], pts[j - 1]);
  }
  SupportPolygon out;
  if (n <= 2) {
    for (int i = 0; i < n; ++i) out.vertices[i] = pts[i];
    out.size = n;
    return out;
  }
  std::array<Vec2, 8> hull{};
  int k = 0;
  for (int i = 0; i < n; ++i) {
    while (k >= 2 && Cross(hull[k - 2], hull[k - 1], pts[i]) <= 0.0) --k;
    hull[k++] = pts[i];
  }
  for (int i = n - 2, lower = k + 1; i >= 0; --i) {
    while (k >= lower && Cross(hull[k - 2], hull[k - 1], pts[i]) <= 0.0) --k;
    hull[k++] = pts[i];
  }
  out.size = std::min(k - 1, 4);
  for (int i = 0; i < out.size; ++i) out.vertices[i] = hull[i];
  return out;
}

double DistanceOutside(const SupportPolygon& polygon, const Vec2& point) {
  const int n = polygon.size;
  if (n == 0) return std::numeric_limits<double>::infinity();
  if (n == 1) return (polygon.vertices[0] - point).norm();
  double nearest = std::numeric_limits<double>::infinity();
  bool inside = n >= 3;
  for (int i = 0; i < n; ++i) {
    const Vec2& a = polygon.vertices[i];
    const Vec2& b = polygon.vertices[(i + 1) % n];
    nearest = std::min(nearest, SegmentDistance(a, b, point));
    if (n >= 3 && Cross(a, b, point) < 0.0) inside = false;
    if (n == 2) break;
  }
  return inside ? -nearest : nearest;
}

StepRecoveryOutput StepRecovery::Update(double t, bool balancing, bool stepping_allowed,
                                        const SupportPolygon& support, const Vec2& cp_W,
                                        const Vec2& p_mid_W, const Vec2& v_xy, double yaw) {
  StepRecoveryOutput out;
  out.cp_outside = DistanceOutside(support, cp_W);
  if (!config_.enabled || !stepping_allowed) {
    Reset();
    return out;
  }
  if (!stepping_ && balancing && out.cp_outside > config_.margin) {
    stepping_ = true;
    out.started = true;
    start_time_ = t;
    settled_since_ = -1.0;
    ++count_;
    // lift the leg on the side the capture point went to (it steps outward; a step of the
    // other leg would cross over); straight ahead or behind: the left leg
    const Vec2 d = cp_W - p_mid_W;
    const double lateral = -std::sin(yaw) * d.x() + std::cos(yaw) * d.y();  // yaw frame y
    first_swing_leg_ = lateral < 0.0 ? 1 : 0;
  }
  if (stepping_) {
    const bool settled = v_xy.norm() < config_.settle_speed &&
                         (cp_W - p_mid_W).norm() < config_.settle_radius;
    if (!settled) {
      settled_since_ = -1.0;
    } else if (settled_since_ < 0.0) {
      settled_since_ = t;
    }
    if (settled_since_ >= 0.0 && t - settled_since_ >= config_.settle_time &&
        t - start_time_ >= config_.min_duration) {
      stepping_ = false;
      settled_since_ = -1.0;
    }
  }
  out.stepping = stepping_;
  out.first_swing_leg = first_swing_leg_;
  return out;
}

}  // namespace hector::control

#include "hector/control/balance_setpoint.h"

#include <algorithm>

#include "hector/common/types.h"
#include "hector/control/yaw_frame.h"

namespace hector::control {

Vec3 StanceComSetpoint(const std::array<Vec3, kNumLegs>& p_WF, double yaw, double height,
                       double offset_x) {
  const Vec3 mid = 0.5 * (p_WF[kLeft] + p_WF[kRight]);
  const Vec2 ahead_W = YawFrame(yaw).ToWorld(Vec2(offset_x, 0.0));
  return Vec3(mid.x() + ahead_W.x(), mid.y() + ahead_W.y(), mid.z() + height);
}

Vec2 PushLean(const Vec3& p_sp_W, const std::array<Vec3, kNumLegs>& p_WF, double yaw,
              const Vec3& f_ext_W, double mass, double h_com, double heel_length,
              double toe_length, const ExternalWrenchConfig& config) {
  if (config.lean_gain <= 0.0) return Vec2::Zero();
  Vec2 lean = -config.lean_gain * h_com / (mass * kGravity) * f_ext_W.head<2>();
  const double n = lean.norm();
  if (n > config.lean_max) lean *= config.lean_max / n;
  // keep the leaned CoM inside the feet's support (yaw frame) shrunk by lean_margin, so that
  // it can still come back when the push stops
  const YawFrame Y(yaw);
  const Vec2 f0 = Y.ToYaw(p_WF[kLeft]), f1 = Y.ToYaw(p_WF[kRight]);
  const Vec2 sp = Y.ToYaw(p_sp_W);
  const Vec2 lo(std::min(f0.x(), f1.x()) - heel_length + config.lean_margin,
                std::min(f0.y(), f1.y()) + config.lean_margin);
  const Vec2 hi(std::max(f0.x(), f1.x()) + toe_length - config.lean_margin,
                std::max(f0.y(), f1.y()) - config.lean_margin);
  Vec2 target = sp + Y.ToYaw(lean);
  for (int i = 0; i < 2; ++i) {
    // no lean along an axis whose shrunk support is empty or excludes the set point
    if (lo[i] > hi[i] || sp[i] < lo[i] || sp[i] > hi[i]) {
      target[i] = sp[i];
    } else {
      target[i] = std::clamp(target[i], lo[i], hi[i]);
    }
  }
  return Y.ToWorld(target - sp);
}

}  // namespace hector::control

// The balance set point's geometry (SPEC sections 7, 10): where the CoM stands above the feet,
// and how far it leans into a sustained push while staying inside the support of the two line
// feet. Pure geometry on W positions; no heap.
#pragma once

#include <array>

#include "hector/common/types.h"
#include "hector/control/wrench_observer.h"

namespace hector::control {

/// The standing CoM set point [m, W]: above the midpoint of the feet p_WF at `height` above
/// their mean height, `offset_x` ahead of it along the heading `yaw` [rad].
Vec3 StanceComSetpoint(const std::array<Vec3, kNumLegs>& p_WF, double yaw, double height,
                       double offset_x);

/// The horizontal shift [m, W] of the balance set point p_sp_W into a sustained external force
/// f_ext_W (the static CoM shift -h f_xy / (m g) that keeps the centre of pressure where it was
/// without the push; h the CoM height above the feet, m the mass), times lean_gain, at most
/// lean_max long, and clamped so that the leaned set point stays inside the feet's support
/// shrunk by lean_margin (no lean along an axis whose shrunk support is empty or excludes the
/// set point). heel_length / toe_length: the line foot's extent behind / ahead of p_WF [m].
Vec2 PushLean(const Vec3& p_sp_W, const std::array<Vec3, kNumLegs>& p_WF, double yaw,
              const Vec3& f_ext_W, double mass, double h_com, double heel_length,
              double toe_length, const ExternalWrenchConfig& config);

}  // namespace hector::control

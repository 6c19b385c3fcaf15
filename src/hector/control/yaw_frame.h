// The yaw frame Y of the trunk: W turned about z by the trunk's yaw (commands, footholds,
// speed errors and the support polygon are expressed in it). One helper for every W <-> Y
// conversion of the controller. No heap.
#pragma once

#include <cmath>

#include <Eigen/Core>

#include "hector/common/types.h"

namespace hector::control {

/// Horizontal rotation between W and the yaw frame Y at heading `yaw` [rad].
class YawFrame {
 public:
  explicit YawFrame(double yaw) : c_(std::cos(yaw)), s_(std::sin(yaw)) {}
  /// The horizontal part (x, y) of a W vector (2-D or 3-D; position or velocity), in Y.
  template <typename Derived>
  Vec2 ToYaw(const Eigen::MatrixBase<Derived>& v_W) const {
    return Vec2(c_ * v_W(0) + s_ * v_W(1), -s_ * v_W(0) + c_ * v_W(1));
  }
  /// A horizontal Y vector in W.
  template <typename Derived>
  Vec2 ToWorld(const Eigen::MatrixBase<Derived>& v_Y) const {
    return Vec2(c_ * v_Y(0) - s_ * v_Y(1), s_ * v_Y(0) + c_ * v_Y(1));
  }

 private:
  double c_, s_;
};

}  // namespace hector::control

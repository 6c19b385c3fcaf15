// The trunk state the controller is given each tick, and where it comes from (SPEC section
// 9). Frames (STYLE.md section 3): W world, B trunk.
#pragma once

#include <span>

#include "hector/common/types.h"
#include "hector/common/visit.h"

namespace hector::estimation {

/// Where the controller's trunk state comes from (control.state_source): the state estimator
/// (IMU, encoders, VIO; the default) or the simulator's ground truth ("cheater" mode, for
/// comparisons; simulation only).
enum class StateSourceKind { kGroundTruth, kEstimator };
inline constexpr EnumName<StateSourceKind> kStateSourceNames[] = {
    {StateSourceKind::kGroundTruth, "ground_truth"}, {StateSourceKind::kEstimator, "estimator"}};
/// Name table of StateSourceKind (common/visit.h).
constexpr std::span<const EnumName<StateSourceKind>> EnumNames(StateSourceKind) {
  return kStateSourceNames;
}

/// Pose and twist of the trunk B in W.
struct BaseState {
  Vec3 p_WB = Vec3::Zero();         // m, trunk origin in W
  Mat3 R_WB = Mat3::Identity();     // trunk orientation
  Vec3 v_WB = Vec3::Zero();         // m/s, trunk origin velocity in W
  Vec3 w_W = Vec3::Zero();          // rad/s, trunk angular velocity in W (= R_WB * w_B)
};

}  // namespace hector::estimation

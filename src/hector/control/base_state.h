// Trunk state as the low-level controllers read it (from the estimator or the simulator's
// ground truth). Frames (STYLE.md section 3): W world, B trunk.
#pragma once

#include <span>

#include "hector/common/types.h"
#include "hector/common/visit.h"

namespace hector::control {

/// Where the controller's trunk state comes from: the simulator's ground truth ("cheater"
/// mode) or the state estimator (SPEC section 9).
enum class StateSource { kGroundTruth, kEstimator };
inline constexpr EnumName<StateSource> kStateSourceNames[] = {
    {StateSource::kGroundTruth, "ground_truth"}, {StateSource::kEstimator, "estimator"}};
/// Name table of StateSource (common/visit.h).
constexpr std::span<const EnumName<StateSource>> EnumNames(StateSource) {
  return kStateSourceNames;
}

/// Pose and twist of the trunk B in W.
struct BaseState {
  Vec3 p_WB = Vec3::Zero();         // m, trunk origin in W
  Mat3 R_WB = Mat3::Identity();     // trunk orientation
  Vec3 v_WB = Vec3::Zero();         // m/s, trunk origin velocity in W
  Vec3 w_W = Vec3::Zero();          // rad/s, trunk angular velocity in W (= R_WB * w_B)
};

}  // namespace hector::control

// The simulator's ground truth of the robot's state (SPEC sections 9, 10). Not part of the
// robot interface (robot_interface.h): the MuJoCo plant offers it separately to the scenario
// runner (metrics, plots, log) and to the explicit ground-truth state source
// (estimation/ground_truth_source.h), which the runner wires only with
// control.state_source: ground_truth. The controller library never includes this header
// (tools/check_layout.sh checks it). Hardware has none.
#pragma once

#include <array>

#include "hector/common/types.h"

namespace hector::robot {

/// Simulator ground truth, for metrics, plots and the "cheater" state source.
struct GroundTruth {
  bool valid = false;
  Vec3 p_WB = Vec3::Zero();       // m, trunk origin
  Vec4 quat_WB = Vec4(1, 0, 0, 0);
  Vec3 v_WB = Vec3::Zero();       // m/s, trunk origin velocity in W
  Vec3 w_B = Vec3::Zero();        // rad/s, trunk angular velocity in B
  Vec3 p_WC = Vec3::Zero();       // m, whole-robot CoM
  Vec3 v_WC = Vec3::Zero();       // m/s, whole-robot CoM velocity
  std::array<Vec3, kNumLegs> p_WF{Vec3::Zero(), Vec3::Zero()};  // foot contact sites
  std::array<bool, kNumLegs> foot_contact{false, false};
  std::array<Vec3, kNumLegs> contact_force_W{Vec3::Zero(), Vec3::Zero()};   // N, ground on foot
  std::array<Vec3, kNumLegs> contact_moment_W{Vec3::Zero(), Vec3::Zero()};  // N m, about p_WF
  bool body_touches_ground = false;  // trunk/hip/thigh/arm geom in contact with floor/terrain
  double terrain_height_below = 0.0; // m, height of the static terrain under the trunk origin
  double payload_mass = 0.0;         // kg, mass of the payload held now (0: none)
  Vec3 p_WO = Vec3::Zero();          // m, centre of the payload held now (when payload_mass > 0)
};

}  // namespace hector::robot

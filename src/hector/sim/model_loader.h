// Builds the controller's RobotModel (src/hector/model, MuJoCo-free) from an MJCF model, so
// the simulator and the controller share one source of truth (SPEC section 2,
// facts/hector_model.md). Reads body offsets and orientations, joint axes, ranges, armature
// and damping, actuator ctrlrange (torque limits), link mass properties (merging bodies welded
// to a link, e.g. motor housings), the foot contact geometry and the "stand" keyframe.
#pragma once

#include <mujoco/mujoco.h>

#include <string>

#include "hector/common/types.h"
#include "hector/model/robot_model.h"

namespace hector::sim {

/// Builds and finalizes the RobotModel of a HECTOR MJCF (humanoid if it has the arm joints,
/// biped otherwise). Expects body "trunk", joints "<side>_<joint>" (model::kSideNames,
/// model::kLegJointSuffixes, model::kArmJointSuffixes), sites "<side>_foot" and "<side>_hand",
/// one motor per joint, a foot contact capsule geom "<side>_foot" along the foot's x axis, and
/// the peak joint speeds [rad/s] as <numeric name="hector_leg_velocity_limit"> (5 values, leg
/// joint order) and, with arms, "hector_arm_velocity_limit" (3 values): MJCF has no velocity
/// limit of its own. The peak torque of a joint is its motor's ctrlrange times gear.
/// Throws hector::ConfigError naming `source` when something is missing or malformed.
model::RobotModel BuildRobotModel(const mjModel& m, const std::string& source = "mjModel");

/// Loads the MJCF file and builds its RobotModel.
model::RobotModel LoadRobotModel(const std::string& path);

/// Composite mass properties of the robot as MuJoCo computes them: mj_forward at keyframe
/// `key`, summing every body in the trunk's kinematic tree (body_mass, xipos, ximat,
/// body_inertia).
struct MeasuredInertia {
  double mass = 0.0;              // kg
  Vec3 p_WC = Vec3::Zero();       // m, CoM in W
  Mat3 inertia_W = Mat3::Zero();  // kg m^2, about the CoM, expressed in W
  Mat3 inertia_B = Mat3::Zero();  // the same expressed in the trunk frame B
  Vec3 p_WB = Vec3::Zero();       // m, trunk origin in W
  Mat3 R_WB = Mat3::Identity();
};
MeasuredInertia MeasureCompositeInertia(const mjModel& m, const std::string& key = "stand");

}  // namespace hector::sim

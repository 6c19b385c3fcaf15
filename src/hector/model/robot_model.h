// Plain-data description of the robot for the controller (SPEC sections 2-3): serial chains
// from the trunk to each foot contact point and hand, link mass properties, joint limits.
// No MuJoCo here: sim/model_loader builds a RobotModel from the MJCF, so the simulator and the
// controller share one source of truth. The model is constant after FinalizeRobotModel();
// algorithms (kinematics.h, srbd_params.h) read `const RobotModel&` and write their own data.
//
// Frames (STYLE.md section 3): B trunk, L a link frame, F foot (sole, at the ankle
// projection), E end point (F for legs, hand for arms), C centre of mass.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <string_view>

#include "hector/common/types.h"

namespace hector::model {

/// Joint index inside a leg chain (also the order of robot_interface.h).
enum LegJoint : int { kHipYaw = 0, kHipRoll = 1, kThigh = 2, kKnee = 3, kAnkle = 4 };
/// Joint index inside an arm chain.
enum ArmJoint : int { kShoulderYaw = 0, kShoulderPitch = 1, kElbow = 2 };

/// Name prefixes of the legs / arms (index kLeft = 0, kRight = 1) and joint name suffixes used
/// in the MJCF: joint "<side>_<suffix>", e.g. "left_knee", "right_shoulder_pitch".
inline constexpr std::array<const char*, 2> kSideNames = {"left", "right"};
inline constexpr std::array<const char*, kLegJoints> kLegJointSuffixes = {
    "hip_yaw", "hip_roll", "thigh", "knee", "ankle"};
inline constexpr std::array<const char*, kArmJoints> kArmJointSuffixes = {
    "shoulder_yaw", "shoulder_pitch", "elbow"};
/// The MJCF name "<side>_<suffix>" of a joint, site or geom of side `side` (kLeft, kRight),
/// e.g. "left_knee", "right_foot".
inline std::string SidedName(int side, std::string_view suffix) {
  return std::string(kSideNames[static_cast<std::size_t>(side)]) + "_" + std::string(suffix);
}

/// Mass properties of one rigid link together with everything welded to it (motor housings),
/// in the link frame L.
struct LinkInertia {
  double mass = 0.0;                 // kg
  Vec3 p_LC = Vec3::Zero();          // m, CoM measured and expressed in L
  Mat3 inertia_C = Mat3::Zero();     // kg m^2, about the CoM, expressed in L
};

/// Limits and drive parameters of one joint (SPEC sections 3 and 14).
struct JointLimits {
  double q_min = 0.0;     // rad
  double q_max = 0.0;     // rad
  double qd_max = 0.0;    // rad/s, peak speed (21.0; knee 13.6)
  double tau_max = 0.0;   // N m, peak torque, symmetric (33.5; knee 51.9)
  double armature = 0.0;  // kg m^2, reflected rotor inertia
  double damping = 0.0;   // N m s/rad, viscous
};

/// One revolute joint and the link L it moves. P is the parent link frame (B for the first
/// joint of a chain). At q = 0 the frame L sits at p_PL in P with orientation R_PL; the joint
/// rotates L about the unit axis `axis_L` (expressed in L) through L's origin.
struct ChainLink {
  std::string joint_name;               // MJCF joint name, e.g. "left_knee"
  Vec3 p_PL = Vec3::Zero();             // m
  Mat3 R_PL = Mat3::Identity();
  Vec3 axis_L = Vec3::UnitZ();
  JointLimits limits;
  LinkInertia inertia;
};

/// A serial chain of N revolute joints from the trunk B to an end frame E (the foot contact
/// frame F for a leg, the hand for an arm).
template <int N>
struct Chain {
  static constexpr int kNumJoints = N;
  std::array<ChainLink, N> links;
  Vec3 p_LE = Vec3::Zero();       // m, end point in the last link frame
  Mat3 R_LE = Mat3::Identity();   // end frame orientation in the last link frame
};
using LegChain = Chain<kLegJoints>;
using ArmChain = Chain<kArmJoints>;

/// The whole robot (humanoid or biped form).
struct RobotModel {
  std::string name;                    // MJCF model name
  bool has_arms = false;               // true: humanoid form (16 joints), false: biped (10)
  LinkInertia trunk;                   // trunk, frame B, with everything welded to it
  std::array<LegChain, kNumLegs> legs;  // kLeft, kRight
  std::array<ArmChain, kNumArms> arms;  // used only when has_arms
  double toe_length = 0.0;             // l_t, m: toe contact ahead of the ankle projection
  double heel_length = 0.0;            // l_h, m: heel contact behind the ankle projection
  /// Nominal stance joint angles (MJCF keyframe "stand"), joint order of robot_interface.h.
  JointVector q_nominal = JointVector::Zero();

  // Derived by FinalizeRobotModel() from the fields above.
  double total_mass = 0.0;                       // kg
  Vec3 p_BC_nominal = Vec3::Zero();              // whole-robot CoM in B at q_nominal
  Mat3 composite_inertia_B = Mat3::Zero();       // about that CoM, in B, at q_nominal
  double nominal_trunk_height = 0.0;             // m, trunk origin above the soles (level B)
  double nominal_com_height = 0.0;               // m, CoM above the soles (level B)

  /// 16 (humanoid) or 10 (biped).
  int num_joints() const { return has_arms ? kMaxJoints : kLegJointsTotal; }
};

/// Computes the derived fields (total mass, composite inertia and heights at q_nominal) and
/// checks the model (HECTOR_DEMAND: unit axes, rotations, positive masses, q_min < q_max).
void FinalizeRobotModel(RobotModel* model);

/// The 5 joint angles of leg `leg` out of a full joint vector.
inline Vec5 LegJointsOf(const JointVector& q, int leg) {
  return q.segment<kLegJoints>(leg * kLegJoints);
}
/// The 3 joint angles of arm `arm` out of a full joint vector.
inline Vec3 ArmJointsOf(const JointVector& q, int arm) {
  return q.segment<kArmJoints>(kLegJointsTotal + arm * kArmJoints);
}
/// Joint `index` (joint order of robot_interface.h) and the link it moves. The model is the one
/// owner of the joint facts read from the MJCF: its name (ChainLink::joint_name, e.g.
/// "left_knee"), range, peak speed and peak torque; the plant, the logs and the plots read
/// them from here.
const ChainLink& JointOf(const RobotModel& model, int index);
/// Limits of joint `index` (joint order of robot_interface.h).
const JointLimits& JointLimitsOf(const RobotModel& model, int index);

}  // namespace hector::model

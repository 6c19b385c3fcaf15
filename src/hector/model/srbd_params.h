// Mass properties for the single-rigid-body model of the MPC (SPEC sections 3-4), computed
// from the RobotModel with rigid-body math: each link's inertia rotated into B and moved to
// the common CoM with the parallel-axis theorem, I_C = sum_i R_BL I_i R_BL^T
// + m_i (|r_i|^2 Id - r_i r_i^T), r_i = p_BCi - p_BC.
#pragma once

#include "hector/common/types.h"
#include "hector/model/robot_model.h"

namespace hector::model {

/// Mass, CoM and rotational inertia about that CoM of a set of links, in the trunk frame B.
struct MassProperties {
  double mass = 0.0;                // kg
  Vec3 p_BC = Vec3::Zero();         // m, CoM measured and expressed in B
  Mat3 inertia_B = Mat3::Zero();    // kg m^2, about p_BC, expressed in B
};

/// Which links count.
enum class LinkSet {
  kWholeRobot,  // every link
  /// The SRBD proper (SPEC section 3): trunk, shoulder (yaw) links, hip yaw and hip roll links
  /// and thighs with their motor housings; not calves, feet, upper arms and forearms.
  kSrbdOnly,
  /// Everything but the legs: trunk and (humanoid) arms. With the legs' momentum modelled on
  /// their own (leg_motion.h), this is the rigid body the MPC turns.
  kUpperBody,
};

/// Composite mass properties of `links` in joint configuration q (joint order of
/// robot_interface.h; arm entries ignored for the biped).
MassProperties ComputeMassProperties(const RobotModel& model, const JointVector& q,
                                     LinkSet links = LinkSet::kWholeRobot);

/// Rotational inertia of `mp` about the point p_BO (B), in B (parallel-axis theorem).
Mat3 InertiaAbout(const MassProperties& mp, const Vec3& p_BO);

/// The SRBD parameters the MPC uses (SPEC section 3): the total mass and the whole-robot
/// composite inertia about the CoM at the nominal stance, plus the SRBD-only values for
/// comparison with Table 1.
struct SrbdParameters {
  double mass = 0.0;                  // kg, total robot mass
  Vec3 p_BC = Vec3::Zero();           // m, whole-robot CoM in B at the nominal stance
  Mat3 inertia_B = Mat3::Zero();      // kg m^2, whole robot about p_BC, in B
  MassProperties srbd_only;           // trunk + shoulders + hips + thighs alone
  MassProperties upper_body;          // trunk + arms (everything above the hip yaw joints)
};

/// SRBD parameters at model.q_nominal.
SrbdParameters ComputeSrbdParameters(const RobotModel& model);

/// m (|r|^2 Id - r r^T): inertia of a point mass m at offset r about the origin.
Mat3 PointMassInertia(double mass, const Vec3& r);

}  // namespace hector::model

// Gravity compensation of a serial chain's own links (arms, swing legs, stance legs): the
// joint torques that hold every link of the chain against gravity with the trunk fixed,
//   tau = sum_i J_Ci^T (m_i g e_z)   (J_Ci: linear Jacobian of link i's CoM, in B),
// i.e. minus the generalized gravity force of the chain's joint coordinates. Optionally a
// point load of mass m_load at the chain's end point (a held payload). No heap.
#pragma once

#include <Eigen/Core>

#include "hector/common/types.h"
#include "hector/model/kinematics.h"
#include "hector/model/robot_model.h"

namespace hector::control {

/// Gravity-holding torques [N m] of `chain` at the kinematics `kin` (from
/// ComputeChainKinematics at the same q) with the trunk orientation R_WB. g = kGravity,
/// end_load_mass [kg] acts at the end point p_BE.
template <int N>
Eigen::Matrix<double, N, 1> ChainGravityTorque(const model::Chain<N>& chain,
                                               const model::ChainKinematics<N>& kin,
                                               const Mat3& R_WB, double end_load_mass = 0.0);

extern template Vec5 ChainGravityTorque<kLegJoints>(const model::LegChain&,
                                                    const model::LegKinematics&, const Mat3&,
                                                    double);
extern template Vec3 ChainGravityTorque<kArmJoints>(const model::ArmChain&,
                                                    const model::ArmKinematics&, const Mat3&,
                                                    double);

}  // namespace hector::control

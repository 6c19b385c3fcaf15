// Forward kinematics and contact-point Jacobians of the leg and arm chains (SPEC sections 2
// and 7). Tested against MuJoCo's mj_jacSite on the same MJCF and against finite
// differences. No heap allocation: fixed-size Eigen types only.
#pragma once

#include <array>

#include <Eigen/Core>

#include "hector/common/types.h"
#include "hector/model/robot_model.h"

namespace hector::model {

/// Results of one chain evaluation. E is the chain's end frame: the foot contact frame F
/// (sole, at the ankle projection) for a leg, the hand for an arm.
template <int N>
struct ChainKinematics {
  std::array<Vec3, N> p_BL;  // link frame origins, measured and expressed in B
  std::array<Mat3, N> R_BL;  // link frame orientations in B
  Vec3 p_BE = Vec3::Zero();  // end point in B
  Mat3 R_BE = Mat3::Identity();
  /// Rows [v (3); omega (3)] of frame E relative to the trunk, expressed in B, columns the
  /// chain's joints: [v_BE; w_BE] = J_B * qd.
  Eigen::Matrix<double, 6, N> J_B = Eigen::Matrix<double, 6, N>::Zero();
  // World-frame results, filled only by the overloads that take the base pose.
  Vec3 p_WE = Vec3::Zero();
  Mat3 R_WE = Mat3::Identity();
  /// Joint columns of the world-frame Jacobian (the base's own velocity not included):
  /// J_W = blockdiag(R_WB, R_WB) * J_B, the same columns as mj_jacSite's joint columns.
  Eigen::Matrix<double, 6, N> J_W = Eigen::Matrix<double, 6, N>::Zero();
};
using LegKinematics = ChainKinematics<kLegJoints>;
using ArmKinematics = ChainKinematics<kArmJoints>;

/// Link poses, end pose and J_B of `chain` at joint angles q (rad).
template <int N>
void ComputeChainKinematics(const Chain<N>& chain, const Eigen::Matrix<double, N, 1>& q,
                            ChainKinematics<N>* data);
/// Fills p_WE, R_WE and J_W from the B-frame results and the base pose (p_WB, R_WB).
template <int N>
void ExpressChainInWorld(const Vec3& p_WB, const Mat3& R_WB, ChainKinematics<N>* data);

extern template void ComputeChainKinematics<kLegJoints>(const LegChain&, const Vec5&,
                                                         LegKinematics*);
extern template void ComputeChainKinematics<kArmJoints>(const ArmChain&, const Vec3&,
                                                         ArmKinematics*);
extern template void ExpressChainInWorld<kLegJoints>(const Vec3&, const Mat3&, LegKinematics*);
extern template void ExpressChainInWorld<kArmJoints>(const Vec3&, const Mat3&, ArmKinematics*);

/// Foot contact point p_BF, foot orientation R_BF and the 6x5 Jacobian J_B of leg `leg`
/// (kLeft / kRight) at its joint angles q (hip yaw, hip roll, thigh, knee, ankle).
void ComputeLegKinematics(const RobotModel& model, int leg, const Vec5& q, LegKinematics* data);
/// As above, plus p_WF, R_WF and J_W for the trunk pose (p_WB, R_WB).
void ComputeLegKinematics(const RobotModel& model, int leg, const Vec5& q, const Vec3& p_WB,
                          const Mat3& R_WB, LegKinematics* data);
/// Hand position/orientation and the 6x3 Jacobian in B of arm `arm` (requires has_arms).
void ComputeArmKinematics(const RobotModel& model, int arm, const Vec3& q, ArmKinematics* data);
/// As above, plus the world-frame results for the trunk pose (p_WB, R_WB).
void ComputeArmKinematics(const RobotModel& model, int arm, const Vec3& q, const Vec3& p_WB,
                          const Mat3& R_WB, ArmKinematics* data);

}  // namespace hector::model

// Fixed-size Eigen aliases used across the controller (STYLE.md section 5: fixed-size types
// for small objects, so nothing in the 1 kHz path allocates).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace hector {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Vec4 = Eigen::Vector4d;
using Vec5 = Eigen::Matrix<double, 5, 1>;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat3 = Eigen::Matrix3d;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Quat = Eigen::Quaterniond;  // construct as Quat(w, x, y, z), never from coeffs()

/// Number of joints per leg (hip yaw, hip roll, thigh, knee, ankle) and per arm
/// (shoulder yaw, shoulder pitch, elbow pitch). SPEC section 3.
inline constexpr int kLegJoints = 5;
inline constexpr int kArmJoints = 3;
inline constexpr int kNumLegs = 2;
inline constexpr int kNumArms = 2;
/// Largest actuated joint count (humanoid form); the biped form uses the first kLegJointsTotal.
inline constexpr int kLegJointsTotal = kNumLegs * kLegJoints;              // 10
inline constexpr int kMaxJoints = kLegJointsTotal + kNumArms * kArmJoints;  // 16

/// Leg index: 0 left (+y), 1 right (-y).
enum Leg : int { kLeft = 0, kRight = 1 };

/// Contact-point Jacobians: rows [v (3); omega (3)], columns the leg's or arm's joints.
using LegJacobian = Eigen::Matrix<double, 6, kLegJoints>;
using ArmJacobian = Eigen::Matrix<double, 6, kArmJoints>;
using JointVector = Eigen::Matrix<double, kMaxJoints, 1>;

inline constexpr double kGravity = 9.81;  // m/s^2, SPEC section 4 (MuJoCo models use the same)

}  // namespace hector

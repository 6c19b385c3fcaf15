// Rotation helpers. Conventions (SPEC section 4, STYLE.md section 3):
//  - Euler angles Theta = (roll phi, pitch theta, yaw psi), Z-Y-X order:
//    R_WB = Rz(psi) * Ry(theta) * Rx(phi).
//  - omega_W = E(Theta) * Theta_dot with E = [c_th c_psi, -s_psi, 0; c_th s_psi, c_psi, 0;
//    -s_th, 0, 1] (world-frame angular velocity). Singular at pitch = +-90 deg.
//  - Quaternions are (w, x, y, z).
#pragma once

#include "hector/common/types.h"

namespace hector {

Mat3 RotX(double angle);
Mat3 RotY(double angle);
Mat3 RotZ(double angle);

/// R_WB from Z-Y-X Euler angles rpy = (roll, pitch, yaw).
Mat3 RotationFromEulerZyx(const Vec3& rpy);
/// Z-Y-X Euler angles (roll, pitch, yaw) of R_WB; pitch in [-pi/2, pi/2], yaw in (-pi, pi].
Vec3 EulerZyxFromRotation(const Mat3& R_WB);
/// E(Theta): maps Euler rates to world angular velocity, omega_W = E * Theta_dot.
Mat3 EulerRateToWorldOmega(const Vec3& rpy);
/// E(Theta)^-1: Theta_dot = E^-1 * omega_W. Requires |pitch| < pi/2.
Mat3 WorldOmegaToEulerRate(const Vec3& rpy);
/// Skew-symmetric matrix: Skew(a) * b = a x b.
Mat3 Skew(const Vec3& a);
/// Rotation matrix of a unit quaternion given as (w, x, y, z).
Mat3 RotationFromQuat(double w, double x, double y, double z);
/// Yaw angle (Z-Y-X) of a rotation matrix.
double YawOf(const Mat3& R_WB);
/// A frame lying on a plane with normal n (W, z up): z = n, x = the heading (cos yaw, sin yaw,
/// 0) tilted vertically into the plane (its yaw stays `yaw`), y = z x x. With n = W z it is
/// RotZ(yaw).
Mat3 PlaneFrame(double yaw, const Vec3& normal_W);
/// Wraps an angle to (-pi, pi].
double WrapAngle(double angle);

}  // namespace hector

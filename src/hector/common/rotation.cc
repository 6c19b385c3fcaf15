#include "hector/common/rotation.h"

#include <algorithm>
#include <cmath>

namespace hector {

Mat3 RotX(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Mat3 R;
  R << 1, 0, 0, 0, c, -s, 0, s, c;
  return R;
}

Mat3 RotY(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Mat3 R;
  R << c, 0, s, 0, 1, 0, -s, 0, c;
  return R;
}

Mat3 RotZ(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Mat3 R;
  R << c, -s, 0, s, c, 0, 0, 0, 1;
  return R;
}

Mat3 PlaneFrame(double yaw, const Vec3& normal_W) {
  const Vec3 z = normal_W.normalized();
  const Vec3 heading(std::cos(yaw), std::sin(yaw), 0.0);
  // x: the heading tilted up or down into the plane (its yaw stays the heading's)
  const Vec3 x = z.z() > 1e-9 ? Vec3((heading - heading.dot(z) / z.z() * Vec3::UnitZ()).normalized())
                               : heading;
  Mat3 R;
  R.col(0) = x;
  R.col(1) = z.cross(x);
  R.col(2) = z;
  return R;
}

Mat3 RotationFromEulerZyx(const Vec3& rpy) {
  return RotZ(rpy.z()) * RotY(rpy.y()) * RotX(rpy.x());
}

Vec3 EulerZyxFromRotation(const Mat3& R) {
  // R = Rz(psi) Ry(theta) Rx(phi): R(2,0) = -sin(theta)
  const double s_theta = std::clamp(-R(2, 0), -1.0, 1.0);
  const double theta = std::asin(s_theta);
  const double phi = std::atan2(R(2, 1), R(2, 2));
  const double psi = std::atan2(R(1, 0), R(0, 0));
  return Vec3(phi, theta, psi);
}

Mat3 EulerRateToWorldOmega(const Vec3& rpy) {
  const double ct = std::cos(rpy.y()), st = std::sin(rpy.y());
  const double cp = std::cos(rpy.z()), sp = std::sin(rpy.z());
  Mat3 E;
  E << ct * cp, -sp, 0, ct * sp, cp, 0, -st, 0, 1;
  return E;
}

Mat3 WorldOmegaToEulerRate(const Vec3& rpy) {
  const double ct = std::cos(rpy.y()), st = std::sin(rpy.y());
  const double cp = std::cos(rpy.z()), sp = std::sin(rpy.z());
  // inverse of E above (closed form)
  Mat3 Einv;
  Einv << cp / ct, sp / ct, 0, -sp, cp, 0, cp * st / ct, sp * st / ct, 1;
  return Einv;
}

Mat3 Skew(const Vec3& a) {
  Mat3 S;
  S << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return S;
}

Mat3 RotationFromQuat(double w, double x, double y, double z) {
  return Quat(w, x, y, z).normalized().toRotationMatrix();
}

double YawOf(const Mat3& R) { return std::atan2(R(1, 0), R(0, 0)); }

double WrapAngle(double a) {
  a = std::remainder(a, 2.0 * M_PI);
  if (a <= -M_PI) a += 2.0 * M_PI;
  return a;
}

}  // namespace hector

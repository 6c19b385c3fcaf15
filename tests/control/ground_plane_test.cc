// The ground plane estimate (src/hector/control/ground_plane.h) from feet standing and walking
// on known ground: a slope in any heading, a lateral slope, slats (flat tops at different
// heights), and a robot stopping on a slope; and PlaneFrame (common/rotation.h).
#include "hector/control/ground_plane.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

#include "hector/common/rotation.h"

namespace hector::control {
namespace {

constexpr double kDt = 0.001;

// ground z = g . xy; a foot at xy lying on it with heading yaw
struct Ground {
  Vec2 g = Vec2::Zero();
  Vec3 Foot(double x, double y) const { return Vec3(x, y, g.dot(Vec2(x, y))); }
  Mat3 Sole(double yaw) const { return PlaneFrame(yaw, Vec3(-g.x(), -g.y(), 1.0)); }
};

// walks `steps` steps of `step` m along heading yaw over the ground, feet 0.18 m apart,
// alternating single stances of 0.2 s; returns the estimator after the walk
void Walk(const Ground& ground, double yaw, int steps, double step, GroundPlaneEstimator* est,
          const std::function<double(double, double)>& z_extra = nullptr) {
  const Vec2 h(std::cos(yaw), std::sin(yaw)), l(-std::sin(yaw), std::cos(yaw));
  auto at = [&](double s, int leg) {
    const Vec2 xy = s * h + (leg == kLeft ? 0.09 : -0.09) * l;
    Vec3 p = ground.Foot(xy.x(), xy.y());
    if (z_extra) p.z() += z_extra(xy.x(), xy.y());
    return p;
  };
  std::array<double, kNumLegs> s{0.0, 0.0};
  est->Reset({at(0.0, kLeft), at(0.0, kRight)});
  for (int k = 0; k < steps; ++k) {
    const int swing = k % 2;
    s[swing] += step;
    for (int i = 0; i < 200; ++i) {
      std::array<bool, kNumLegs> contact{true, true};
      contact[swing] = false;
      est->Update(kDt, contact, {at(s[kLeft], kLeft), at(s[kRight], kRight)},
                  {ground.Sole(yaw), ground.Sole(yaw)});
    }
  }
}

TEST(GroundPlaneTest, PlaneFrameLiesOnThePlaneAlongTheHeading) {
  const Vec3 n = Vec3(-0.3, 0.1, 1.0).normalized();
  const Mat3 R = PlaneFrame(0.7, n);
  EXPECT_LT((R.transpose() * R - Mat3::Identity()).norm(), 1e-12);
  EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
  EXPECT_LT((R.col(2) - n).norm(), 1e-12);
  // x is the heading tilted into the plane: same horizontal direction
  const Vec2 x_xy = R.col(0).head<2>().normalized();
  EXPECT_NEAR(std::atan2(x_xy.y(), x_xy.x()), 0.7, 1e-12);
  EXPECT_LT((PlaneFrame(0.7, Vec3::UnitZ()) - RotZ(0.7)).norm(), 1e-12);
}

TEST(GroundPlaneTest, SlopeAlongAnyHeadingIsFoundFromTheSoles) {
  const double slope = std::tan(18.0 * std::numbers::pi / 180.0);
  for (const double yaw : {0.0, 0.8, -2.0, std::numbers::pi}) {
    for (const double sign : {1.0, -1.0}) {  // up and down
      Ground ground;
      ground.g = sign * slope * Vec2(std::cos(yaw), std::sin(yaw));
      GroundPlaneEstimator est;
      est.Setup(GroundPlaneConfig{});
      Walk(ground, yaw, 8, 0.12, &est);
      const GroundPlane& p = est.plane();
      EXPECT_NEAR(p.gradient.x(), ground.g.x(), 1e-3) << yaw << " " << sign;
      EXPECT_NEAR(p.gradient.y(), ground.g.y(), 1e-3) << yaw << " " << sign;
      EXPECT_NEAR(p.RiseAlong(yaw), sign * 18.0 * std::numbers::pi / 180.0, 1e-3);
      // the plane passes through the feet
      const Vec3 f = ground.Foot(0.5 * p.point_W.x(), 0.5 * p.point_W.y());
      EXPECT_NEAR(p.HeightAt(f.x(), f.y()), f.z(), 1e-3);
    }
  }
}

TEST(GroundPlaneTest, LateralSlopeFromTheFeetSideBySide) {
  // a line foot cannot see the lateral slope: it comes from the two feet in double stance
  Ground ground;
  ground.g = Vec2(0.0, 0.15);
  GroundPlaneConfig config;
  GroundPlaneEstimator est;
  est.Setup(config);
  est.Reset({ground.Foot(0.0, 0.09), ground.Foot(0.0, -0.09)});
  const Mat3 level_sole = RotZ(0.0);  // lateral tilt is not in the sole of a line foot
  for (int i = 0; i < 4000; ++i) {
    est.Update(kDt, {true, true}, {ground.Foot(0.0, 0.09), ground.Foot(0.0, -0.09)},
               {level_sole, level_sole});
  }
  EXPECT_NEAR(est.plane().gradient.y(), 0.15, 1e-3);
  EXPECT_NEAR(est.plane().gradient.x(), 0.0, 1e-9);
}

TEST(GroundPlaneTest, FlatSlatsAtDifferentHeightsDoNotTiltThePlane) {
  // 6 cm slats: a foot on a slat top and one on the floor, both soles level
  Ground flat;
  GroundPlaneEstimator est;
  est.Setup(GroundPlaneConfig{});
  auto slats = [](double x, double) { return std::fmod(x, 0.6) < 0.15 ? 0.06 : 0.0; };
  Walk(flat, 0.0, 10, 0.12, &est, slats);
  EXPECT_LT(est.plane().gradient.norm(), 1e-9);
  // the height is the feet's mean
  const double z = est.plane().point_W.z();
  EXPECT_GE(z, 0.0);
  EXPECT_LE(z, 0.06);
}

TEST(GroundPlaneTest, StoppingOnASlopeKeepsIt) {
  const double slope = 0.3;
  Ground ground;
  ground.g = Vec2(slope, 0.0);
  GroundPlaneEstimator est;
  est.Setup(GroundPlaneConfig{});
  Walk(ground, 0.0, 6, 0.12, &est);
  // double stance, feet not side by side: the slope stays
  const Vec3 l = ground.Foot(0.36, 0.09), r = ground.Foot(0.36, -0.09);
  for (int i = 0; i < 2000; ++i) {
    est.Update(kDt, {true, true}, {l, r}, {ground.Sole(0.0), ground.Sole(0.0)});
  }
  EXPECT_NEAR(est.plane().gradient.x(), slope, 1e-3);
  // a swing foot in the air (not in contact) does not move the estimate
  const Vec2 before = est.plane().gradient;
  for (int i = 0; i < 200; ++i) {
    est.Update(kDt, {true, false}, {l, Vec3(0.5, -0.09, 0.3)}, {ground.Sole(0.0), RotY(0.5)});
  }
  EXPECT_NEAR((est.plane().gradient - before).norm(), 0.0, 1e-9);
}

TEST(GroundPlaneTest, SlopeIsClampedAndOffMeansFlat) {
  GroundPlaneConfig config;
  config.max_slope_deg = 10.0;
  Ground steep;
  steep.g = Vec2(0.6, 0.0);
  GroundPlaneEstimator est;
  est.Setup(config);
  Walk(steep, 0.0, 8, 0.12, &est);
  EXPECT_NEAR(est.plane().gradient.norm(), std::tan(10.0 * std::numbers::pi / 180.0), 1e-9);
  config.use = false;
  est.Setup(config);
  Walk(steep, 0.0, 8, 0.12, &est);
  EXPECT_EQ(est.plane().gradient.norm(), 0.0);
}

}  // namespace
}  // namespace hector::control

namespace hector::control {
namespace {

TEST(GroundPlaneTest, OneSoleRockingOnAnEdgeDoesNotTiltThePlane) {
  // level ground; one stance of one foot reads a 30 deg sole (on a slat edge): the median of
  // the stance readings keeps the slope at zero
  GroundPlaneEstimator est;
  est.Setup(GroundPlaneConfig{});
  const Vec3 l(0.0, 0.09, 0.0), r(0.0, -0.09, 0.0);
  est.Reset({l, r});
  const Mat3 level = RotZ(0.0);
  const Mat3 tilted = RotY(-30.0 * std::numbers::pi / 180.0);  // toe up 30 deg
  auto stance = [&](int leg, const Mat3& R) {
    for (int i = 0; i < 200; ++i) {
      std::array<bool, kNumLegs> contact{false, false};
      contact[leg] = true;
      est.Update(kDt, contact, {l, r}, {R, R});
    }
  };
  stance(kLeft, level);
  stance(kRight, level);
  stance(kLeft, tilted);
  EXPECT_LT(est.plane().gradient.norm(), 1e-9);
  stance(kRight, level);
  EXPECT_LT(est.plane().gradient.norm(), 1e-9);
  // two tilted stances in a row are a slope
  stance(kLeft, tilted);
  stance(kRight, tilted);
  EXPECT_NEAR(est.plane().gradient.x(), std::tan(30.0 * std::numbers::pi / 180.0), 1e-3);
}

}  // namespace
}  // namespace hector::control

namespace hector::control {
namespace {

// walks along x from level ground over the top of a ramp going down with gradient -0.3 from
// x = 0.3 m; returns the plane's gradient along x at the end of each stance
std::vector<double> WalkOverTheTop(const GroundPlaneConfig& config) {
  const double top = 0.3, slope = -0.3;
  auto z = [&](double x) { return x < top ? 0.0 : slope * (x - top); };
  auto sole = [&](double x) { return x < top ? RotZ(0.0) : RotY(-std::atan(slope)); };
  GroundPlaneEstimator est;
  est.Setup(config);
  std::array<double, kNumLegs> x{0.0, 0.0};
  auto foot = [&](int leg) { return Vec3(x[leg], leg == kLeft ? 0.09 : -0.09, z(x[leg])); };
  est.Reset({foot(kLeft), foot(kRight)});
  std::vector<double> g;
  for (int k = 0; k < 8; ++k) {
    const int swing = k % 2;
    x[swing] += 0.12 * (k == 0 ? 1.0 : 2.0);
    for (int i = 0; i < 200; ++i) {
      std::array<bool, kNumLegs> contact{true, true};
      contact[1 - swing] = i < 20;  // a short double stance, then single stance on `swing`
      est.Update(kDt, contact, {foot(kLeft), foot(kRight)}, {sole(x[kLeft]), sole(x[kRight])});
    }
    g.push_back(est.plane().gradient.x());
  }
  return g;
}

TEST(GroundPlaneTest, ASoleSettlingBelowThePlaneTellsTheSlopeAtOnce) {
  // footholds at x = 0.12, 0.24 (level), 0.36 (the first on the ramp, 1.8 cm below the
  // level plane), 0.48, ...
  GroundPlaneConfig config;
  const std::vector<double> g = WalkOverTheTop(config);
  EXPECT_NEAR(g[1], 0.0, 1e-9);  // both feet still on the level top
  EXPECT_NEAR(g[2], -0.3, 0.015);  // the first stance on the ramp (low pass 0.05 s)
  EXPECT_NEAR(g.back(), -0.3, 1e-3);
  // without the rule the median of three stances waits for the second stance on the ramp
  config.drop_height = 0.0;
  const std::vector<double> g_median = WalkOverTheTop(config);
  EXPECT_NEAR(g_median[2], 0.0, 1e-9);
  EXPECT_NEAR(g_median[3], -0.3, 0.015);
}

}  // namespace
}  // namespace hector::control

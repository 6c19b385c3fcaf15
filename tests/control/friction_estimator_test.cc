// The friction estimate (src/hector/control/friction_estimator.h): it holds mpc.mu while the
// stance feet stay put, drops at a slip (once per stance, down to mu_min), ignores swing feet
// and touchdown impacts, and recovers without slips.
#include "hector/control/friction_estimator.h"

#include <gtest/gtest.h>

#include <cmath>

namespace hector::control {
namespace {

constexpr double kDt = 0.001;
constexpr double kHalfWeight = 80.0;  // N, m g / 2
constexpr double kLoaded = 100.0;     // N, a stance foot's normal force

// `ticks` ticks with the left foot in stance slipping at v_left [m/s], the right foot in the air
void LeftStance(FrictionEstimator* f, int ticks, double v_left) {
  for (int i = 0; i < ticks; ++i) {
    f->Update(kDt, {true, false}, {v_left, 2.0}, {kLoaded, 0.0});
  }
}

TEST(FrictionEstimatorTest, HoldsTheNominalWhileFeetStayPut) {
  FrictionEstimator f;
  FrictionEstimatorConfig c;
  c.use = true;
  f.Setup(c, 0.6, kHalfWeight);
  // the swing foot moves fast, the stance foot creeps slowly: no slip
  LeftStance(&f, 1000, 0.05);
  EXPECT_EQ(f.mu(), 0.6);
  EXPECT_EQ(f.slips(), 0);
}

TEST(FrictionEstimatorTest, ASlipLowersItOncePerStanceDownToTheMinimum) {
  FrictionEstimatorConfig c;
  c.use = true;
  FrictionEstimator f;
  f.Setup(c, 0.6, kHalfWeight);
  LeftStance(&f, 40, 0.0);
  LeftStance(&f, 100, 0.5);  // sliding sideways for 0.1 s
  EXPECT_EQ(f.slips(), 1);
  EXPECT_NEAR(f.mu(), c.decrease * 0.6, 3e-3);  // less the recovery since
  // the next stance slips again: lower, but never below mu_min
  for (int stance = 0; stance < 5; ++stance) {
    f.Update(kDt, {false, true}, {0.0, 0.0}, {0.0, kLoaded});  // left lifts off
    LeftStance(&f, 40, 0.0);
    LeftStance(&f, 50, 0.5);
  }
  EXPECT_EQ(f.slips(), 6);
  EXPECT_NEAR(f.mu(), c.mu_min, 3e-3);
}

TEST(FrictionEstimatorTest, TouchdownImpactsAndShortBlipsAreNoSlip) {
  FrictionEstimatorConfig c;
  c.use = true;
  FrictionEstimator f;
  f.Setup(c, 0.6, kHalfWeight);
  // fast during the first settle_time of the stance (the impact), then still
  LeftStance(&f, static_cast<int>(c.settle_time / kDt) - 1, 1.0);
  LeftStance(&f, 100, 0.0);
  // a blip shorter than slip_ticks
  LeftStance(&f, c.slip_ticks - 1, 1.0);
  LeftStance(&f, 100, 0.0);
  // a skid that stops before slip_distance (a foot landing on a ramp's foot): 0.5 m/s for
  // just under slip_distance, twice, with a stop between (each run counts on its own)
  const int skid = static_cast<int>(c.slip_distance / (0.5 * kDt)) - 1;
  ASSERT_GT(skid, c.slip_ticks);
  LeftStance(&f, skid, 0.5);
  LeftStance(&f, 10, 0.0);
  LeftStance(&f, skid, 0.5);
  LeftStance(&f, 100, 0.0);
  EXPECT_EQ(f.slips(), 0);
  EXPECT_NEAR(f.mu(), 0.6, 1e-12);
  // the same skid two ticks longer is a slip
  LeftStance(&f, skid + 2, 0.5);
  EXPECT_EQ(f.slips(), 1);
  EXPECT_LT(f.mu(), 0.6);
}

// a foot that slides while it carries less than slip_force_fraction m g / 2 (scraping along a
// board's edge, riding a tipping board while the other foot holds the robot) is no slip
TEST(FrictionEstimatorTest, AnUnloadedSlideIsNoSlip) {
  FrictionEstimatorConfig c;
  c.use = true;
  c.slip_force_fraction = 0.5;
  FrictionEstimator f;
  f.Setup(c, 0.6, kHalfWeight);
  const double light = 0.9 * c.slip_force_fraction * kHalfWeight;
  for (int i = 0; i < 140; ++i) {
    f.Update(kDt, {true, false}, {i < 40 ? 0.0 : 0.5, 0.0}, {light, 0.0});
  }
  EXPECT_EQ(f.slips(), 0);
  EXPECT_EQ(f.mu(), 0.6);
  // loaded for part of the slide: only a loaded run of slip_ticks and slip_distance counts
  f.Update(kDt, {false, true}, {0.0, 0.0}, {0.0, kLoaded});
  const int run = static_cast<int>(c.slip_distance / (0.5 * kDt)) + 2;
  for (int i = 0; i < 40 + 3 * run; ++i) {
    const bool loaded = i >= 40 + 2 * run;
    f.Update(kDt, {true, false}, {i < 40 ? 0.0 : 0.5, 0.0}, {loaded ? kLoaded : light, 0.0});
    if (i == 40 + 2 * run - 1) {
      EXPECT_EQ(f.slips(), 0);
    }
  }
  EXPECT_EQ(f.slips(), 1);
  EXPECT_LT(f.mu(), 0.6);
}

TEST(FrictionEstimatorTest, RecoversWithoutSlipsAndOffKeepsTheNominal) {
  FrictionEstimatorConfig c;
  c.use = true;
  FrictionEstimator f;
  f.Setup(c, 0.6, kHalfWeight);
  LeftStance(&f, 40, 0.0);
  LeftStance(&f, 60, 0.5);  // 3 cm
  const double low = f.mu();
  ASSERT_LT(low, 0.6);
  // one recovery time constant later: 1 - 1/e of the way back
  LeftStance(&f, static_cast<int>(c.recovery_time / kDt), 0.0);
  EXPECT_NEAR(f.mu(), 0.6 - (0.6 - low) * std::exp(-1.0), 2e-3);
  c.use = false;
  f.Setup(c, 0.6, kHalfWeight);
  LeftStance(&f, 40, 0.0);
  LeftStance(&f, 50, 0.5);
  EXPECT_EQ(f.mu(), 0.6);
}

TEST(FrictionEstimatorTest, StandingOnASlopeBoundsItFromBelow) {
  FrictionEstimatorConfig c;
  c.use = true;
  FrictionEstimator f;
  f.Setup(c, 0.6, kHalfWeight);
  const double slope = 0.3;
  for (int stance = 0; stance < 5; ++stance) {
    f.Update(kDt, {false, true}, {0.0, 0.0}, {0.0, kLoaded}, {slope, 0.0, slope});
    for (int i = 0; i < 90; ++i) {
      f.Update(kDt, {true, false}, {i < 40 ? 0.0 : 0.5, 0.0}, {kLoaded, 0.0},
               {slope, 0.0, slope});
    }
  }
  EXPECT_GT(f.slips(), 0);
  // at the bound (plus the recovery since the last slip), far above mu_min
  const double bound = std::sqrt(2.0) * c.slope_margin * slope;
  EXPECT_GE(f.mu(), bound - 1e-12);
  EXPECT_LT(f.mu(), bound + 0.005);
  EXPECT_GT(bound, c.mu_min + 0.05);
}

// three stances of the left foot, each slipping once, on a sole with the given tangents
void SlipThreeStancesOnAPitchedSole(FrictionEstimator* f, double along, double lateral) {
  const SoleSlope sole{along, lateral, std::hypot(along, lateral)};
  for (int stance = 0; stance < 3; ++stance) {
    f->Update(kDt, {false, true}, {0.0, 0.0}, {0.0, kLoaded}, {}, {SoleSlope{}, sole});
    for (int i = 0; i < 90; ++i) {
      f->Update(kDt, {true, false}, {i < 40 ? 0.0 : 0.5, 0.0}, {kLoaded, 0.0}, {},
                {sole, SoleSlope{}});
    }
  }
}

// A sole pitched on the edge of a loose board proves friction along it, none across it: after
// slips the estimate along the sole stays at the pitch's bound, the one across it drops (issue
// #14: one estimate for both let the pitch undo the slips, and a board on wet grass slid out
// sideways under the biped's sway)
TEST(FrictionEstimatorTest, APitchedSoleBoundsTheEstimateAlongItNotAcross) {
  FrictionEstimatorConfig c;
  c.use = true;
  c.anisotropic = true;
  c.sole_slopes = true;
  FrictionEstimator f;
  f.Setup(c, 0.6, kHalfWeight);
  const double along = 0.35, lateral = 0.05;
  SlipThreeStancesOnAPitchedSole(&f, along, lateral);
  EXPECT_EQ(f.slips(), 3);
  const double bound_along = std::sqrt(2.0) * c.slope_margin * along;
  EXPECT_GE(f.mu(), bound_along - 1e-12);
  EXPECT_LT(f.mu(), bound_along + 0.005);
  // across: three slips from 0.6 (0.8^3 = 0.51, less the recovery) to mu_min, not the bound
  EXPECT_NEAR(f.mu_lateral(), std::max(c.mu_min, 0.6 * std::pow(c.decrease, 3)), 0.005);
  EXPECT_LT(f.mu_lateral(), f.mu() - 0.15);
  // and a lateral slope bounds the estimate across the sole in the same way
  f.Update(kDt, {true, false}, {0.0, 0.0}, {kLoaded, 0.0}, {0.0, along, along});
  EXPECT_GE(f.mu_lateral(), bound_along - 1e-12);
  // not anisotropic: one floor from the full tilt for both
  c.anisotropic = false;
  f.Setup(c, 0.6, kHalfWeight);
  SlipThreeStancesOnAPitchedSole(&f, along, lateral);
  const double bound_tilt = std::sqrt(2.0) * c.slope_margin * std::hypot(along, lateral);
  EXPECT_GE(f.mu(), bound_tilt - 1e-12);
  EXPECT_EQ(f.mu_lateral(), f.mu());
  // without the soles' slopes (the default) only the level plane bounds it: the slips take it
  // down
  c.sole_slopes = false;
  f.Setup(c, 0.6, kHalfWeight);
  SlipThreeStancesOnAPitchedSole(&f, along, lateral);
  EXPECT_NEAR(f.mu(), std::max(c.mu_min, 0.6 * std::pow(c.decrease, 3)), 0.005);
  EXPECT_LT(f.mu(), bound_tilt - 0.1);
}

// the tangents of a stance sole's contact frame: a vertical support force needs tan(pitch) of
// its normal part along a pitched sole, tan(slope) across it on a side slope
TEST(FrictionEstimatorTest, SoleSlopesAreTheContactFrameTangents) {
  const double pitch = 0.3, side = 0.2;
  const Mat3 R_pitched = Eigen::AngleAxisd(pitch, Vec3::UnitY()).toRotationMatrix();
  SoleSlope s = SoleSlopes(R_pitched);
  EXPECT_NEAR(s.along, std::tan(pitch), 1e-12);
  EXPECT_NEAR(s.lateral, 0.0, 1e-12);
  const Mat3 R_side = Eigen::AngleAxisd(-side, Vec3::UnitX()).toRotationMatrix();
  s = SoleSlopes(R_side);
  EXPECT_NEAR(s.along, 0.0, 1e-12);
  EXPECT_NEAR(s.lateral, std::tan(side), 1e-12);
  // the tangential part of a vertical force over its normal part, in that frame
  const Mat3 R = (Eigen::AngleAxisd(0.7, Vec3::UnitZ()) * Eigen::AngleAxisd(pitch, Vec3::UnitY()) *
                  Eigen::AngleAxisd(-side, Vec3::UnitX()))
                     .toRotationMatrix();
  const Vec3 f_C = R.transpose() * Vec3::UnitZ();
  s = SoleSlopes(R);
  EXPECT_NEAR(s.along, std::abs(f_C.x()) / f_C.z(), 1e-12);
  EXPECT_NEAR(s.lateral, std::abs(f_C.y()) / f_C.z(), 1e-12);
  EXPECT_NEAR(s.tilt, std::hypot(s.along, s.lateral), 1e-12);
  // a frame on its side: none
  s = SoleSlopes(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitX()).toRotationMatrix());
  EXPECT_EQ(s.along, 0.0);
  EXPECT_EQ(s.lateral, 0.0);
}

// a sole rolling about its heel or its toe (a foot settling onto a slope, a heel lift) moves its
// centre but not the end it turns about: no slip; sliding moves both ends
TEST(FrictionEstimatorTest, SoleSlipSpeedTellsRollingFromSliding) {
  const double toe = 0.1, heel = 0.05;
  const Mat3 R_WF = Mat3::Identity();
  const Vec3 w_W(0.0, 2.0, 0.0);  // rad/s, pitching the toe down
  // about the heel: the foot point is heel ahead of it
  const Vec3 v_about_heel = w_W.cross(Vec3(heel, 0.0, 0.0));
  EXPECT_NEAR(SoleSlipSpeed(v_about_heel, w_W, R_WF, toe, heel), 0.0, 1e-12);
  const Vec3 v_about_toe = w_W.cross(Vec3(-toe, 0.0, 0.0));
  EXPECT_NEAR(SoleSlipSpeed(v_about_toe, w_W, R_WF, toe, heel), 0.0, 1e-12);
  // pure slide, rotated foot (yaw 90 deg): the horizontal speed
  const Mat3 R_yaw = Eigen::AngleAxisd(M_PI / 2, Vec3::UnitZ()).toRotationMatrix();
  EXPECT_NEAR(SoleSlipSpeed(Vec3(0.3, 0.4, 0.1), Vec3::Zero(), R_yaw, toe, heel), 0.5, 1e-12);
  // sliding while rolling: the slower end's speed
  const Vec3 v = v_about_heel + Vec3(0.0, 0.3, 0.0);
  EXPECT_NEAR(SoleSlipSpeed(v, w_W, R_WF, toe, heel), 0.3, 1e-12);
}

}  // namespace
}  // namespace hector::control

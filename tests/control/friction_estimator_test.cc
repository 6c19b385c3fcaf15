// The friction estimate (src/hector/control/friction_estimator.h): it holds mpc.mu while the
// stance feet stay put, drops at a slip (once per stance, down to mu_min), ignores swing feet
// and touchdown impacts, and recovers without slips.
#include "hector/control/friction_estimator.h"

#include <gtest/gtest.h>

#include <cmath>

namespace hector::control {
namespace {

constexpr double kDt = 0.001;

// `ticks` ticks with the left foot in stance moving at v_left, the right foot in the air
void LeftStance(FrictionEstimator* f, int ticks, const Vec3& v_left) {
  for (int i = 0; i < ticks; ++i) {
    f->Update(kDt, {true, false}, {v_left, Vec3(2.0, 0.0, 0.0)});
  }
}

TEST(FrictionEstimatorTest, HoldsTheNominalWhileFeetStayPut) {
  FrictionEstimator f;
  FrictionEstimatorConfig c;
  c.use = true;
  f.Setup(c, 0.6);
  // the swing foot moves fast, the stance foot creeps slowly: no slip
  LeftStance(&f, 1000, Vec3(0.05, 0.0, 0.0));
  EXPECT_EQ(f.mu(), 0.6);
  EXPECT_EQ(f.slips(), 0);
}

TEST(FrictionEstimatorTest, ASlipLowersItOncePerStanceDownToTheMinimum) {
  FrictionEstimatorConfig c;
  c.use = true;
  FrictionEstimator f;
  f.Setup(c, 0.6);
  LeftStance(&f, 40, Vec3::Zero());
  LeftStance(&f, 100, Vec3(0.0, 0.5, 0.0));  // sliding sideways for 0.1 s
  EXPECT_EQ(f.slips(), 1);
  EXPECT_NEAR(f.mu(), c.decrease * 0.6, 3e-3);  // less the recovery since
  // the next stance slips again: lower, but never below mu_min
  for (int stance = 0; stance < 5; ++stance) {
    f.Update(kDt, {false, true}, {Vec3::Zero(), Vec3::Zero()});  // left lifts off
    LeftStance(&f, 40, Vec3::Zero());
    LeftStance(&f, 50, Vec3(0.5, 0.0, 0.0));
  }
  EXPECT_EQ(f.slips(), 6);
  EXPECT_NEAR(f.mu(), c.mu_min, 3e-3);
}

TEST(FrictionEstimatorTest, TouchdownImpactsAndShortBlipsAreNoSlip) {
  FrictionEstimatorConfig c;
  c.use = true;
  FrictionEstimator f;
  f.Setup(c, 0.6);
  // fast during the first settle_time of the stance (the impact), then still
  LeftStance(&f, static_cast<int>(c.settle_time / kDt) - 1, Vec3(1.0, 0.0, 0.0));
  LeftStance(&f, 100, Vec3::Zero());
  // a blip shorter than slip_ticks
  LeftStance(&f, c.slip_ticks - 1, Vec3(1.0, 0.0, 0.0));
  LeftStance(&f, 100, Vec3::Zero());
  EXPECT_EQ(f.slips(), 0);
  EXPECT_NEAR(f.mu(), 0.6, 1e-12);
}

TEST(FrictionEstimatorTest, RecoversWithoutSlipsAndOffKeepsTheNominal) {
  FrictionEstimatorConfig c;
  c.use = true;
  FrictionEstimator f;
  f.Setup(c, 0.6);
  LeftStance(&f, 40, Vec3::Zero());
  LeftStance(&f, 20, Vec3(0.5, 0.0, 0.0));
  const double low = f.mu();
  ASSERT_LT(low, 0.6);
  // one recovery time constant later: 1 - 1/e of the way back
  LeftStance(&f, static_cast<int>(c.recovery_time / kDt), Vec3::Zero());
  EXPECT_NEAR(f.mu(), 0.6 - (0.6 - low) * std::exp(-1.0), 2e-3);
  c.use = false;
  f.Setup(c, 0.6);
  LeftStance(&f, 40, Vec3::Zero());
  LeftStance(&f, 50, Vec3(0.5, 0.0, 0.0));
  EXPECT_EQ(f.mu(), 0.6);
}

TEST(FrictionEstimatorTest, StandingOnASlopeBoundsItFromBelow) {
  FrictionEstimatorConfig c;
  c.use = true;
  FrictionEstimator f;
  f.Setup(c, 0.6);
  const double slope = 0.3;
  for (int stance = 0; stance < 5; ++stance) {
    f.Update(kDt, {false, true}, {Vec3::Zero(), Vec3::Zero()}, slope);
    for (int i = 0; i < 90; ++i) {
      f.Update(kDt, {true, false}, {i < 40 ? Vec3::Zero() : Vec3(0.5, 0.0, 0.0), Vec3::Zero()},
               slope);
    }
  }
  EXPECT_GT(f.slips(), 0);
  // at the bound (plus the recovery since the last slip), far above mu_min
  const double bound = std::sqrt(2.0) * c.slope_margin * slope;
  EXPECT_GE(f.mu(), bound - 1e-12);
  EXPECT_LT(f.mu(), bound + 0.005);
  EXPECT_GT(bound, c.mu_min + 0.05);
}

}  // namespace
}  // namespace hector::control

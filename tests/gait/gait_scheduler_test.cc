#include "hector/gait/gait_scheduler.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <yaml-cpp/yaml.h>

#include "common/alloc_counter.h"
#include "hector/common/error.h"
#include "common/config_test_util.h"
#include "hector/io/config_io.h"
#include "hector/io/yaml_util.h"

namespace hector::gait {
namespace {

constexpr double kDt = 1e-3;

using hector::test::ExpectEveryKeyPresent;

TEST(GaitLibraryTest, NamesRoundTrip) {
  for (GaitId id : {GaitId::kStanding, GaitId::kWalk, GaitId::kStepInPlace}) {
    ASSERT_TRUE(GaitIdFromName(GaitName(id)).has_value());
    EXPECT_EQ(*GaitIdFromName(GaitName(id)), id);
  }
  EXPECT_FALSE(GaitIdFromName("gallop").has_value());
}

TEST(GaitLibraryTest, DefaultsAreValidAndMatchTheYaml) {
  GaitLibrary defaults;
  EXPECT_NO_THROW(defaults.Validate());
  EXPECT_DOUBLE_EQ(defaults.walk.period, 0.4);
  EXPECT_DOUBLE_EQ(defaults.walk.duty, 0.5);
  GaitLibrary loaded;
  loaded.walk.period = 0.55;  // must be overwritten by the file
  io::ReadOptions options;
  options.check_required = true;
  io::LoadYamlFile(std::string(HECTOR_SOURCE_DIR) + "/config/gaits.yaml", &loaded, options);
  EXPECT_EQ(io::WriteYaml(loaded), io::WriteYaml(defaults));
  ExpectEveryKeyPresent(defaults, std::string(HECTOR_SOURCE_DIR) + "/config/gaits.yaml");
}

TEST(GaitLibraryTest, RejectsPeriodsOutsideTheRange) {
  GaitLibrary lib;
  lib.walk.period = 0.8;
  EXPECT_THROW(lib.Validate(), ConfigError);
  lib.walk.period = 0.7;
  EXPECT_NO_THROW(lib.Validate());
  lib.step_in_place.period = 0.25;
  EXPECT_THROW(lib.Validate(), ConfigError);
  GaitLibrary standing_walk;
  standing_walk.walk.standing = true;
  EXPECT_THROW(standing_walk.Validate(), ConfigError);
  GaitLibrary no_stance;  // both legs in phase: no leg down at the first liftoff
  no_stance.walk.phase_offset = Vec2(0.0, 0.0);
  EXPECT_THROW(no_stance.Validate(), ConfigError);
}

TEST(GaitSchedulerTest, StartsStandingWithBothFeetDown) {
  GaitScheduler s(GaitLibrary{}, 0.0);
  EXPECT_EQ(s.current_gait(), GaitId::kStanding);
  for (double t = 0.0; t < 1.0; t += 0.013) {
    EXPECT_TRUE(s.InContact(kLeft, t));
    EXPECT_TRUE(s.InContact(kRight, t));
  }
  const LegPhase p = s.PhaseOf(kLeft, 0.5);
  EXPECT_TRUE(p.contact);
  EXPECT_TRUE(std::isinf(p.time_to_liftoff));
  EXPECT_NEAR(p.stance_duration, 0.2, 1e-12);  // of the walk it would use
  EXPECT_NEAR(p.swing_duration, 0.2, 1e-12);
}

TEST(GaitSchedulerTest, WalkStartsWithTheChosenFirstSwingLeg) {
  for (int first : {kLeft, kRight}) {
    GaitLibrary lib;
    lib.start_delay = 0.1;
    GaitScheduler s(lib, 0.0);
    const double t_req = 0.337;
    s.RequestGait(GaitId::kWalk, t_req, first);
    ASSERT_TRUE(s.switch_pending());
    EXPECT_NEAR(s.switch_time(), t_req + 0.1, 1e-12);
    // the MPC sees the liftoff coming: both down before, only the first leg up after
    EXPECT_TRUE(s.InContact(first, t_req + 0.099));
    EXPECT_TRUE(s.InContact(1 - first, t_req + 0.099));
    EXPECT_FALSE(s.InContact(first, t_req + 0.1 + 1e-6));
    EXPECT_TRUE(s.InContact(1 - first, t_req + 0.1 + 1e-6));
    const LegPhase before = s.PhaseOf(first, t_req);
    EXPECT_NEAR(before.time_to_liftoff, 0.1, 1e-6);
    // commit and walk: the first leg swings 0.2 s, then the other
    s.Update(t_req + 0.1);
    EXPECT_EQ(s.current_gait(), GaitId::kWalk);
    const double t0 = t_req + 0.1;
    const LegPhase mid = s.PhaseOf(first, t0 + 0.1);
    EXPECT_FALSE(mid.contact);
    EXPECT_NEAR(mid.swing_phase, 0.5, 1e-6);
    EXPECT_NEAR(mid.time_to_touchdown, 0.1, 1e-6);
    EXPECT_TRUE(s.InContact(first, t0 + 0.2 + 1e-6));
    EXPECT_FALSE(s.InContact(1 - first, t0 + 0.2 + 1e-6));
    const LegPhase st = s.PhaseOf(first, t0 + 0.3);
    EXPECT_TRUE(st.contact);
    EXPECT_NEAR(st.stance_phase, 0.5, 1e-6);
    EXPECT_NEAR(st.time_to_liftoff, 0.1, 1e-6);
  }
}

TEST(GaitSchedulerTest, PhasesStayInRangeAndAtLeastOneFootIsDown) {
  GaitScheduler s(GaitLibrary{}, 0.0);
  s.RequestGait("walk", 0.05);
  double last_swing = 0.0;
  for (int i = 0; i < 3000; ++i) {
    const double t = i * kDt;
    s.Update(t);
    EXPECT_TRUE(s.InContact(kLeft, t) || s.InContact(kRight, t)) << t;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const LegPhase p = s.PhaseOf(leg, t);
      EXPECT_GE(p.swing_phase, 0.0);
      EXPECT_LE(p.swing_phase, 1.0);
      EXPECT_GE(p.stance_phase, 0.0);
      EXPECT_LE(p.stance_phase, 1.0);
      EXPECT_EQ(p.contact, s.InContact(leg, t));
      if (!p.contact) {
        EXPECT_NEAR(p.time_to_touchdown, (1.0 - p.swing_phase) * 0.2, 1e-6);
      }
    }
    // the left swing phase grows monotonically inside a swing
    const LegPhase l = s.PhaseOf(kLeft, t);
    if (!l.contact && l.swing_phase > 0.01) {
      EXPECT_GE(l.swing_phase, last_swing);
    }
    last_swing = l.contact ? 0.0 : l.swing_phase;
  }
}

TEST(GaitSchedulerTest, StopsOnlyWithBothFeetDown) {
  GaitScheduler s(GaitLibrary{}, 0.0);
  s.RequestGait(GaitId::kWalk, 0.0);
  s.Update(0.0);
  // left swings in [0, 0.2), right in [0.2, 0.4) ...
  const double t_req = 0.27;  // right leg mid-swing, touches down at 0.4
  s.RequestGait("standing", t_req);
  ASSERT_TRUE(s.switch_pending());
  EXPECT_NEAR(s.switch_time(), 0.4, 1e-6);
  EXPECT_FALSE(s.InContact(kRight, 0.39));
  for (double t = 0.4 + 1e-6; t < 1.5; t += 0.01) {
    EXPECT_TRUE(s.InContact(kLeft, t));
    EXPECT_TRUE(s.InContact(kRight, t));
  }
  // the stance leg does not lift off any more
  EXPECT_TRUE(std::isinf(s.PhaseOf(kLeft, 0.3).time_to_liftoff));
  s.Update(0.41);
  EXPECT_EQ(s.current_gait(), GaitId::kStanding);
  EXPECT_FALSE(s.switch_pending());
}

TEST(GaitSchedulerTest, StopWithDoubleSupportIsImmediate) {
  GaitLibrary lib;
  lib.walk.duty = 0.6;  // double support phases
  GaitScheduler s(lib, 0.0);
  s.RequestGait(GaitId::kWalk, 0.0);
  s.Update(0.0);
  // with duty 0.6, offsets (0, 0.5): both down while the right phase is in [0.5, 0.6)
  double t_both = -1.0;
  for (double t = 0.3; t < 0.8; t += 1e-3) {
    if (s.InContact(kLeft, t) && s.InContact(kRight, t)) {
      t_both = t + 5e-3;
      break;
    }
  }
  ASSERT_GT(t_both, 0.0);
  ASSERT_TRUE(s.InContact(kLeft, t_both) && s.InContact(kRight, t_both));
  s.RequestGait(GaitId::kStanding, t_both);
  EXPECT_NEAR(s.switch_time(), t_both, 1e-12);
}

TEST(GaitSchedulerTest, ChangingThePeriodKeepsThePhaseConsistent) {
  GaitLibrary lib;
  lib.step_in_place.period = 0.6;
  lib.step_in_place.duty = 0.5;
  GaitScheduler s(lib, 0.0);
  s.RequestGait(GaitId::kWalk, 0.0);
  s.Update(0.0);
  s.RequestGait(GaitId::kStepInPlace, 0.05);  // left mid-swing, touches down at 0.2
  EXPECT_NEAR(s.switch_time(), 0.2, 1e-6);
  // left: stance 0.3 s from 0.2 in the new gait; right lifts off at 0.2 and swings 0.3 s
  EXPECT_TRUE(s.InContact(kLeft, 0.2 + 1e-6));
  EXPECT_TRUE(s.InContact(kLeft, 0.49));
  EXPECT_FALSE(s.InContact(kLeft, 0.51));
  EXPECT_FALSE(s.InContact(kRight, 0.2 + 1e-6));
  EXPECT_FALSE(s.InContact(kRight, 0.49));
  EXPECT_TRUE(s.InContact(kRight, 0.51));
  s.Update(0.3);
  EXPECT_TRUE(s.stepping_in_place());
  const LegPhase p = s.PhaseOf(kRight, 0.35);
  EXPECT_NEAR(p.swing_duration, 0.3, 1e-12);
  EXPECT_NEAR(p.swing_phase, 0.5, 1e-6);
}

TEST(GaitSchedulerTest, RepeatedRequestsDoNotPostponeTheStart) {
  GaitLibrary lib;
  lib.start_delay = 0.2;
  GaitScheduler s(lib, 0.0);
  s.RequestGait(GaitId::kWalk, 0.0);
  for (double t = 0.0; t < 0.3; t += kDt) {
    s.RequestGait(GaitId::kWalk, t);
    s.Update(t);
  }
  EXPECT_EQ(s.current_gait(), GaitId::kWalk);
  EXPECT_FALSE(s.InContact(kLeft, 0.25));
}

TEST(GaitSchedulerTest, FillsTheHorizonAcrossASwitch) {
  GaitLibrary lib;
  lib.start_delay = 0.1;
  GaitScheduler s(lib, 0.0);
  s.RequestGait(GaitId::kWalk, 0.0);
  HorizonSchedule h;
  s.FillHorizon(0.0, 0.04, 15, &h);
  EXPECT_EQ(h.horizon, 15);
  // steps 0..2 standing (t < 0.1), step 3 starts at 0.12: left swing until 0.3
  for (int k = 0; k < 3; ++k) EXPECT_EQ(h.StanceCount(k), 2) << k;
  for (int k = 3; k < 7; ++k) {
    EXPECT_EQ(h.sigma[kLeft][k], 0) << k;
    EXPECT_EQ(h.sigma[kRight][k], 1) << k;
  }
  for (int k = 8; k < 12; ++k) {
    EXPECT_EQ(h.sigma[kLeft][k], 1) << k;
    EXPECT_EQ(h.sigma[kRight][k], 0) << k;
  }
}

TEST(GaitSchedulerTest, UnknownNameChangesNothing) {
  GaitScheduler s(GaitLibrary{}, 0.0);
  EXPECT_FALSE(s.RequestGait("trot", 0.0));
  EXPECT_FALSE(s.switch_pending());
}

TEST(GaitSchedulerTest, TickFunctionsDoNotAllocate) {
  GaitScheduler s(GaitLibrary{}, 0.0);
  HorizonSchedule h;
  double sum = 0.0;
  test::AllocCounter counter;
  for (int i = 0; i < 2000; ++i) {
    const double t = i * kDt;
    if (i == 10) s.RequestGait("walk", t);
    if (i == 1500) s.RequestGait("standing", t);
    s.Update(t);
    s.FillHorizon(t, 0.04, 25, &h);
    for (int leg = 0; leg < kNumLegs; ++leg) sum += s.PhaseOf(leg, t).swing_phase;
  }
  EXPECT_EQ(counter.count(), 0);
  EXPECT_GT(sum, 0.0);
}

}  // namespace
}  // namespace hector::gait

#include "hector/gait/load_schedule.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "hector/common/error.h"

namespace hector::gait {
namespace {

LoadEntry Entry(double pick, double drop, double mass) {
  LoadEntry e;
  e.pick_time = pick;
  e.drop_time = drop;
  e.mass = mass;
  return e;
}

// a pick and a drop inside one 0.4 s horizon: sigma_o and m_o switch at the steps whose start
// is at or after the event
TEST(LoadScheduleTest, PickAndDropInsideTheHorizon) {
  LoadSchedule l;
  l.Add(Entry(0.1, 0.3, 2.0));
  HorizonSchedule h;
  h.SetStanding(10);
  l.FillHorizon(0.0, 0.04, 10, &h);
  for (int k = 0; k < 10; ++k) {
    const bool held = k >= 3 && k < 8;  // starts 0.12 .. 0.28 s
    EXPECT_EQ(h.sigma_o[k], held ? 1 : 0) << k;
    EXPECT_EQ(h.m_o[k], held ? 2.0 : 0.0) << k;
  }
  EXPECT_FALSE(l.Held(0.05));
  EXPECT_TRUE(l.Held(0.2));
  EXPECT_FALSE(l.Held(0.3));
  EXPECT_EQ(l.MassAt(0.3), 0.0);
}

// every entry counts, in time order, and a mass profile is sampled per step
TEST(LoadScheduleTest, SeveralEntriesAndAMassProfile) {
  LoadSchedule l;
  l.Add(Entry(0.0, 0.2, 8.0));
  LoadEntry can = Entry(0.2, 10.0, 0.5);
  can.num_breakpoints = 2;
  can.mass_profile[0] = Vec2(0.2, 0.5);
  can.mass_profile[1] = Vec2(0.6, 4.5);  // filled at 10 kg/s
  l.Add(can);
  HorizonSchedule h;
  h.SetStanding(20);
  l.FillHorizon(0.0, 0.04, 20, &h);
  for (int k = 0; k < 20; ++k) {
    const double t = 0.04 * k;
    EXPECT_EQ(h.sigma_o[k], 1) << k;
    const double expected = t < 0.2 - 1e-6 ? 8.0 : std::min(0.5 + 10.0 * (t - 0.2), 4.5);
    EXPECT_NEAR(h.m_o[k], expected, 1e-6) << k;
  }
  EXPECT_EQ(l.EntryAt(0.1), 0);
  EXPECT_EQ(l.EntryAt(0.3), 1);
  EXPECT_EQ(l.EntryAt(11.0), -1);
  // flat outside the breakpoints
  EXPECT_DOUBLE_EQ(l.MassAt(5.0), 4.5);
}

TEST(LoadScheduleTest, RejectsReversedAndOverlappingEntries) {
  LoadSchedule l;
  EXPECT_THROW(l.Add(Entry(2.0, 1.0, 1.0)), ConfigError);
  l.Add(Entry(1.0, 3.0, 1.0));
  EXPECT_THROW(l.Add(Entry(2.5, 4.0, 1.0)), ConfigError);
  LoadEntry unsorted = Entry(3.0, 5.0, 1.0);
  unsorted.num_breakpoints = 2;
  unsorted.mass_profile[0] = Vec2(4.0, 1.0);
  unsorted.mass_profile[1] = Vec2(3.5, 2.0);
  EXPECT_THROW(l.Add(unsorted), ConfigError);
  EXPECT_EQ(l.size(), 1);
}

}  // namespace
}  // namespace hector::gait

// The scenario's payloads[] (scenario/payloads.h): reversed or overlapping times and unsorted
// or non-positive mass profiles are errors naming the key; every entry becomes a plant body.
#include "hector/scenario/payloads.h"

#include <gtest/gtest.h>

#include <string>

#include "hector/common/error.h"

namespace hector::scenario {
namespace {

PayloadConfig Entry(double t_pick, double t_drop, double mass = 2.0) {
  PayloadConfig p;
  p.t_pick = t_pick;
  p.t_drop = t_drop;
  p.mass = mass;
  return p;
}

// the ConfigError's message for `payloads`, or "" when they are accepted
std::string ErrorOf(const std::vector<PayloadConfig>& payloads) {
  try {
    ValidatePayloads(payloads, "s.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(PayloadsTest, AcceptsEntriesInTimeOrder) {
  EXPECT_EQ(ErrorOf({}), "");
  EXPECT_EQ(ErrorOf({Entry(1, 3), Entry(3, 5), Entry(6, 1e6)}), "");
}

TEST(PayloadsTest, ReversedTimesAreAnError) {
  const std::string e = ErrorOf({Entry(2, 1)});
  EXPECT_NE(e.find("s.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("payloads[0].t_drop"), std::string::npos) << e;
  EXPECT_NE(ErrorOf({Entry(2, 2)}).find("t_drop"), std::string::npos);
}

TEST(PayloadsTest, OverlapsAndDisorderAreErrors) {
  EXPECT_NE(ErrorOf({Entry(1, 4), Entry(3, 5)}).find("payloads[1].t_pick"), std::string::npos);
  EXPECT_NE(ErrorOf({Entry(5, 6), Entry(1, 2)}).find("payloads[1].t_pick"), std::string::npos);
}

TEST(PayloadsTest, MassProfilesMustBeSortedAndPositive) {
  PayloadConfig p = Entry(0, 10);
  p.mass_profile = {Vec2(1, 0.5), Vec2(0.5, 4.0)};
  EXPECT_NE(ErrorOf({p}).find("payloads[0].mass_profile[1]"), std::string::npos);
  p.mass_profile = {Vec2(1, 0.5), Vec2(2, 0.0)};
  EXPECT_NE(ErrorOf({p}).find("positive"), std::string::npos);
}

TEST(PayloadsTest, EveryEntryBecomesABody) {
  PayloadConfig a = Entry(1, 2, 3.0);
  PayloadConfig b = Entry(3, 4, 1.0);
  b.shape = sim::PayloadShape::kBall;
  b.position = Vec3(0.5, 0.0, 0.8);
  b.mass_profile = {Vec2(3, 0.5), Vec2(4, 4.0)};
  const std::vector<sim::PayloadSpec> specs = PayloadSpecs({a, b});
  ASSERT_EQ(specs.size(), 2u);
  EXPECT_EQ(specs[0].mass, 3.0);
  EXPECT_FALSE(specs[0].p0_W.has_value());
  EXPECT_EQ(specs[1].shape, sim::PayloadShape::kBall);
  ASSERT_TRUE(specs[1].p0_W.has_value());
  EXPECT_EQ(specs[1].p0_W->z(), 0.8);
  EXPECT_EQ(specs[1].mass, 0.5);  // the profile's start
  ASSERT_EQ(specs[1].mass_profile.size(), 2u);
  EXPECT_EQ(specs[1].mass_profile[1].second, 4.0);
}

}  // namespace
}  // namespace hector::scenario

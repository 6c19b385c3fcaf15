#include "hector/scenario/command_script.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "hector/common/error.h"

namespace hector::scenario {
namespace {

CommandEntry Entry(double t, double vx, double vy = 0.0, double yaw_rate = 0.0,
                   double ramp_s = 0.0) {
  CommandEntry e;
  e.t = t;
  e.vx = vx;
  e.vy = vy;
  e.yaw_rate = yaw_rate;
  e.ramp_s = ramp_s;
  return e;
}

// an entry that names a gait (by its config name, as a scenario file does)
CommandEntry WithGait(CommandEntry e, const std::string& gait) {
  e.gait = EnumFromName<gait::GaitId>(gait);
  return e;
}

// gait name of the command, "" when no entry up to now names one
std::string GaitOf(const Command& c) {
  return c.gait ? std::string(EnumToName(*c.gait)) : std::string();
}

TEST(CommandScriptTest, EmptyScriptAndTimesBeforeTheFirstEntryGiveTheZeroCommand) {
  const std::vector<CommandEntry> none;
  Command c = CommandAt(none, 3.0);
  EXPECT_EQ(c.vx, 0.0);
  EXPECT_EQ(c.vy, 0.0);
  EXPECT_EQ(c.yaw_rate, 0.0);
  EXPECT_EQ(c.height, 0.0);  // nominal height
  EXPECT_FALSE(c.gait.has_value());

  const std::vector<CommandEntry> later = {WithGait(Entry(2.0, 0.5, 0.1, 0.3), "walk")};
  c = CommandAt(later, 1.999);
  EXPECT_EQ(c.vx, 0.0);
  EXPECT_EQ(c.yaw_rate, 0.0);
  EXPECT_FALSE(c.gait.has_value());
}

TEST(CommandScriptTest, StepsAreHeldUntilTheNextEntry) {
  const std::vector<CommandEntry> script = {Entry(0.0, 0.0), Entry(1.0, 0.6, -0.1, 0.0),
                                            Entry(4.0, 0.0, 0.0, 2.0)};
  // an entry takes effect at its own t, and holds until the next one
  for (double t : {1.0, 1.5, 3.999}) {
    const Command c = CommandAt(script, t);
    EXPECT_DOUBLE_EQ(c.vx, 0.6) << t;
    EXPECT_DOUBLE_EQ(c.vy, -0.1) << t;
    EXPECT_DOUBLE_EQ(c.yaw_rate, 0.0) << t;
  }
  EXPECT_DOUBLE_EQ(CommandAt(script, 0.999).vx, 0.0);
  // the last entry holds forever
  const Command end = CommandAt(script, 1e5);
  EXPECT_DOUBLE_EQ(end.vx, 0.0);
  EXPECT_DOUBLE_EQ(end.yaw_rate, 2.0);
}

TEST(CommandScriptTest, RampBlendsLinearlyFromThePreviousEntry) {
  const std::vector<CommandEntry> script = {Entry(0.0, 0.2, 0.1, -0.5),
                                            Entry(2.0, 1.0, -0.3, 1.5, /*ramp_s=*/2.0)};
  // halfway through the ramp: the mean of the two entries
  Command c = CommandAt(script, 3.0);
  EXPECT_NEAR(c.vx, 0.6, 1e-12);
  EXPECT_NEAR(c.vy, -0.1, 1e-12);
  EXPECT_NEAR(c.yaw_rate, 0.5, 1e-12);
  // linear: equal steps in time give equal steps in value, and the ramp is monotone
  const double a = CommandAt(script, 2.5).vx, b = CommandAt(script, 3.0).vx,
               d = CommandAt(script, 3.5).vx;
  EXPECT_NEAR(b - a, d - b, 1e-12);
  EXPECT_GT(a, 0.2);
  EXPECT_LT(d, 1.0);
  // continuous at both ends
  EXPECT_NEAR(CommandAt(script, 2.0).vx, 0.2, 1e-12);
  EXPECT_NEAR(CommandAt(script, 4.0 - 1e-9).vx, 1.0, 1e-8);
  c = CommandAt(script, 4.0);
  EXPECT_DOUBLE_EQ(c.vx, 1.0);
  EXPECT_DOUBLE_EQ(c.yaw_rate, 1.5);
}

TEST(CommandScriptTest, FirstEntryRampsFromTheZeroCommand) {
  const std::vector<CommandEntry> script = {Entry(1.0, 0.8, 0.0, 0.0, /*ramp_s=*/4.0)};
  EXPECT_NEAR(CommandAt(script, 2.0).vx, 0.2, 1e-12);
  EXPECT_NEAR(CommandAt(script, 5.0).vx, 0.8, 1e-12);
}

TEST(CommandScriptTest, HeightBlendsOnlyBetweenTwoGivenHeights) {
  std::vector<CommandEntry> script = {Entry(0.0, 0.0), Entry(1.0, 0.0, 0.0, 0.0, 1.0),
                                      Entry(3.0, 0.0, 0.0, 0.0, 1.0)};
  script[1].height = 0.45;
  script[2].height = 0.55;
  // from the nominal height (0) to 0.45 m: no blend from "0 m", the new height at once
  EXPECT_DOUBLE_EQ(CommandAt(script, 1.5).height, 0.45);
  // between two given heights: linear
  EXPECT_NEAR(CommandAt(script, 3.5).height, 0.50, 1e-12);
  EXPECT_DOUBLE_EQ(CommandAt(script, 4.0).height, 0.55);
}

TEST(CommandScriptTest, GaitSwitchesPersistUntilTheNextNamedGait) {
  const std::vector<CommandEntry> script = {
      WithGait(Entry(0.0, 0.0), "standing"), WithGait(Entry(1.0, 0.0), "step_in_place"),
      Entry(2.0, 0.5),  // no gait: keeps stepping
      WithGait(Entry(5.0, 0.0), "walk"), Entry(6.0, 0.3)};
  EXPECT_EQ(GaitOf(CommandAt(script, 0.5)), "standing");
  EXPECT_EQ(GaitOf(CommandAt(script, 1.0)), "step_in_place");
  const Command walking = CommandAt(script, 3.0);
  EXPECT_EQ(GaitOf(walking), "step_in_place");
  EXPECT_DOUBLE_EQ(walking.vx, 0.5);
  EXPECT_EQ(GaitOf(CommandAt(script, 5.5)), "walk");
  EXPECT_EQ(GaitOf(CommandAt(script, 100.0)), "walk");
}

TEST(CommandScriptTest, EntriesAtTheSameTimeTakeTheLastOne) {
  const std::vector<CommandEntry> script = {Entry(1.0, 0.1), Entry(1.0, 0.7)};
  EXPECT_NO_THROW(ValidateCommandScript(script, "same.yaml"));
  EXPECT_DOUBLE_EQ(CommandAt(script, 1.0).vx, 0.7);
}

TEST(CommandScriptTest, SortedScriptsValidate) {
  EXPECT_NO_THROW(ValidateCommandScript({}, "empty.yaml"));
  EXPECT_NO_THROW(ValidateCommandScript({Entry(0.0, 0.0), Entry(1.0, 0.5), Entry(9.0, 0.0)},
                                        "sorted.yaml"));
}

TEST(CommandScriptTest, UnsortedScriptIsAConfigErrorNamingFileAndEntry) {
  const std::vector<CommandEntry> script = {Entry(0.0, 0.0), Entry(3.0, 0.5), Entry(2.0, 0.1)};
  try {
    ValidateCommandScript(script, "scenarios/walk.yaml");
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), "scenarios/walk.yaml");
    EXPECT_EQ(e.key(), "control.commands[2].t");
    const std::string what = e.what();
    EXPECT_NE(what.find("scenarios/walk.yaml"), std::string::npos) << what;
    EXPECT_NE(what.find("sorted"), std::string::npos) << what;
  }
}

// an entry moving one hand (kLeft / kRight) to p over ramp_s
CommandEntry HandEntry(double t, int arm, const Vec3& p, double ramp_s) {
  CommandEntry e = Entry(t, 0.0, 0.0, 0.0, ramp_s);
  (arm == kLeft ? e.hands.left : e.hands.right) = p;
  return e;
}

TEST(CommandScriptTest, HandTargetsHoldTheNominalPoseUntilAnEntryNamesTheHand) {
  const Vec3 nominal(0.1, 0.2, -0.1);
  const std::vector<CommandEntry> script = {Entry(0.0, 0.0),
                                            HandEntry(1.0, kLeft, Vec3(0.3, 0.2, 0.0), 0.0)};
  const HandTarget before = HandTargetAt(script, kLeft, nominal, 0.5);
  EXPECT_FALSE(before.scripted);
  EXPECT_EQ(before.p_BE, nominal);
  const HandTarget after = HandTargetAt(script, kLeft, nominal, 1.0);
  EXPECT_TRUE(after.scripted);
  EXPECT_EQ(after.p_BE, Vec3(0.3, 0.2, 0.0));
  EXPECT_EQ(after.v_BE, Vec3::Zero());
  // the other hand is never named: nominal throughout
  const HandTarget right = HandTargetAt(script, kRight, nominal, 5.0);
  EXPECT_FALSE(right.scripted);
  EXPECT_EQ(right.p_BE, nominal);
}

TEST(CommandScriptTest, HandRampIsSmoothAndItsVelocityIsTheDerivative) {
  const Vec3 nominal(0.0, 0.15, -0.2);
  const Vec3 goal(0.3, 0.1, 0.05);
  const std::vector<CommandEntry> script = {HandEntry(1.0, kRight, goal, 0.8)};
  // ends: at rest at both, halfway at the middle (the quintic is symmetric)
  EXPECT_LT((HandTargetAt(script, kRight, nominal, 1.0).p_BE - nominal).norm(), 1e-12);
  EXPECT_LT(HandTargetAt(script, kRight, nominal, 1.0).v_BE.norm(), 1e-12);
  EXPECT_LT((HandTargetAt(script, kRight, nominal, 1.4).p_BE - 0.5 * (nominal + goal)).norm(),
            1e-12);
  EXPECT_LT((HandTargetAt(script, kRight, nominal, 1.8).p_BE - goal).norm(), 1e-12);
  EXPECT_LT(HandTargetAt(script, kRight, nominal, 1.8).v_BE.norm(), 1e-12);
  // v_BE against central differences of p_BE, and no jumps tick to tick
  const double h = 1e-6;
  double max_step = 0.0;
  Vec3 prev = HandTargetAt(script, kRight, nominal, 0.9).p_BE;
  for (double t = 0.9; t < 2.0; t += 0.001) {
    const HandTarget c = HandTargetAt(script, kRight, nominal, t);
    const Vec3 fd = (HandTargetAt(script, kRight, nominal, t + h).p_BE -
                     HandTargetAt(script, kRight, nominal, t - h).p_BE) / (2.0 * h);
    EXPECT_LT((c.v_BE - fd).norm(), 1e-5) << "t " << t;
    max_step = std::max(max_step, (c.p_BE - prev).norm());
    prev = c.p_BE;
  }
  // peak speed of the quintic: 1.875 |goal - nominal| / ramp per second
  EXPECT_LT(max_step, 1.875 * (goal - nominal).norm() / 0.8 * 0.001 + 1e-9);
}

TEST(CommandScriptTest, ANewHandEntryStartsWhereTheTargetIsAndOthersKeepIt) {
  const Vec3 nominal = Vec3::Zero();
  const Vec3 a(0.2, 0.0, 0.0), b(0.2, 0.2, 0.0);
  // a ramp to a from t = 1 over 1 s, interrupted at 1.5 s by a ramp to b; a velocity entry
  // without hands in between leaves the target alone
  std::vector<CommandEntry> script = {HandEntry(1.0, kLeft, a, 1.0), Entry(1.2, 0.3),
                                      HandEntry(1.5, kLeft, b, 1.0)};
  const Vec3 at_switch = HandTargetAt(script, kLeft, nominal, 1.5 - 1e-9).p_BE;
  EXPECT_LT((HandTargetAt(script, kLeft, nominal, 1.5).p_BE - at_switch).norm(), 1e-6);
  EXPECT_LT((at_switch - 0.5 * a).norm(), 1e-6);
  EXPECT_LT((HandTargetAt(script, kLeft, nominal, 3.0).p_BE - b).norm(), 1e-12);
  EXPECT_EQ(CommandAt(script, 3.0).vx, 0.0);
  EXPECT_EQ(CommandAt(script, 1.3).vx, 0.3);
}

TEST(CommandScriptTest, TheHandsOwnRampReplacesTheEntrysRamp) {
  // the yaw rate ramps over 0.5 s, the hand over 1.0 s
  CommandEntry e = HandEntry(1.0, kLeft, Vec3(0.2, 0.0, 0.0), 0.5);
  e.yaw_rate = 1.0;
  e.hands.ramp_s = 1.0;
  const std::vector<CommandEntry> script = {Entry(0.0, 0.0), e};
  EXPECT_DOUBLE_EQ(CommandAt(script, 1.5).yaw_rate, 1.0);
  EXPECT_NEAR(HandTargetAt(script, kLeft, Vec3::Zero(), 1.5).p_BE.x(), 0.1, 1e-12);
  EXPECT_NEAR(HandTargetAt(script, kLeft, Vec3::Zero(), 2.0).p_BE.x(), 0.2, 1e-12);
}

TEST(CommandScriptTest, QuinticBlendHasZeroSlopeAtBothEnds) {
  double s = 0.0, ds = 0.0;
  QuinticBlend(0.0, &s, &ds);
  EXPECT_EQ(s, 0.0);
  EXPECT_EQ(ds, 0.0);
  QuinticBlend(1.0, &s, &ds);
  EXPECT_DOUBLE_EQ(s, 1.0);
  EXPECT_NEAR(ds, 0.0, 1e-12);
  QuinticBlend(0.5, &s, &ds);
  EXPECT_DOUBLE_EQ(s, 0.5);
  EXPECT_DOUBLE_EQ(ds, 1.875);
  QuinticBlend(2.0, &s, &ds);  // clamped
  EXPECT_DOUBLE_EQ(s, 1.0);
}

}  // namespace
}  // namespace hector::scenario

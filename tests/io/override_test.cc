#include "hector/io/override.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "io/test_configs.h"

namespace hector::io {
namespace {

using ::testing::HasSubstr;
using test::Gait;
using test::Plain;
using test::Root;

ConfigError OverrideError(const std::string& assignment) {
  Plain plain;
  try {
    ApplyOverride(assignment, &plain);
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "no ConfigError for " << assignment;
  return ConfigError("none");
}

TEST(OverrideTest, SetsNestedScalar) {
  Plain plain;
  ApplyOverride("mpc.horizon=50", &plain, "--set");
  EXPECT_EQ(plain.mpc.horizon, 50);
  ApplyOverride("mpc.weights.r = 0.5", &plain);
  EXPECT_EQ(plain.mpc.weights.r, 0.5);
  ApplyOverride("mpc.solver=dense", &plain);
  EXPECT_EQ(plain.mpc.solver, test::Solver::kDense);
}

TEST(OverrideTest, SetsChoicesByName) {
  Plain plain;
  ApplyOverride("steps=[{t: 0}]", &plain);
  ApplyOverride("steps[0].gait=off", &plain);
  EXPECT_EQ(plain.steps[0].gait, Gait::kOff);
  ApplyOverride("steps[0].gait=\"walk\"", &plain);
  EXPECT_EQ(plain.steps[0].gait, Gait::kWalk);
  ApplyOverride("steps[0].gait=~", &plain);
  EXPECT_FALSE(plain.steps[0].gait.has_value());
  // a bad name leaves the field as it was
  plain.mpc.solver = test::Solver::kRiccati;
  const ConfigError e = OverrideError("mpc.solver=ricati");
  EXPECT_EQ(e.key(), "mpc.solver");
  EXPECT_EQ(e.reason(), "must be one of 'dense', 'riccati', got 'ricati' (did you mean 'riccati'?)");
  EXPECT_THROW(ApplyOverride("mpc.solver=osqp", &plain), ConfigError);
  EXPECT_EQ(plain.mpc.solver, test::Solver::kRiccati);
}

TEST(OverrideTest, SetsSequencesAndElements) {
  Plain plain;
  ApplyOverride("mpc.weights.q=[4, 5, 6]", &plain);
  EXPECT_EQ(plain.mpc.weights.q, Vec3(4, 5, 6));
  ApplyOverride("mpc.weights.q[1]=9", &plain);
  EXPECT_EQ(plain.mpc.weights.q, Vec3(4, 9, 6));
  ApplyOverride("steps=[{t: 0, vx: 1}, {t: 2}]", &plain);
  ASSERT_EQ(plain.steps.size(), 2u);
  ApplyOverride("steps[1].vx=0.3", &plain);
  ApplyOverride("steps.0.gait=walk", &plain);
  EXPECT_EQ(plain.steps[1].vx, 0.3);
  EXPECT_EQ(plain.steps[0].gait, Gait::kWalk);
  // index == size appends a default element
  ApplyOverride("steps[2].t=5", &plain);
  ASSERT_EQ(plain.steps.size(), 3u);
  EXPECT_EQ(plain.steps[2].t, 5.0);
  // a whole section as a flow mapping (partial)
  ApplyOverride("mpc={dt: 0.01}", &plain);
  EXPECT_EQ(plain.mpc.dt, 0.01);
  EXPECT_EQ(plain.mpc.horizon, 10);
}

TEST(OverrideTest, ListOfOverridesInOrder) {
  Root root;
  ApplyOverrides({"mpc.horizon=5", "gains=[1,2,3]", "mpc.horizon=7", "limit=2", "limit=null",
                  "duration_s=3"},
                 &root);
  EXPECT_EQ(root.mpc.horizon, 7);
  EXPECT_EQ(root.gains, (std::vector<double>{1, 2, 3}));
  EXPECT_FALSE(root.limit.has_value());
  EXPECT_EQ(root.duration_s, 3.0);
}

TEST(OverrideTest, StringsTakeTheRawText) {
  Plain plain;
  ApplyOverride("text=walk: fast, [really]", &plain);
  EXPECT_EQ(plain.text, "walk: fast, [really]");
  ApplyOverride("text=\"quoted\"", &plain);
  EXPECT_EQ(plain.text, "quoted");
  ApplyOverride("text=", &plain);
  EXPECT_EQ(plain.text, "");
  ApplyOverride("text=123", &plain);
  EXPECT_EQ(plain.text, "123");
}

TEST(OverrideTest, UnknownKeyNamesTheKeyAndSource) {
  ConfigError e = OverrideError("mpc.horizn=3");
  EXPECT_EQ(e.file(), "--set");
  EXPECT_EQ(e.line(), 0);
  EXPECT_EQ(e.key(), "mpc.horizn");
  EXPECT_THAT(e.reason(), HasSubstr("unknown key"));
  EXPECT_THAT(e.reason(), HasSubstr("did you mean 'horizon'"));
  EXPECT_THAT(e.what(), HasSubstr("--set: key 'mpc.horizn'"));

  e = OverrideError("sim.seed=3");
  EXPECT_EQ(e.key(), "sim.seed");
  EXPECT_THAT(e.reason(), HasSubstr("unknown key"));

  e = OverrideError("mpc.horizon.x=3");
  EXPECT_THAT(e.reason(), HasSubstr("has no sub-keys"));
}

TEST(OverrideTest, ValidatesValues) {
  ConfigError e = OverrideError("mpc.horizon=500");
  EXPECT_EQ(e.file(), "--set");
  EXPECT_EQ(e.line(), 0);
  EXPECT_THAT(e.reason(), HasSubstr("must be in [1, 100], got 500"));
  e = OverrideError("mpc.horizon=abc");
  EXPECT_THAT(e.reason(), HasSubstr("expected an integer, got 'abc'"));
  e = OverrideError("mpc.solver=osqp");
  EXPECT_THAT(e.reason(), HasSubstr("must be one of"));
  e = OverrideError("mpc.weights.q=[1,2]");
  EXPECT_THAT(e.reason(), HasSubstr("expected a sequence of 3 elements, got 2"));
  e = OverrideError("mpc.weights.q=[1,2");
  EXPECT_THAT(e.reason(), HasSubstr("cannot parse value"));
  e = OverrideError("mpc={horizon: 3, bogus: 1}");
  EXPECT_EQ(e.key(), "mpc.bogus");
  e = OverrideError("steps=[{vx: 1}]");  // required t inside a new element
  EXPECT_EQ(e.key(), "steps[0].t");
}

TEST(OverrideTest, BadIndexAndSyntax) {
  ConfigError e = OverrideError("steps[3].t=1");
  EXPECT_THAT(e.reason(), HasSubstr("out of range"));
  e = OverrideError("mpc.weights.q[3]=1");
  EXPECT_THAT(e.reason(), HasSubstr("out of range"));
  e = OverrideError("mpc[0]=1");
  EXPECT_THAT(e.reason(), HasSubstr("not a list"));
  e = OverrideError("mpc.horizon");
  EXPECT_THAT(e.reason(), HasSubstr("expected key=value"));
  e = OverrideError("mpc..horizon=1");
  EXPECT_THAT(e.reason(), HasSubstr("malformed"));
  e = OverrideError("=1");
  EXPECT_THAT(e.reason(), HasSubstr("expected key=value"));
}

TEST(OverrideTest, FailedOverrideLeavesListUnchanged) {
  Plain plain;
  plain.steps = {test::Step{1.0, 0.0, Gait::kStand}};
  EXPECT_THROW(ApplyOverride("steps[1].vx=abc", &plain), ConfigError);
  EXPECT_EQ(plain.steps.size(), 1u);
}

TEST(OverrideTest, PathParsing) {
  std::vector<detail::PathStep> steps;
  ASSERT_TRUE(detail::ParseOverridePath("a.b[2].c", &steps));
  ASSERT_EQ(steps.size(), 4u);
  EXPECT_EQ(steps[2].index, 2u);
  EXPECT_EQ(detail::PathText(steps, 4), "a.b[2].c");
  ASSERT_TRUE(detail::ParseOverridePath("a.12.c", &steps));
  EXPECT_EQ(detail::PathText(steps, 3), "a[12].c");
  EXPECT_FALSE(detail::ParseOverridePath("a.", &steps));
  EXPECT_FALSE(detail::ParseOverridePath("[1]", &steps));
  EXPECT_FALSE(detail::ParseOverridePath("a[x]", &steps));
  EXPECT_FALSE(detail::ParseOverridePath("a b", &steps));
}

}  // namespace
}  // namespace hector::io

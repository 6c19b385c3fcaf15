#include "hector/io/yaml_reader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "io/test_configs.h"

namespace hector::io {
namespace {

using ::testing::HasSubstr;
using test::Gait;
using test::Root;
using test::Solver;

// Loads text and returns the ConfigError it throws (fails the test if none).
ConfigError LoadError(const std::string& text, const std::string& file = "test.yaml") {
  Root root;
  try {
    LoadYamlString(text, &root, file);
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "no ConfigError for:\n" << text;
  return ConfigError("none");
}

TEST(YamlReaderTest, ReadsEveryFieldType) {
  Root root;
  LoadYamlString(R"(
verbose: true
name: walk fast
duration_s: 12.5
window: [3, 15]
gains: [0.5, -1, +2e-1]
points:
  - [1, 2, 3]
  - [4, 5, 6]
limit: .inf
free: [1, 2, 3, 4]
mpc:
  horizon: 50
  solver: dense
  weights:
    q: [10, 20, 30]
fallbacks: [dense, riccati]
steps:
  - {t: 0, vx: 0.1}
  - {t: 2.5, gait: walk}
)",
                 &root);
  EXPECT_TRUE(root.verbose);
  EXPECT_EQ(root.name, "walk fast");
  EXPECT_EQ(root.duration_s, 12.5);
  EXPECT_EQ(root.window, (std::array<double, 2>{3.0, 15.0}));
  EXPECT_EQ(root.gains, (std::vector<double>{0.5, -1.0, 0.2}));
  ASSERT_EQ(root.points.size(), 2u);
  EXPECT_EQ(root.points[1], Vec3(4, 5, 6));
  ASSERT_TRUE(root.limit.has_value());
  EXPECT_TRUE(std::isinf(*root.limit));
  EXPECT_EQ(root.free.size(), 4);
  EXPECT_EQ(root.mpc.horizon, 50);
  EXPECT_EQ(root.mpc.dt, 0.04);  // absent: default kept
  EXPECT_EQ(root.mpc.solver, Solver::kDense);
  EXPECT_EQ(root.mpc.weights.q, Vec3(10, 20, 30));
  EXPECT_EQ(root.mpc.weights.r, 1e-4);
  ASSERT_EQ(root.steps.size(), 2u);
  EXPECT_EQ(root.steps[0].vx, 0.1);
  EXPECT_EQ(root.fallbacks, (std::vector<Solver>{Solver::kDense, Solver::kRiccati}));
  EXPECT_FALSE(root.steps[0].gait.has_value());  // element default: none
  EXPECT_EQ(root.steps[1].t, 2.5);
  EXPECT_EQ(root.steps[1].gait, Gait::kWalk);
}

TEST(YamlReaderTest, PartialLoadKeepsCurrentValues) {
  Root root;
  root.mpc.horizon = 33;
  root.name = "kept";
  LoadYamlString("duration_s: 2\nmpc: {dt: 0.01}\n", &root);
  EXPECT_EQ(root.mpc.horizon, 33);
  EXPECT_EQ(root.mpc.dt, 0.01);
  EXPECT_EQ(root.name, "kept");
}

TEST(YamlReaderTest, NullOptionalClearsIt) {
  Root root;
  root.limit = 3.0;
  LoadYamlString("duration_s: 2\nlimit: ~\n", &root);
  EXPECT_FALSE(root.limit.has_value());
}

TEST(YamlReaderTest, UnknownKeyNamesFileLineAndFullKey) {
  const ConfigError e = LoadError(R"(duration_s: 1
mpc:
  weights:
    q: [1, 2, 3]
    qq: 4
)",
                                  "scenarios/walk.yaml");
  EXPECT_EQ(e.file(), "scenarios/walk.yaml");
  EXPECT_EQ(e.line(), 5);
  EXPECT_EQ(e.key(), "mpc.weights.qq");
  EXPECT_THAT(e.reason(), HasSubstr("unknown key"));
  EXPECT_THAT(e.what(), HasSubstr("scenarios/walk.yaml:5"));
  EXPECT_THAT(e.what(), HasSubstr("mpc.weights.qq"));
}

TEST(YamlReaderTest, UnknownKeySuggestsClosestName) {
  const ConfigError e = LoadError("duration_s: 1\nmpc: {horizn: 3}\n");
  EXPECT_EQ(e.key(), "mpc.horizn");
  EXPECT_THAT(e.reason(), HasSubstr("did you mean 'horizon'"));
}

TEST(YamlReaderTest, UnknownKeyInListElement) {
  const ConfigError e = LoadError("duration_s: 1\nsteps:\n  - {t: 0}\n  - {t: 1, vy: 2}\n");
  EXPECT_EQ(e.key(), "steps[1].vy");
  EXPECT_EQ(e.line(), 4);
}

TEST(YamlReaderTest, DuplicateKeyIsAnError) {
  const ConfigError e = LoadError("duration_s: 1\nname: a\nname: b\n");
  EXPECT_EQ(e.key(), "name");
  EXPECT_EQ(e.line(), 3);
  EXPECT_THAT(e.reason(), HasSubstr("duplicate"));
}

TEST(YamlReaderTest, WrongTypes) {
  ConfigError e = LoadError("duration_s: abc\n");
  EXPECT_EQ(e.key(), "duration_s");
  EXPECT_EQ(e.line(), 1);
  EXPECT_EQ(e.reason(), "expected a number, got 'abc'");

  e = LoadError("duration_s: 1\nmpc:\n  horizon: 3.5\n");
  EXPECT_EQ(e.key(), "mpc.horizon");
  EXPECT_EQ(e.line(), 3);
  EXPECT_THAT(e.reason(), HasSubstr("expected an integer, got '3.5'"));

  e = LoadError("duration_s: 1\nverbose: maybe\n");
  EXPECT_THAT(e.reason(), HasSubstr("expected a bool"));

  e = LoadError("duration_s: 1\nname: [a, b]\n");
  EXPECT_THAT(e.reason(), HasSubstr("expected a string, got a sequence"));

  e = LoadError("duration_s: 1\nmpc: 3\n");
  EXPECT_EQ(e.key(), "mpc");
  EXPECT_THAT(e.reason(), HasSubstr("expected a mapping"));

  e = LoadError("duration_s: 1\ngains: 3\n");
  EXPECT_THAT(e.reason(), HasSubstr("expected a sequence"));

  e = LoadError("duration_s:\n");
  EXPECT_THAT(e.reason(), HasSubstr("got nothing"));

  e = LoadError("duration_s: 1\nmpc: {horizon: 99999999999}\n");
  EXPECT_THAT(e.reason(), HasSubstr("integer out of range"));
}

TEST(YamlReaderTest, OutOfRange) {
  ConfigError e = LoadError("duration_s: 1\nmpc:\n  horizon: 500\n");
  EXPECT_EQ(e.key(), "mpc.horizon");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.reason(), "must be in [1, 100], got 500");
  EXPECT_STREQ(e.what(), "test.yaml:3: key 'mpc.horizon': must be in [1, 100], got 500");

  // range applies to each element of a list
  e = LoadError("duration_s: 1\ngains: [1, 20]\n");
  EXPECT_EQ(e.key(), "gains[1]");
  EXPECT_THAT(e.reason(), HasSubstr("must be in [-10, 10], got 20"));
}

TEST(YamlReaderTest, NanAndInfinity) {
  ConfigError e = LoadError("duration_s: .nan\n");
  EXPECT_THAT(e.reason(), HasSubstr("NaN"));
  // unbounded range: infinity is not a number a config means
  e = LoadError("duration_s: 1\nmpc: {weights: {q: [1, 2, 3]}}\npoints: [[1, .inf, 0]]\n");
  EXPECT_EQ(e.key(), "points[0][1]");
  EXPECT_THAT(e.reason(), HasSubstr("must be finite"));
  // overflowing literal becomes inf and is rejected too
  e = LoadError("duration_s: 1e999\n");
  EXPECT_THAT(e.reason(), HasSubstr("must be finite, got .inf"));
  // the optional limit has Range{0, inf}: explicitly allowed
  Root root;
  LoadYamlString("duration_s: 1\nlimit: .inf\n", &root);
  EXPECT_TRUE(std::isinf(*root.limit));
  e = LoadError("duration_s: 1\nlimit: -.inf\n");
  EXPECT_EQ(e.key(), "limit");
}

TEST(YamlReaderTest, BadChoice) {
  ConfigError e = LoadError("duration_s: 1\nmpc:\n  solver: qpoases\n");
  EXPECT_EQ(e.key(), "mpc.solver");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.reason(), "must be one of 'dense', 'riccati', got 'qpoases'");
  // a near miss names the closest valid name
  e = LoadError("duration_s: 1\nmpc: {solver: ricatti}\n");
  EXPECT_EQ(e.reason(), "must be one of 'dense', 'riccati', got 'ricatti' (did you mean 'riccati'?)");
  // names are case-sensitive, as keys are
  e = LoadError("duration_s: 1\nmpc: {solver: Dense}\n");
  EXPECT_THAT(e.reason(), HasSubstr("did you mean 'dense'"));
  e = LoadError("duration_s: 1\nmpc: {solver: [dense]}\n");
  EXPECT_EQ(e.reason(), "expected a name, got a sequence");
  // inside lists and optionals
  e = LoadError("duration_s: 1\nfallbacks: [dense, osqp]\n");
  EXPECT_EQ(e.key(), "fallbacks[1]");
  EXPECT_EQ(e.line(), 2);
  e = LoadError("duration_s: 1\nsteps:\n  - {t: 0, gait: trot}\n");
  EXPECT_EQ(e.key(), "steps[0].gait");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.reason(), "must be one of 'stand', 'walk', 'off', got 'trot'");
}

TEST(YamlReaderTest, ChoiceNamesThatLookLikeOtherTypes) {
  // "off" is a name here, not YAML 1.1's false; ~ clears an optional choice
  Root root;
  LoadYamlString("duration_s: 1\nsteps:\n  - {t: 0, gait: off}\n  - {t: 1, gait: ~}\n",
                 &root);
  ASSERT_EQ(root.steps.size(), 2u);
  EXPECT_EQ(root.steps[0].gait, Gait::kOff);
  EXPECT_FALSE(root.steps[1].gait.has_value());
  LoadYamlString("duration_s: 1\nsteps: [{t: 0, gait: \"off\"}]\n", &root);
  EXPECT_EQ(root.steps[0].gait, Gait::kOff);
}

TEST(YamlReaderTest, WrongVectorLength) {
  ConfigError e = LoadError("duration_s: 1\nmpc:\n  weights:\n    q: [1, 2]\n");
  EXPECT_EQ(e.key(), "mpc.weights.q");
  EXPECT_EQ(e.line(), 4);
  EXPECT_EQ(e.reason(), "expected a sequence of 3 elements, got 2");
  e = LoadError("duration_s: 1\nwindow: [1, 2, 3]\n");
  EXPECT_EQ(e.key(), "window");
  EXPECT_EQ(e.reason(), "expected a sequence of 2 elements, got 3");
  e = LoadError("duration_s: 1\npoints: [[1, 2]]\n");
  EXPECT_EQ(e.key(), "points[0]");
}

TEST(YamlReaderTest, UnknownKeyIsReportedBeforeAMissingRequiredOne) {
  // a typo of a required key: the typo is the error, with the key it resembles
  ConfigError e = LoadError("name: x\nduraton_s: 1\n");
  EXPECT_EQ(e.key(), "duraton_s");
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.reason(), "unknown key (did you mean 'duration_s'?)");
  // the same inside a list element
  e = LoadError("duration_s: 1\nsteps:\n  - {tt: 0, vx: 1}\n");
  EXPECT_EQ(e.key(), "steps[0].tt");
  EXPECT_EQ(e.reason(), "unknown key (did you mean 't'?)");
  // an unrelated unknown key also comes first
  e = LoadError("name: x\nbogus_key: 1\n");
  EXPECT_EQ(e.key(), "bogus_key");
  EXPECT_EQ(e.reason(), "unknown key");
}

TEST(YamlReaderTest, MissingRequiredKey) {
  ConfigError e = LoadError("name: x\n");
  EXPECT_EQ(e.key(), "duration_s");
  EXPECT_EQ(e.reason(), "missing required key");
  // required keys inside list elements
  e = LoadError("duration_s: 1\nsteps:\n  - {t: 0}\n  - {vx: 1}\n");
  EXPECT_EQ(e.key(), "steps[1].t");
  EXPECT_EQ(e.reason(), "missing required key");
  EXPECT_EQ(e.line(), 4);
}

struct Outer {
  test::Step step;
  template <typename Archive>
  void Visit(Archive* a) {
    a->Visit("step", &step, "a step");
  }
};

TEST(YamlReaderTest, RequiredKeyInsideAbsentSection) {
  Outer outer;
  try {
    LoadYamlString("{}", &outer);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "step.t");
    EXPECT_EQ(e.reason(), "missing required key");
  }
  // layering a partial file: required checks off
  LoadYamlString("{}", &outer, "defaults.yaml", ReadOptions{.check_required = false});
}

TEST(YamlReaderTest, EmptyDocumentIsAnEmptyMapping) {
  Root root;
  root.duration_s = 3.0;
  LoadYamlString("", &root, "empty.yaml", ReadOptions{.check_required = false});
  EXPECT_EQ(root.duration_s, 3.0);
  EXPECT_THROW(LoadYamlString("", &root), ConfigError);  // required duration_s
}

TEST(YamlReaderTest, TopLevelMustBeAMapping) {
  const ConfigError e = LoadError("- 1\n- 2\n");
  EXPECT_THAT(e.reason(), HasSubstr("top level"));
}

TEST(YamlReaderTest, SyntaxErrorHasLine) {
  const ConfigError e = LoadError("duration_s: 1\nmpc:\n  horizon: [1, 2\n  dt: 3\n", "bad.yaml");
  EXPECT_EQ(e.file(), "bad.yaml");
  EXPECT_GE(e.line(), 3);
  EXPECT_THAT(e.reason(), HasSubstr("YAML syntax error"));
  const ConfigError tab = LoadError("duration_s: 1\nmpc:\n\thorizon: 3\n", "tab.yaml");
  EXPECT_EQ(tab.line(), 3);
}

TEST(YamlReaderTest, MissingFile) {
  Root root;
  try {
    LoadYamlFile("/nonexistent/dir/walk.yaml", &root);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), "/nonexistent/dir/walk.yaml");
    EXPECT_THAT(e.reason(), HasSubstr("cannot open file"));
    EXPECT_THAT(e.reason(), HasSubstr("No such file"));
  }
}

TEST(YamlReaderTest, LoadsFileWithLineNumbers) {
  const std::string path = ::testing::TempDir() + "/hector_reader_test.yaml";
  {
    std::ofstream out(path);
    out << "# comment\nduration_s: 4\n\nmpc:\n  dt: 0.5\n";
  }
  Root root;
  try {
    LoadYamlFile(path, &root);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), 5);
    EXPECT_EQ(e.key(), "mpc.dt");
  }
  std::remove(path.c_str());
}

TEST(YamlUtilTest, ClosestName) {
  const std::vector<std::string> keys = {"name", "duration_s", "standing", "step_in_place"};
  EXPECT_EQ(detail::ClosestName("nmae", keys), "name");            // transposition
  EXPECT_EQ(detail::ClosestName("duraton_s", keys), "duration_s");  // deletion
  EXPECT_EQ(detail::ClosestName("stand", keys), "standing");        // prefix
  EXPECT_EQ(detail::ClosestName("step", keys), "step_in_place");
  EXPECT_EQ(detail::ClosestName("nam", keys), "name");
  EXPECT_EQ(detail::ClosestName("st", keys), "");      // too short for a prefix match
  EXPECT_EQ(detail::ClosestName("bogus", keys), "");
  EXPECT_EQ(detail::ClosestName("x", {}), "");
}

TEST(YamlUtilTest, StrictNumberParsing) {
  double d = 0;
  int i = 0;
  bool overflow = false;
  EXPECT_TRUE(detail::ParseDouble("1e-3", &d));
  EXPECT_EQ(d, 1e-3);
  EXPECT_TRUE(detail::ParseDouble("+4", &d));
  EXPECT_FALSE(detail::ParseDouble("1.0abc", &d));
  EXPECT_FALSE(detail::ParseDouble(" 1", &d));
  EXPECT_FALSE(detail::ParseDouble("0x10", &d));
  EXPECT_FALSE(detail::ParseDouble("+-1", &d));
  EXPECT_TRUE(detail::ParseInt("-12", &i, &overflow));
  EXPECT_EQ(i, -12);
  EXPECT_FALSE(detail::ParseInt("1e3", &i, &overflow));
  EXPECT_FALSE(detail::ParseInt("3000000000", &i, &overflow));
  EXPECT_TRUE(overflow);
}

}  // namespace
}  // namespace hector::io

#include "hector/io/yaml_writer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>

#include "hector/io/yaml_reader.h"
#include "io/test_configs.h"

namespace hector::io {
namespace {

using ::testing::HasSubstr;
using test::Gait;
using test::Root;
using test::Solver;

bool SameRoot(const Root& a, const Root& b) {
  // compare through the writer: every visited field, exactly
  return WriteYaml(a) == WriteYaml(b);
}

Root Sample() {
  Root root;
  root.verbose = true;
  root.name = "true";  // a string that looks like a bool must stay a string
  root.duration_s = 0.1 + 0.2;  // not exactly representable in few digits
  root.window = {1.0 / 3.0, 1e-300};
  root.gains = {};
  root.points = {Vec3(1, -2, 3.25), Vec3(0, 0, 1e10)};
  root.limit = std::numeric_limits<double>::infinity();
  root.free = Eigen::VectorXd::LinSpaced(3, 0.0, 1.0);
  root.mpc.horizon = 42;
  root.mpc.solver = Solver::kDense;
  root.fallbacks = {Solver::kDense, Solver::kRiccati};
  root.mpc.weights.q = Vec3(5e-7, 1.0, 123456.789);
  root.steps = {test::Step{0.0, 0.5, Gait::kWalk}, test::Step{3.0, -0.25, std::nullopt},
                test::Step{4.0, 0.0, Gait::kOff}};
  return root;
}

TEST(YamlWriterTest, RoundTripIsExact) {
  const Root original = Sample();
  const std::string text = WriteYaml(original);
  Root loaded;
  LoadYamlString(text, &loaded, "dump.yaml");
  EXPECT_TRUE(SameRoot(original, loaded)) << text;
  EXPECT_EQ(loaded.duration_s, original.duration_s);
  EXPECT_EQ(loaded.window, original.window);
  EXPECT_EQ(loaded.name, "true");
  EXPECT_TRUE(loaded.gains.empty());
  EXPECT_EQ(loaded.points, original.points);
  EXPECT_EQ(*loaded.limit, *original.limit);
  EXPECT_EQ(loaded.free, original.free);
  EXPECT_EQ(loaded.mpc.weights.q, original.mpc.weights.q);
  EXPECT_EQ(loaded.mpc.solver, Solver::kDense);
  EXPECT_EQ(loaded.fallbacks, original.fallbacks);
  ASSERT_EQ(loaded.steps.size(), 3u);
  EXPECT_EQ(loaded.steps[0].gait, Gait::kWalk);
  EXPECT_FALSE(loaded.steps[1].gait.has_value());
  EXPECT_EQ(loaded.steps[1].vx, -0.25);
  EXPECT_EQ(loaded.steps[2].gait, Gait::kOff);
}

TEST(YamlWriterTest, DefaultsRoundTrip) {
  const Root original;
  Root loaded;
  loaded.mpc.horizon = 1;
  LoadYamlString(WriteYaml(original), &loaded);
  EXPECT_TRUE(SameRoot(original, loaded));
}

TEST(YamlWriterTest, OptionalNoneIsNull) {
  Root root;
  root.limit.reset();
  const std::string text = WriteYaml(root);
  EXPECT_THAT(text, HasSubstr("limit: ~"));
  Root loaded;
  loaded.limit = 1.0;
  LoadYamlString(text, &loaded);
  EXPECT_FALSE(loaded.limit.has_value());
}

TEST(YamlWriterTest, ReadableLayout) {
  const std::string text = WriteYaml(Sample());
  EXPECT_THAT(text, HasSubstr("mpc:\n  horizon: 42\n"));
  EXPECT_THAT(text, HasSubstr("q: [5.0e-07, 1, 123456.789]"));
  EXPECT_THAT(text, HasSubstr("duration_s: 0.30000000000000004"));
  EXPECT_THAT(text, HasSubstr("name: \"true\""));
  // choices are written as their names; "off" quoted, as YAML 1.1 would read false
  EXPECT_THAT(text, HasSubstr("  solver: dense\n"));
  EXPECT_THAT(text, HasSubstr("fallbacks: [dense, riccati]"));
  EXPECT_THAT(text, HasSubstr("gait: walk"));
  EXPECT_THAT(text, HasSubstr("gait: \"off\""));
}

TEST(YamlWriterTest, CommentsCarryDocStrings) {
  const std::string text = WriteYaml(Root{}, {.comments = true});
  EXPECT_THAT(text, HasSubstr("# prediction steps"));
  Root loaded;
  LoadYamlString(text, &loaded);
  EXPECT_TRUE(SameRoot(Root{}, loaded));
}

TEST(YamlWriterTest, SaveYamlFileWritesAndFailsClearly) {
  const std::string path = ::testing::TempDir() + "/hector_writer_test.yaml";
  SaveYamlFile(path, Sample());
  Root loaded;
  LoadYamlFile(path, &loaded);
  EXPECT_TRUE(SameRoot(Sample(), loaded));
  std::remove(path.c_str());
  EXPECT_THROW(SaveYamlFile("/nonexistent/dir/x.yaml", Sample()), ConfigError);
}

}  // namespace
}  // namespace hector::io

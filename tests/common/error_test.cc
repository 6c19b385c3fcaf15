#include "hector/common/error.h"

#include <gtest/gtest.h>

#include <string>

namespace hector {
namespace {

TEST(ConfigErrorTest, MessageNamesFileLineKeyAndReason) {
  const ConfigError e("scenarios/walk.yaml", 12, "mpc.horizon", "must be in [1, 100], got 500");
  EXPECT_STREQ(e.what(), "scenarios/walk.yaml:12: key 'mpc.horizon': must be in [1, 100], got 500");
  EXPECT_EQ(e.file(), "scenarios/walk.yaml");
  EXPECT_EQ(e.line(), 12);
  EXPECT_EQ(e.key(), "mpc.horizon");
  EXPECT_EQ(e.reason(), "must be in [1, 100], got 500");
}

TEST(ConfigErrorTest, UnknownLineKeyOrFileAreLeftOut) {
  EXPECT_STREQ(ConfigError("a.yaml", 0, "name", "missing").what(), "a.yaml: key 'name': missing");
  EXPECT_STREQ(ConfigError("a.yaml", 3, "", "not a map").what(), "a.yaml:3: not a map");
  EXPECT_STREQ(ConfigError("", 0, "mpc.dt", "must be > 0").what(), "key 'mpc.dt': must be > 0");
  // a line without a file means nothing and is not printed
  EXPECT_STREQ(ConfigError("", 7, "k", "r").what(), "key 'k': r");
}

TEST(ConfigErrorTest, FreeFormMessageIsTheReason) {
  const ConfigError e("no X display");
  EXPECT_STREQ(e.what(), "no X display");
  EXPECT_EQ(e.reason(), "no X display");
  EXPECT_TRUE(e.file().empty());
  EXPECT_TRUE(e.key().empty());
  EXPECT_EQ(e.line(), 0);
}

TEST(ConfigErrorTest, IsARuntimeErrorNotALogicError) {
  EXPECT_THROW(throw ConfigError("x"), std::runtime_error);
}

TEST(DemandTest, PassingConditionDoesNothing) {
  const int n = 3;
  EXPECT_NO_THROW(HECTOR_DEMAND(n == 3));
}

TEST(DemandTest, FailingConditionThrowsAnInvariantErrorNamingItAndWhere) {
  const int n = 3;
  try {
    HECTOR_DEMAND(n == 4);
    FAIL() << "expected InvariantError";
  } catch (const InvariantError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("n == 4"), std::string::npos) << what;
    EXPECT_NE(what.find("error_test.cc:"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace hector

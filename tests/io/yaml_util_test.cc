#include "hector/io/yaml_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <random>
#include <string>

#include "hector/common/error.h"

namespace hector::io {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(YamlUtilTest, YamlInfinityAndNanSpellings) {
  double d = 0.0;
  for (const char* text : {".inf", "+.inf", ".Inf", "inf"}) {
    ASSERT_TRUE(detail::ParseDouble(text, &d)) << text;
    EXPECT_EQ(d, kInf) << text;
  }
  ASSERT_TRUE(detail::ParseDouble("-.inf", &d));
  EXPECT_EQ(d, -kInf);
  ASSERT_TRUE(detail::ParseDouble(".nan", &d));
  EXPECT_TRUE(std::isnan(d));
  EXPECT_FALSE(detail::ParseDouble("", &d));
  EXPECT_FALSE(detail::ParseDouble("1,5", &d));
}

TEST(YamlUtilTest, BooleansAreTheCoreSchemaOnes) {
  bool b = false;
  for (const char* text : {"true", "True", "TRUE"}) {
    ASSERT_TRUE(detail::ParseBool(text, &b)) << text;
    EXPECT_TRUE(b);
  }
  for (const char* text : {"false", "False", "FALSE"}) {
    ASSERT_TRUE(detail::ParseBool(text, &b)) << text;
    EXPECT_FALSE(b);
  }
  // YAML 1.1 words and numbers are not booleans here
  for (const char* text : {"yes", "no", "on", "off", "1", "0", "tru"}) {
    EXPECT_FALSE(detail::ParseBool(text, &b)) << text;
  }
}

TEST(YamlUtilTest, FormattedDoublesReadBackExactly) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> mantissa(-10.0, 10.0);
  std::uniform_int_distribution<int> exponent(-12, 12);
  for (int i = 0; i < 500; ++i) {
    const double v = mantissa(rng) * std::pow(10.0, exponent(rng));
    const std::string text = detail::FormatDouble(v);
    double back = 0.0;
    ASSERT_TRUE(detail::ParseDouble(text, &back)) << text;
    EXPECT_EQ(back, v) << text;
    // an exponent form has a '.' in its mantissa (YAML 1.1 readers need it to see a float)
    const std::size_t e = text.find_first_of("eE");
    if (e != std::string::npos) {
      EXPECT_NE(text.substr(0, e).find('.'), std::string::npos) << text;
    }
  }
  EXPECT_EQ(detail::FormatDouble(kInf), ".inf");
  EXPECT_EQ(detail::FormatDouble(-kInf), "-.inf");
  EXPECT_EQ(detail::FormatDouble(std::nan("")), ".nan");
  EXPECT_EQ(detail::FormatDouble(1e6), "1.0e+06");
}

TEST(YamlUtilTest, NumbersAreCheckedAgainstTheirRange) {
  EXPECT_EQ(detail::CheckNumber(5.0, Range{0.0, 10.0}), "");
  EXPECT_EQ(detail::CheckNumber(0.0, Range{0.0, 10.0}), "");  // bounds are inclusive
  EXPECT_NE(detail::CheckNumber(10.5, Range{0.0, 10.0}), "");
  EXPECT_NE(detail::CheckNumber(-1e-9, Range{0.0, 10.0}), "");
  // NaN never; infinity only when the range is bounded and reaches it
  EXPECT_NE(detail::CheckNumber(std::nan(""), Range{}), "");
  EXPECT_NE(detail::CheckNumber(kInf, Range{}), "");
  EXPECT_EQ(detail::CheckNumber(kInf, Range{0.0, kInf}), "");
  EXPECT_NE(detail::CheckNumber(-kInf, Range{0.0, kInf}), "");
  const std::string reason = detail::CheckNumber(20.0, Range{0.0, 10.0});
  EXPECT_NE(reason.find(detail::FormatRange(Range{0.0, 10.0})), std::string::npos) << reason;
}

TEST(YamlUtilTest, RangesAreWrittenAsTheyRead) {
  EXPECT_EQ(detail::FormatRange(Range{}), "");
  EXPECT_NE(detail::FormatRange(Range{0.0, 1.0}).find("0"), std::string::npos);
  EXPECT_EQ(detail::FormatRange(Range{0.0, kInf}).rfind(">=", 0), 0u);
  EXPECT_EQ(detail::FormatRange(Range{-kInf, 3.0}).rfind("<=", 0), 0u);
}

TEST(YamlUtilTest, StringsThatWouldReadBackAsSomethingElseAreQuoted) {
  for (const char* text : {"", "1", "-2.5", "1e3", "true", "False", "null", "~", " lead",
                           "trail ", ".inf"}) {
    EXPECT_TRUE(detail::NeedsQuotes(text)) << "'" << text << "'";
  }
  for (const char* text : {"walk", "ground_truth", "hector_humanoid.xml", "a b"}) {
    EXPECT_FALSE(detail::NeedsQuotes(text)) << "'" << text << "'";
  }
}

TEST(YamlUtilTest, ClosestNameSuggestsNearTyposOnly) {
  const std::vector<std::string> keys = {"name", "duration_s", "robot", "description"};
  EXPECT_EQ(detail::ClosestName("descripton", keys), "description");
  EXPECT_EQ(detail::ClosestName("duration", keys), "duration_s");
  EXPECT_EQ(detail::ClosestName("robott", keys), "robot");
  // too far from every candidate: no suggestion
  EXPECT_EQ(detail::ClosestName("gravity", keys), "");
  EXPECT_EQ(detail::ClosestName("name", {}), "");
}

TEST(YamlUtilTest, SyntaxErrorNamesFileAndLine) {
  try {
    ParseYamlText("a: 1\nb: [1, 2\nc: 3\n", "broken.yaml");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), "broken.yaml");
    EXPECT_GT(e.line(), 1);
    EXPECT_NE(std::string(e.what()).find("YAML syntax error"), std::string::npos) << e.what();
  }
}

TEST(YamlUtilTest, ReadsAFileAndNamesAMissingOne) {
  const std::filesystem::path path =
      std::filesystem::path(::testing::TempDir()) / "hector_yaml_util_test.yaml";
  {
    std::FILE* f = std::fopen(path.c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs("horizon: 10\nsolver: dense\n", f);
    std::fclose(f);
  }
  const YAML::Node node = ParseYamlFile(path.string());
  EXPECT_EQ(node["horizon"].as<int>(), 10);
  EXPECT_EQ(detail::NodeLine(node["solver"]), 2);
  std::filesystem::remove(path);
  try {
    ParseYamlFile(path.string());
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), path.string());
  }
}

}  // namespace
}  // namespace hector::io

#include "hector/mpc/mpc_config.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "hector/common/error.h"
#include "hector/gait/contact_schedule.h"

namespace hector::mpc {
namespace {

std::string KeyOf(const MpcConfig& config) {
  try {
    ValidateMpcConfig(config);
  } catch (const ConfigError& e) {
    return e.key();
  }
  return "";
}

TEST(MpcConfigTest, DefaultsAreValidAndTheSpecWeights) {
  const MpcConfig config;
  EXPECT_NO_THROW(ValidateMpcConfig(config));
  // SPEC section 6: h = 10 at 0.04 s; Q and R of the paper
  EXPECT_EQ(config.horizon, 10);
  EXPECT_DOUBLE_EQ(config.dt, 0.04);
  EXPECT_DOUBLE_EQ(config.q_weights[0], 500.0);
  EXPECT_DOUBLE_EQ(config.q_weights[12], 0.0);
  EXPECT_DOUBLE_EQ(config.r_weights[6], 5e-3);
}

TEST(MpcConfigTest, InconsistentValuesNameTheirKey) {
  MpcConfig c;
  c.horizon = gait::kMaxHorizon + 1;
  EXPECT_EQ(KeyOf(c), "mpc.horizon");
  c = MpcConfig{};
  c.horizon = 0;
  EXPECT_EQ(KeyOf(c), "mpc.horizon");
  c = MpcConfig{};
  c.horizon = gait::kMaxHorizon;  // the longest schedule buffer is fine
  EXPECT_EQ(KeyOf(c), "");
  c = MpcConfig{};
  c.dt = 0.0;
  EXPECT_EQ(KeyOf(c), "mpc.dt");
  c = MpcConfig{};
  c.f_min = 300.0;  // above f_max
  EXPECT_EQ(KeyOf(c), "mpc.f_min");
  c = MpcConfig{};
  c.f_min = -1.0;
  EXPECT_EQ(KeyOf(c), "mpc.f_min");
  c = MpcConfig{};
  c.r_weights[4] = 0.0;  // R must be positive definite
  EXPECT_EQ(KeyOf(c), "mpc.r_weights");
  c = MpcConfig{};
  c.q_weights[3] = -1.0;
  EXPECT_EQ(KeyOf(c), "mpc.q_weights");
}

TEST(MpcConfigTest, NoOverrideKeepsTheModelAndWarnsNothing) {
  SrbdParams model;
  model.mass = 15.2;
  model.inertia_B = Vec3(0.5, 0.45, 0.08).asDiagonal();
  SrbdParams out;
  const std::vector<std::string> warnings = ResolveSrbdParams(model, MpcConfig{}, &out);
  EXPECT_TRUE(warnings.empty());
  EXPECT_EQ(out.mass, 15.2);
  EXPECT_TRUE(out.inertia_B.isApprox(model.inertia_B, 0.0));
  EXPECT_EQ(out.toe_length, model.toe_length);
  EXPECT_EQ(out.heel_length, model.heel_length);
}

TEST(MpcConfigTest, EachOverrideReplacesTheModelValueWithAWarningNamingBoth) {
  SrbdParams model;
  MpcConfig config;
  config.mass_override = 18.5;
  config.inertia_override = Vec3(0.6, 0.55, 0.1);
  config.toe_length = 0.11;
  config.heel_length = 0.04;
  SrbdParams out;
  const std::vector<std::string> warnings = ResolveSrbdParams(model, config, &out);
  EXPECT_EQ(out.mass, 18.5);
  EXPECT_TRUE(out.inertia_B.isApprox(Mat3(Vec3(0.6, 0.55, 0.1).asDiagonal()), 0.0));
  EXPECT_EQ(out.toe_length, 0.11);
  EXPECT_EQ(out.heel_length, 0.04);
  // mass, three inertias, toe and heel
  ASSERT_EQ(warnings.size(), 6u);
  EXPECT_NE(warnings[0].find("mass"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[0].find("18.5"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[0].find("16"), std::string::npos) << warnings[0];  // the model's value
  for (const std::string& w : warnings) EXPECT_EQ(w.rfind("mpc: ", 0), 0u) << w;
}

TEST(MpcConfigTest, FootLengthEqualToTheModelIsNoWarning) {
  SrbdParams model;
  MpcConfig config;
  config.toe_length = model.toe_length;
  SrbdParams out;
  EXPECT_TRUE(ResolveSrbdParams(model, config, &out).empty());
  EXPECT_EQ(out.toe_length, model.toe_length);
}

TEST(MpcConfigTest, PartialInertiaOverrideIsAConfigError) {
  MpcConfig config;
  config.inertia_override = Vec3(0.6, 0.0, 0.1);
  SrbdParams out;
  try {
    ResolveSrbdParams(SrbdParams{}, config, &out);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "mpc.inertia_override");
  }
}

}  // namespace
}  // namespace hector::mpc

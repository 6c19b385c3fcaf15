#include "hector/control/gains_config.h"

#include <gtest/gtest.h>

#include <string>

#include <yaml-cpp/yaml.h>

#include "common/config_test_util.h"
#include "hector/io/config_io.h"
#include "hector/io/yaml_util.h"

namespace hector::control {
namespace {

using hector::test::ExpectEveryKeyPresent;

// config/gains.yaml lists every key with the struct defaults (SPEC section 7 released values)
TEST(GainsConfigTest, YamlFileHasEveryKeyWithTheDefaults) {
  GainsConfig defaults;
  EXPECT_EQ(defaults.swing.kp, Vec3(1500, 1500, 1500));
  EXPECT_EQ(defaults.swing.kd, Vec3(40, 40, 40));
  EXPECT_DOUBLE_EQ(defaults.swing.apex_height, 0.08);
  GainsConfig loaded;
  loaded.swing.k_c = 0.9;  // must be overwritten by the file
  io::ReadOptions options;
  options.check_required = true;
  io::LoadYamlFile(std::string(HECTOR_SOURCE_DIR) + "/config/gains.yaml", &loaded, options);
  EXPECT_EQ(io::WriteYaml(loaded), io::WriteYaml(defaults));
  ExpectEveryKeyPresent(defaults, std::string(HECTOR_SOURCE_DIR) + "/config/gains.yaml");
}

}  // namespace
}  // namespace hector::control

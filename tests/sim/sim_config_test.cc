#include "hector/sim/sim_config.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "hector/common/error.h"
#include "hector/io/config_io.h"
#include "hector/sim/terrain.h"

namespace hector::sim {
namespace {

TEST(SimConfigTest, SubstepsAndValidation) {
  SimConfig c;
  EXPECT_EQ(SubstepsPerTick(c, 0.002), 2);  // config timestep wins
  EXPECT_NO_THROW(ValidateSimConfig(c, 0.002));
  c.timestep = 0.0;
  EXPECT_EQ(SubstepsPerTick(c, 0.00025), 4);
  EXPECT_THROW(ValidateSimConfig(c, 0.002), ConfigError);   // model step above 1 ms
  c.timestep = 0.0003;
  EXPECT_THROW(ValidateSimConfig(c, 0.002), ConfigError);   // 1 ms is not a multiple
}

TEST(SimConfigTest, RepositoryYamlHoldsTheDefaults) {
  const std::string path = std::string(HECTOR_SOURCE_DIR) + "/config/sim.yaml";
  SimConfig loaded;
  loaded.seed = 99;  // overwritten by the file
  io::LoadYamlFile(path, &loaded);
  EXPECT_EQ(io::WriteYaml(loaded), io::WriteYaml(SimConfig{}));
}

TEST(SimConfigTest, OutOfRangeValueIsRejected) {
  SimConfig c;
  EXPECT_THROW(io::ApplyOverrides({"timestep=0.002"}, &c), ConfigError);
  EXPECT_THROW(io::ApplyOverrides({"imu.gyro_noise=-1"}, &c), ConfigError);
  io::ApplyOverrides({"vio.rate_hz=100"}, &c);
  EXPECT_EQ(c.vio.rate_hz, 100.0);
}

TEST(SimConfigTest, TerrainConfigRoundTrips) {
  TerrainConfig t;
  t.type = TerrainType::kSlats;
  t.slat_heights = {0.01, 0.03};
  const std::string yaml = io::WriteYaml(t);
  TerrainConfig back;
  io::ReadYaml(YAML::Load(yaml), &back, "terrain");
  EXPECT_EQ(back.type, TerrainType::kSlats);
  EXPECT_EQ(back.slat_heights, t.slat_heights);
  TerrainConfig bad;
  EXPECT_THROW(io::ApplyOverrides({"type=lava"}, &bad), ConfigError);
}

}  // namespace
}  // namespace hector::sim

#include "hector/sim/terrain.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <unistd.h>

#include "hector/common/error.h"
#include "hector/sim/mujoco_plant.h"
#include "sim/sim_test_models.h"

namespace hector::sim {
namespace {

/// A models folder holding the inline test biped (no floor) as test_biped.xml.
std::string TestModelsDir() {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("hector_terrain_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "test_biped.xml") << test::TestBipedRobotXml(false);
  return dir.string();
}

SimConfig Quiet() {
  SimConfig c;
  c.imu.enabled = false;
  c.encoder.enabled = false;
  c.vio.enabled = false;
  return c;
}

/// Terrain height under a trunk hovering at (x, y).
double HeightAt(MujocoPlant* plant, double x, double y) {
  plant->Reset(plant->true_q(), Vec3(x, y, 3.0), Vec4(1, 0, 0, 0));
  return plant->ground_truth().terrain_height_below;
}

void HoldFor(MujocoPlant* plant, int ticks) {
  robot::JointCommand hold;
  hold.q_des = plant->true_q();
  hold.kp.setConstant(200.0);
  hold.kd.setConstant(5.0);
  for (int k = 0; k < ticks; ++k) {
    plant->WriteCommand(hold);
    ASSERT_TRUE(plant->Advance());
  }
}

TEST(TerrainTest, StripKeyframes) {
  EXPECT_EQ(StripKeyframes("<a/><keyframe><key name=\"x\"/></keyframe><b/>"), "<a/><b/>");
  EXPECT_EQ(StripKeyframes("<a/><keyframe/><b/><keyframe>\n</keyframe>"), "<a/><b/>");
  EXPECT_EQ(StripKeyframes("<mujoco/>"), "<mujoco/>");
}

TEST(TerrainTest, ExpandIncludesSkipsComments) {
  const std::string dir = TestModelsDir();
  std::ofstream(std::filesystem::path(dir) / "part.xml")
      << "<!-- the children of this <mujoco> --><mujoco><geom name=\"g\"/></mujoco>";
  const std::string out =
      ExpandIncludes("<!-- an <include> in a comment --><include file=\"part.xml\"/>", dir);
  EXPECT_EQ(out, "<!-- an <include> in a comment --><geom name=\"g\"/>");
}

TEST(TerrainTest, FlatSceneStands) {
  Scene scene = BuildScene(TerrainConfig{}, "test_biped.xml", TestModelsDir());
  ASSERT_GE(mj_name2id(scene.model.get(), mjOBJ_GEOM, "floor"), 0);
  ASSERT_EQ(scene.keyframes.size(), 2u);
  MujocoPlant plant(std::move(scene), Quiet());
  EXPECT_EQ(plant.num_joints(), 10);
  plant.Reset("stand");
  HoldFor(&plant, 500);
  EXPECT_TRUE(plant.ground_truth().foot_contact[kLeft]);
  EXPECT_TRUE(plant.ground_truth().foot_contact[kRight]);
  EXPECT_NEAR(plant.ground_truth().terrain_height_below, 0.0, 1e-9);
  EXPECT_GT(plant.ground_truth().p_WB.z(), 0.45);
}

TEST(TerrainTest, FlatSceneOfTheRepositoryModels) {
  for (const char* file : {"hector_humanoid.xml", "hector_biped.xml"}) {
    ASSERT_TRUE(std::filesystem::exists(ModelPath(file))) << "missing model " << ModelPath(file);
    Scene scene = BuildScene(TerrainConfig{}, file);
    const mjModel* m = scene.model.get();
    EXPECT_GE(mj_name2id(m, mjOBJ_GEOM, "floor"), 0) << file;
    // the robot file brings its own floor: no second plane
    int planes = 0;
    for (int g = 0; g < m->ngeom; ++g) planes += m->geom_type[g] == mjGEOM_PLANE ? 1 : 0;
    EXPECT_EQ(planes, 1) << file;
    MujocoPlant plant(std::move(scene), Quiet());
    EXPECT_EQ(plant.num_joints(), std::string(file) == "hector_humanoid.xml" ? 16 : 10);
  }
}

TEST(TerrainTest, SlopeHasTheConfiguredAngle) {
  TerrainConfig t;
  t.type = TerrainType::kSlope;
  t.slope_deg = 18.0;
  MujocoPlant plant(BuildScene(t, "test_biped.xml", TestModelsDir()), Quiet());
  const double tan = std::tan(18.0 * std::numbers::pi / 180.0);
  const double run = t.slope_length * std::cos(18.0 * std::numbers::pi / 180.0);
  const double top = t.slope_length * std::sin(18.0 * std::numbers::pi / 180.0);
  EXPECT_NEAR(HeightAt(&plant, 0.3, 0.0), 0.0, 1e-9);
  EXPECT_NEAR(HeightAt(&plant, t.slope_start_x + 0.7, 0.2), 0.7 * tan, 1e-6);
  EXPECT_NEAR(HeightAt(&plant, t.slope_start_x + run + 0.5, 0.0), top, 1e-6);
  const double x2 = t.slope_start_x + run + t.plateau_length;
  EXPECT_NEAR(HeightAt(&plant, x2 + 0.5, -0.3), top - 0.5 * tan, 1e-6);
  EXPECT_NEAR(HeightAt(&plant, x2 + run + 0.5, 0.0), 0.0, 1e-9);
}

TEST(TerrainTest, SlatsHaveTheConfiguredHeights) {
  TerrainConfig t;
  t.type = TerrainType::kSlats;
  t.slat_heights = {0.02, 0.04, 0.06};
  MujocoPlant plant(BuildScene(t, "test_biped.xml", TestModelsDir()), Quiet());
  for (int i = 0; i < 3; ++i) {
    const double x = t.slats_start_x + i * t.slat_spacing + 0.5 * t.slat_depth;
    EXPECT_NEAR(HeightAt(&plant, x, 0.1), t.slat_heights[i], 1e-9) << i;
    EXPECT_NEAR(HeightAt(&plant, x + t.slat_depth, 0.1), 0.0, 1e-9) << i;
  }
}

TEST(TerrainTest, RandomSlatsAreLooseBodiesPlacedBySeed) {
  TerrainConfig t;
  t.type = TerrainType::kRandomSlats;
  t.random_slat_count = 10;
  t.random_seed = 3;
  const std::string xml3 = TerrainSceneXml(t, "r.xml");
  EXPECT_EQ(xml3, TerrainSceneXml(t, "r.xml"));
  t.random_seed = 4;
  EXPECT_NE(xml3, TerrainSceneXml(t, "r.xml"));
  Scene scene = BuildScene(t, "test_biped.xml", TestModelsDir());
  const mjModel* m = scene.model.get();
  int free_joints = 0;
  for (int j = 0; j < m->njnt; ++j) free_joints += m->jnt_type[j] == mjJNT_FREE ? 1 : 0;
  EXPECT_EQ(free_joints, 1 + 10);
  EXPECT_EQ(m->nq, 17 + 7 * 10);
  // keyframes padded for the slats' degrees of freedom
  ASSERT_FALSE(scene.keyframes.empty());
  EXPECT_EQ(static_cast<int>(scene.keyframes[0].qpos.size()), m->nq);
  MujocoPlant plant(std::move(scene), Quiet());
  plant.Reset("stand");
  HoldFor(&plant, 300);  // the slats settle without blowing up
  const int slat = mj_name2id(plant.model(), mjOBJ_BODY, "terrain_slat_0");
  ASSERT_GT(slat, 0);
  EXPECT_LT(plant.data()->xpos[3 * slat + 2], 0.2);
  EXPECT_GT(plant.data()->xpos[3 * slat + 2], 0.0);
}

TEST(TerrainTest, SeesawTiltsUnderOneFoot) {
  TerrainConfig t;
  t.type = TerrainType::kSeesaw;
  t.seesaw_amplitude_deg = 5.0;
  t.seesaw_frequency_hz = 0.5;
  Scene scene = BuildScene(t, "test_biped.xml", TestModelsDir());
  ASSERT_TRUE(scene.seesaw.has_value());
  EXPECT_NEAR(scene.start_height_offset, t.seesaw_plate_size[2], 1e-12);
  MujocoPlant plant(std::move(scene), Quiet());
  plant.Reset("stand");
  EXPECT_NEAR(plant.ground_truth().p_WB.z(), 0.5262 + t.seesaw_plate_size[2], 1e-9);
  HoldFor(&plant, 500);  // quarter period: full tilt
  const int body = mj_name2id(plant.model(), mjOBJ_BODY, "terrain_seesaw");
  const mjtNum* quat = plant.data()->xquat + 4 * body;
  const double angle = 2.0 * std::atan2(std::abs(quat[2]), quat[0]);
  EXPECT_NEAR(angle, 5.0 * std::numbers::pi / 180.0, 1e-3);
  EXPECT_TRUE(plant.ground_truth().foot_contact[kLeft]);
  EXPECT_TRUE(plant.ground_truth().foot_contact[kRight]);
}

TEST(TerrainTest, EveryTypeNamesItsScene) {
  // the scene model is named after the terrain type, for every value of the name table
  for (const EnumName<TerrainType>& entry : kTerrainTypeNames) {
    TerrainConfig t;
    t.type = entry.value;
    const std::string xml = TerrainSceneXml(t, "r.xml");
    EXPECT_NE(xml.find("model=\"hector_terrain_" + std::string(entry.name) + "\""),
              std::string::npos)
        << entry.name;
  }
}

}  // namespace
}  // namespace hector::sim

#include "hector/sim/terrain.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>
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

/// Deepest penetration [m] (most negative contact distance) among contacts that involve a
/// geom of a loose terrain body (a free body named terrain*); 0 without such contacts.
double DeepestLooseContact(const mjModel* m, const mjData* d) {
  double deepest = 0.0;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    bool loose = false;
    for (const int g : {c.geom1, c.geom2}) {
      const int b = m->geom_bodyid[g];
      loose = loose || (m->body_jntnum[b] > 0 &&
                        std::string(mj_id2name(m, mjOBJ_BODY, b)).rfind("terrain", 0) == 0);
    }
    if (loose) deepest = std::min(deepest, c.dist);
  }
  return deepest;
}

/// Bodies named terrain* with a free joint.
std::vector<int> LooseTerrainBodies(const mjModel* m) {
  std::vector<int> bodies;
  for (int b = 1; b < m->nbody; ++b) {
    const char* name = mj_id2name(m, mjOBJ_BODY, b);
    if (name != nullptr && std::string(name).rfind("terrain", 0) == 0 && m->body_jntnum[b] == 1 &&
        m->jnt_type[m->body_jntadr[b]] == mjJNT_FREE) {
      bodies.push_back(b);
    }
  }
  return bodies;
}

/// Top z [m] of the highest geom of the bodies whose name starts with `prefix`, from the
/// geoms' world AABB (boxes only).
double TopOfBodies(const mjModel* m, const mjData* d, const std::string& prefix) {
  double top = -1.0;
  for (int g = 0; g < m->ngeom; ++g) {
    const char* name = mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[g]);
    if (name == nullptr || std::string(name).rfind(prefix, 0) != 0) continue;
    // half height of a box along W z: sum over its axes of |R_zk| * half size k
    const mjtNum* R = d->geom_xmat + 9 * g;
    const mjtNum* size = m->geom_size + 3 * g;
    const double half = std::abs(R[6]) * size[0] + std::abs(R[7]) * size[1] +
                        std::abs(R[8]) * size[2];
    top = std::max(top, d->geom_xpos[3 * g + 2] + half);
  }
  return top;
}

TEST(TerrainTest, SlatsAreStacksOfLooseBoards) {
  TerrainConfig t;
  t.type = TerrainType::kSlats;
  t.slat_heights = {0.02, 0.04, 0.06};
  EXPECT_EQ(SlatBoardCount(t, 0.02), 1);
  EXPECT_EQ(SlatBoardCount(t, 0.04), 2);
  EXPECT_EQ(SlatBoardCount(t, 0.06), 3);
  EXPECT_EQ(SlatBoardCount(t, 0.005), 1);
  MujocoPlant plant(BuildScene(t, "hector_biped.xml"), Quiet());
  plant.Reset("stand");
  const mjModel* m = plant.model();
  // 1 + 2 + 3 boards, each a free body of wood: 0.15 x 1.2 x 0.02 m at 600 kg/m^3 = 2.16 kg
  EXPECT_EQ(static_cast<int>(LooseTerrainBodies(m).size()), 6);
  const int board = mj_name2id(m, mjOBJ_BODY, "terrain_slat_2_board_2");
  ASSERT_GT(board, 0);
  EXPECT_NEAR(m->body_mass[board], 600.0 * 0.15 * 1.2 * 0.02, 1e-9);
  EXPECT_GE(DeepestLooseContact(m, plant.data()), 0.0);
  HoldFor(&plant, 400);
  for (int i = 0; i < 3; ++i) {
    // the settled stack has the configured height (within the contact softness)
    const std::string prefix = "terrain_slat_" + std::to_string(i) + "_";
    EXPECT_NEAR(TopOfBodies(m, plant.data(), prefix), t.slat_heights[i], 0.002) << i;
  }
  for (int i = 0; i < 3; ++i) {
    // the fall check measures above the floor, never above a loose board
    const double x = t.slats_start_x + i * t.slat_spacing + 0.5 * t.slat_depth;
    EXPECT_NEAR(HeightAt(&plant, x, 0.1), 0.0, 1e-9) << i;
  }
  // an explicit board mass replaces the density
  t.slat_board_mass = 0.5;
  MujocoPlant light(BuildScene(t, "hector_biped.xml"), Quiet());
  const int light_board = mj_name2id(light.model(), mjOBJ_BODY, "terrain_slat_0_board_0");
  EXPECT_NEAR(light.model()->body_mass[light_board], 0.5, 1e-12);
}

// The loose boards' geoms carry terrain.board_solref: a board pressed down with the 16 kg
// robot's weight sinks into the board under it less than half as deep with the static boxes'
// stiffness (0.005 s) as with MuJoCo's default (0.02 s, the default of the key): measured
// 0.34 mm against 0.86 mm for the box on box.
TEST(TerrainTest, LooseBoardsTakeTheirContactStiffness) {
  TerrainConfig t;
  t.type = TerrainType::kSlats;
  t.slat_heights = {0.04};
  t.slats_start_x = 1.0;
  EXPECT_EQ(t.board_solref, Vec2(0.02, 1.0));  // MuJoCo's geom default
  t.board_solref = Vec2(0.005, 1.0);
  const auto pressed_depth = [&](const TerrainConfig& terrain) {
    MujocoPlant plant(BuildScene(terrain, "hector_biped.xml"), Quiet());
    plant.Reset("stand");
    const mjModel* m = plant.model();
    const int top = mj_name2id(m, mjOBJ_BODY, "terrain_slat_0_board_1");
    EXPECT_GT(top, 0);
    if (top <= 0) return 0.0;
    for (int g = 0; g < m->ngeom; ++g) {
      if (m->geom_bodyid[g] != top) continue;
      EXPECT_EQ(m->geom_solref[mjNREF * g], terrain.board_solref[0]);
      EXPECT_EQ(m->geom_solref[mjNREF * g + 1], terrain.board_solref[1]);
    }
    HoldFor(&plant, 400);
    plant.mutable_data()->xfrc_applied[6 * top + 2] = -16.0 * 9.81;  // N, down
    HoldFor(&plant, 600);
    return -DeepestLooseContact(m, plant.data());
  };
  const double stiff = pressed_depth(t);
  EXPECT_LT(stiff, 0.0005);
  TerrainConfig soft = t;
  soft.board_solref = Vec2(0.02, 1.0);
  const double deep = pressed_depth(soft);
  std::printf("board pressed with 157 N sinks %.2f mm (solref 0.005), %.2f mm (0.02)\n",
              1e3 * stiff, 1e3 * deep);
  EXPECT_GT(deep, 2.0 * stiff);
}

TEST(TerrainTest, TerrainHeightIsMeasuredAboveStaticTerrainOnly) {
  // a trunk above a pile of loose slats: the floor height, not the top of the pile
  TerrainConfig t;
  t.type = TerrainType::kRandomSlats;
  t.random_slat_count = 4;
  t.random_x_min = t.random_x_max = 1.5;
  t.random_y_half_width = 0.0;
  MujocoPlant plant(BuildScene(t, "hector_biped.xml"), Quiet());
  plant.Reset("stand");
  // the four slats lie on top of each other at (1.5, 0)
  EXPECT_GT(TopOfBodies(plant.model(), plant.data(), "terrain_slat_"),
            3.5 * t.random_slat_size[2]);
  EXPECT_NEAR(HeightAt(&plant, 1.5, 0.0), 0.0, 1e-9);
  // a trunk above the ramp: the ramp height
  TerrainConfig slope;
  slope.type = TerrainType::kSlope;
  MujocoPlant on_slope(BuildScene(slope, "hector_biped.xml"), Quiet());
  const double tan = std::tan(slope.slope_deg * std::numbers::pi / 180.0);
  EXPECT_NEAR(HeightAt(&on_slope, slope.slope_start_x + 0.5, 0.0), 0.5 * tan, 1e-6);
  // the seesaw plate is terrain: its top surface
  TerrainConfig seesaw;
  seesaw.type = TerrainType::kSeesaw;
  MujocoPlant on_seesaw(BuildScene(seesaw, "hector_biped.xml"), Quiet());
  EXPECT_NEAR(HeightAt(&on_seesaw, 0.0, seesaw.seesaw_foot_y), seesaw.seesaw_plate_size[2],
              1e-9);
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

TEST(TerrainTest, RandomSlatsBuildForEverySeedWithTheRepositoryModels) {
  // models/hector_common.xml has inertiafromgeom="false": the generated slats carry their
  // own inertia, or the scene would not compile (issue #14). Slats in a pile are laid on top
  // of each other: nothing overlaps at the start
  TerrainConfig t;
  for (const TerrainType type : {TerrainType::kRandomSlats, TerrainType::kWetGrass}) {
    t.type = type;
    for (int seed = 0; seed < 50; ++seed) {
      t.random_seed = seed;
      MujocoPlant plant(BuildScene(t, "hector_biped.xml"), Quiet());
      plant.Reset("stand");
      ASSERT_EQ(static_cast<int>(LooseTerrainBodies(plant.model()).size()), t.random_slat_count)
          << "seed " << seed;
      EXPECT_GE(DeepestLooseContact(plant.model(), plant.data()), 0.0) << "seed " << seed;
    }
  }
  // the humanoid form too
  t.random_seed = 7;
  EXPECT_NO_THROW(BuildScene(t, "hector_humanoid.xml"));
}

TEST(TerrainTest, RandomSlatsSettleForEverySeed) {
  // the slats alone under the robot models' compiler settings (inertiafromgeom="false"), on
  // the floor: 1 s of mj_step from the start layout, then at rest, finite, not sunk in
  TerrainConfig t;
  t.type = TerrainType::kRandomSlats;
  const std::string compiler =
      "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n"
      "  <option timestep=\"0.0005\" integrator=\"implicit\" cone=\"elliptic\" impratio=\"10\"/>";
  double worst_speed = 0.0, worst_spin = 0.0, worst_depth = 0.0;
  for (int seed = 0; seed < 50; ++seed) {
    t.random_seed = seed;
    const ModelPtr model = LoadModelWithFiles(TerrainSceneXml(t, "slats only", true, compiler),
                                              "random slats", "", {});
    const mjModel* m = model.get();
    DataPtr data(mj_makeData(m));
    mjData* d = data.get();
    const std::vector<int> slats = LooseTerrainBodies(m);
    ASSERT_EQ(static_cast<int>(slats.size()), t.random_slat_count);
    mj_forward(m, d);
    EXPECT_GE(DeepestLooseContact(m, d), 0.0) << "seed " << seed;
    while (d->time < 1.0) mj_step(m, d);
    for (const int b : slats) {
      const mjtNum* v = d->qvel + m->jnt_dofadr[m->body_jntadr[b]];
      for (int k = 0; k < 6; ++k) ASSERT_TRUE(std::isfinite(v[k])) << "seed " << seed;
      const double speed = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
      const double spin = std::sqrt(v[3] * v[3] + v[4] * v[4] + v[5] * v[5]);
      worst_speed = std::max(worst_speed, speed);
      worst_spin = std::max(worst_spin, spin);
      EXPECT_LT(speed, 0.01) << "seed " << seed << " body " << b;
      EXPECT_LT(spin, 0.2) << "seed " << seed << " body " << b;
      // on the floor or on the pile, inside the slat area
      const double z = d->xpos[3 * b + 2];
      EXPECT_GT(z, 0.0) << "seed " << seed;
      EXPECT_LT(z, 5 * t.random_slat_size[2]) << "seed " << seed;
      EXPECT_GT(d->xpos[3 * b], t.random_x_min - t.random_slat_size[0]) << "seed " << seed;
      EXPECT_LT(d->xpos[3 * b], t.random_x_max + t.random_slat_size[0]) << "seed " << seed;
    }
    worst_depth = std::min(worst_depth, DeepestLooseContact(m, d));
  }
  std::printf("random slats after 1 s, 50 seeds: max speed %.4f m/s, max spin %.4f rad/s, "
              "deepest contact %.2f mm\n",
              worst_speed, worst_spin, -1e3 * worst_depth);
  // settled without sinking into the floor or into each other
  EXPECT_GT(worst_depth, -0.002);
}

TEST(TerrainTest, RandomSlatsStayLoose) {
  // a slat pushed along the floor slides: it is a free body, not welded to the ground
  TerrainConfig t;
  t.type = TerrainType::kRandomSlats;
  t.random_slat_count = 1;
  t.random_x_min = t.random_x_max = 1.5;
  MujocoPlant plant(BuildScene(t, "hector_biped.xml"), Quiet());
  plant.Reset("stand");
  HoldFor(&plant, 100);
  const int slat = mj_name2id(plant.model(), mjOBJ_BODY, "terrain_slat_0");
  ASSERT_GT(slat, 0);
  const Vec3 start(plant.data()->xpos + 3 * slat);
  // 3 N on a 0.3 kg slat is about 1 g, at mu 1 it just slides; 10 N is clearly more
  plant.mutable_data()->xfrc_applied[6 * slat] = 10.0;
  HoldFor(&plant, 200);
  plant.mutable_data()->xfrc_applied[6 * slat] = 0.0;
  const Vec3 end(plant.data()->xpos + 3 * slat);
  EXPECT_GT(end.x() - start.x(), 0.05);
  EXPECT_NEAR(end.z(), start.z(), 0.005);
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

/// Deepest penetration [m] (positive) of the robot's foot geoms into the floor.
double FootSinkage(const MujocoPlant& plant) {
  const mjModel* m = plant.model();
  const mjData* d = plant.data();
  const int floor = mj_name2id(m, mjOBJ_GEOM, "floor");
  double sinkage = 0.0;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    if (c.geom1 != floor && c.geom2 != floor) continue;
    const int other = c.geom1 == floor ? c.geom2 : c.geom1;
    if (m->body_rootid[m->geom_bodyid[other]] != m->body_rootid[plant.trunk_body()]) continue;
    sinkage = std::max(sinkage, -c.dist);
  }
  return sinkage;
}

TEST(TerrainTest, WetGrassIsSlipperySoftGroundWithLooseSlats) {
  TerrainConfig flat;
  flat.friction = 0.4;
  TerrainConfig grass = flat;
  grass.type = TerrainType::kWetGrass;
  MujocoPlant on_floor(BuildScene(flat, "hector_humanoid.xml"), Quiet());
  MujocoPlant on_grass(BuildScene(grass, "hector_humanoid.xml"), Quiet());
  const mjModel* m = on_grass.model();
  const int floor = mj_name2id(m, mjOBJ_GEOM, "floor");
  ASSERT_GE(floor, 0);
  // mu 0.4 for the floor and every robot geom (contact friction is the larger of the two)
  EXPECT_DOUBLE_EQ(m->geom_friction[3 * floor], 0.4);
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->body_rootid[m->geom_bodyid[g]] == m->body_rootid[on_grass.trunk_body()]) {
      EXPECT_LE(m->geom_friction[3 * g], 0.4 + 1e-12);
    }
  }
  EXPECT_DOUBLE_EQ(m->geom_solref[mjNREF * floor], grass.grass_solref[0]);
  EXPECT_EQ(static_cast<int>(LooseTerrainBodies(m).size()), grass.random_slat_count);
  // standing: the feet sink a few mm deeper than on the hard floor
  on_floor.Reset("stand");
  on_grass.Reset("stand");
  HoldFor(&on_floor, 1000);
  HoldFor(&on_grass, 1000);
  const double hard = FootSinkage(on_floor);
  const double soft = FootSinkage(on_grass);
  std::printf("robot %.2f kg: foot sinkage hard floor %.2f mm, wet grass %.2f mm\n",
              on_grass.robot_mass(), 1e3 * hard, 1e3 * soft);
  EXPECT_GT(soft, hard + 0.001);
  EXPECT_LT(soft, 0.01);
  EXPECT_TRUE(on_grass.ground_truth().foot_contact[kLeft]);
  EXPECT_TRUE(on_grass.ground_truth().foot_contact[kRight]);
  // the fall check measures above the floor
  EXPECT_NEAR(on_grass.ground_truth().terrain_height_below, 0.0, 1e-9);
}

TEST(TerrainTest, TerrainFieldEndX) {
  TerrainConfig t;
  EXPECT_FALSE(TerrainFieldEndX(t).has_value());
  t.type = TerrainType::kSeesaw;
  EXPECT_FALSE(TerrainFieldEndX(t).has_value());
  // slope: foot of the down ramp, where the height is back to 0
  t.type = TerrainType::kSlope;
  MujocoPlant slope(BuildScene(t, "test_biped.xml", TestModelsDir()), Quiet());
  ASSERT_TRUE(TerrainFieldEndX(t).has_value());
  const double end = *TerrainFieldEndX(t);
  EXPECT_GT(HeightAt(&slope, end - 0.01, 0.0), 0.0);
  EXPECT_NEAR(HeightAt(&slope, end + 0.01, 0.0), 0.0, 1e-9);
  EXPECT_NEAR(end, 0.8 + 2 * 1.5 * std::cos(18.0 * std::numbers::pi / 180.0) + 1.0, 1e-12);
  // slats: back edge of the last one
  t.type = TerrainType::kSlats;
  EXPECT_NEAR(*TerrainFieldEndX(t), 0.6 + 2 * 0.6 + 0.15, 1e-12);
  t.slat_heights.clear();
  EXPECT_FALSE(TerrainFieldEndX(t).has_value());
  // random slats and wet grass: the area end plus half a slat length
  for (const TerrainType type : {TerrainType::kRandomSlats, TerrainType::kWetGrass}) {
    t.type = type;
    EXPECT_NEAR(*TerrainFieldEndX(t), 3.0 + 0.25, 1e-12);
  }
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

// sim::BuildRobotModel / MeasureCompositeInertia on the project's MJCF and on broken models.
#include "hector/sim/model_loader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "hector/common/error.h"
#include "hector/model/kinematics.h"
#include "hector/sim/mujoco_util.h"

namespace hector::sim {
namespace {

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string ModelsDir() { return std::filesystem::path(ModelPath("x")).parent_path().string(); }

// the humanoid MJCF with the first occurrence of `from` replaced by `to`, loaded via the VFS
// with the included files of models/, then replaced in the included file `include` if given
model::RobotModel BuildEdited(const std::string& include, const std::string& from,
                              const std::string& to) {
  std::string main = ReadFile(ModelPath("hector_humanoid.xml"));
  std::string part = ReadFile(ModelPath(include));
  const size_t at = part.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  part.replace(at, from.size(), to);
  // inline the edited include so the VFS copy of the original does not win
  const std::string tag = "<include file=\"" + include + "\"/>";
  const size_t open = part.find("<mujoco>");
  const size_t close = part.rfind("</mujoco>");
  main.replace(main.find(tag), tag.size(), part.substr(open + 8, close - open - 8));
  ModelPtr m = LoadModelString(main, "edited humanoid", ModelsDir());
  return BuildRobotModel(*m, "edited humanoid");
}

TEST(ModelLoaderTest, ReadsKinematicsAndMergesWeldedBodies) {
  const model::RobotModel robot = LoadRobotModel(ModelPath("hector_humanoid.xml"));
  EXPECT_EQ(robot.name, "hector_humanoid");
  EXPECT_TRUE(robot.has_arms);
  const model::LegChain& left = robot.legs[kLeft];
  EXPECT_EQ(left.links[model::kKnee].joint_name, "left_knee");
  EXPECT_LT((left.links[model::kHipYaw].p_PL - Vec3(0, 0.047, -0.1265)).norm(), 1e-12);
  EXPECT_LT((left.links[model::kKnee].p_PL - Vec3(0, 0, -0.22)).norm(), 1e-12);
  EXPECT_LT((left.links[model::kHipRoll].R_PL - Mat3::Identity()).norm(), 1e-12);
  // hip yaw link 0.224 kg + hip roll motor 0.65; thigh 0.642 + knee and ankle motors
  EXPECT_NEAR(left.links[model::kHipYaw].inertia.mass, 0.224 + 0.65, 1e-12);
  EXPECT_NEAR(left.links[model::kThigh].inertia.mass, 0.642 + 2 * 0.65, 1e-12);
  EXPECT_NEAR(left.links[model::kAnkle].inertia.mass, 0.214, 1e-12);
  EXPECT_NEAR(robot.trunk.mass, 7.244, 1e-12);
  // merged inertia is about the merged CoM: symmetric, positive definite
  const Mat3& I = left.links[model::kThigh].inertia.inertia_C;
  EXPECT_LT((I - I.transpose()).norm(), 1e-15);
  EXPECT_GT(I.eigenvalues().real().minCoeff(), 0.0);
  // velocity limits from the MJCF's <numeric>, torque limits from ctrlrange
  EXPECT_DOUBLE_EQ(left.links[model::kKnee].limits.qd_max, 13.6);
  EXPECT_DOUBLE_EQ(left.links[model::kKnee].limits.tau_max, 51.9);
  EXPECT_DOUBLE_EQ(robot.arms[kRight].links[model::kElbow].limits.tau_max, 33.5);
  EXPECT_NEAR(robot.q_nominal(model::kKnee), -1.25, 1e-12);
}

TEST(ModelLoaderTest, BipedHasNoArms) {
  const model::RobotModel robot = LoadRobotModel(ModelPath("hector_biped.xml"));
  EXPECT_FALSE(robot.has_arms);
  EXPECT_EQ(robot.num_joints(), kLegJointsTotal);
  EXPECT_NEAR(robot.total_mass, 15.4, 1e-9);
}

TEST(ModelLoaderTest, MeasuredInertiaMatchesTheModel) {
  ModelPtr m = LoadModelFile(ModelPath("hector_humanoid.xml"));
  const model::RobotModel robot = BuildRobotModel(*m);
  const MeasuredInertia measured = MeasureCompositeInertia(*m, "stand");
  EXPECT_NEAR(measured.mass, 16.0, 1e-9);
  EXPECT_LT((measured.inertia_B - robot.composite_inertia_B).norm(), 1e-9);
  // at the stand keyframe the trunk is upright: B and W agree
  EXPECT_LT((measured.inertia_W - measured.inertia_B).norm(), 1e-12);
  EXPECT_NEAR(measured.p_WC.z(), robot.nominal_com_height, 1e-6);
  EXPECT_THROW(MeasureCompositeInertia(*m, "no_such_key"), ConfigError);
}

TEST(ModelLoaderTest, MissingJointIsAConfigError) {
  EXPECT_THROW(BuildEdited("hector_legs.xml", "name=\"left_knee\"", "name=\"left_knie\""),
               ConfigError);
}

TEST(ModelLoaderTest, MissingFootSiteIsAConfigError) {
  EXPECT_THROW(
      BuildEdited("hector_legs.xml", "<site name=\"right_foot\"", "<site name=\"right_fut\""),
      ConfigError);
}

TEST(ModelLoaderTest, UnlimitedMotorIsAConfigError) {
  EXPECT_THROW(BuildEdited("hector_leg_actuators.xml",
                           "<motor name=\"left_thigh\" joint=\"left_thigh\" class=\"hector\"/>",
                           "<motor name=\"left_thigh\" joint=\"left_thigh\" class=\"hector\" "
                           "ctrllimited=\"false\"/>"),
               ConfigError);
}

TEST(ModelLoaderTest, EditedGeometryIsPickedUp) {
  // a longer shank in the MJCF shows up in the model: one source of truth
  const model::RobotModel robot = BuildEdited(
      "hector_legs.xml", "<body name=\"left_foot\" pos=\"0 0 -0.22\">",
      "<body name=\"left_foot\" pos=\"0 0 -0.25\">");
  EXPECT_NEAR(robot.legs[kLeft].links[model::kAnkle].p_PL.z(), -0.25, 1e-12);
  EXPECT_NEAR(robot.legs[kRight].links[model::kAnkle].p_PL.z(), -0.22, 1e-12);
}

}  // namespace
}  // namespace hector::sim

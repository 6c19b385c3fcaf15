// sim::BuildRobotModel / MeasureCompositeInertia on the project's MJCF and on broken models.
#include "hector/sim/model_loader.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Eigenvalues>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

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

// one text replacement in an included file of the humanoid MJCF
struct Edit {
  std::string include;  // e.g. "hector_legs.xml"
  std::string from;     // first occurrence replaced
  std::string to;
};

// the humanoid MJCF with the edits applied to copies of models/*.xml in a temporary folder
// (MuJoCo 2.2.2 reads <include> files from disk, next to the main file)
model::RobotModel BuildEdited(const std::vector<Edit>& edits) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("hector_model_loader_test_" +
                                                    std::to_string(::getpid()));
  fs::create_directories(dir);
  for (const auto& entry : fs::directory_iterator(ModelsDir())) {
    if (entry.path().extension() == ".xml") {
      fs::copy_file(entry.path(), dir / entry.path().filename(),
                    fs::copy_options::overwrite_existing);
    }
  }
  for (const Edit& edit : edits) {
    std::string text = ReadFile((dir / edit.include).string());
    const size_t at = text.find(edit.from);
    EXPECT_NE(at, std::string::npos) << edit.from;
    if (at != std::string::npos) text.replace(at, edit.from.size(), edit.to);
    std::ofstream((dir / edit.include).string()) << text;
  }
  struct Cleanup {
    fs::path dir;
    ~Cleanup() { fs::remove_all(dir); }
  } cleanup{dir};
  return LoadRobotModel((dir / "hector_humanoid.xml").string());
}

// the ConfigError key of building the edited humanoid ("<builds>" if it builds)
std::string ErrorKey(const std::vector<Edit>& edits) {
  try {
    BuildEdited(edits);
  } catch (const ConfigError& e) {
    return e.key();
  }
  return "<builds>";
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
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Mat3>(I).eigenvalues().minCoeff(), 0.0);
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
  EXPECT_NEAR(measured.p_WC.z(), robot.nominal_com_height, 5e-4);  // keyframe 0.1 mm into the floor
  EXPECT_THROW(MeasureCompositeInertia(*m, "no_such_key"), ConfigError);
}

TEST(ModelLoaderTest, UneditedModelBuilds) { EXPECT_EQ(ErrorKey({}), "<builds>"); }

TEST(ModelLoaderTest, MissingJointIsAConfigError) {
  // the knee joint renamed together with its motor's reference: valid MJCF, wrong names
  EXPECT_EQ(ErrorKey({{"hector_legs.xml", "joint name=\"left_knee\"", "joint name=\"left_knie\""},
                      {"hector_leg_actuators.xml", "joint=\"left_knee\"", "joint=\"left_knie\""}}),
            "left_knee");
}

TEST(ModelLoaderTest, MissingFootSiteIsAConfigError) {
  EXPECT_EQ(ErrorKey({{"hector_legs.xml", "<site name=\"right_foot\"", "<site name=\"right_fut\""}}),
            "right_foot");
}

TEST(ModelLoaderTest, UnlimitedMotorIsAConfigError) {
  EXPECT_EQ(ErrorKey({{"hector_leg_actuators.xml",
                       "<motor name=\"left_thigh\" joint=\"left_thigh\" class=\"hector\"/>",
                       "<motor name=\"left_thigh\" joint=\"left_thigh\" class=\"hector\" "
                       "ctrllimited=\"false\"/>"}}),
            "left_thigh");
}

TEST(ModelLoaderTest, MissingSpeedLimitIsAConfigError) {
  // the peak joint speeds live in the MJCF only (no built-in fallback)
  EXPECT_EQ(ErrorKey({{"hector_leg_actuators.xml", "name=\"hector_leg_velocity_limit\"",
                       "name=\"hector_leg_speed\""}}),
            "hector_leg_velocity_limit");
  EXPECT_EQ(ErrorKey({{"hector_arm_actuators.xml", "data=\"21.0 21.0 21.0\"", "data=\"21.0 21.0\""}}),
            "hector_arm_velocity_limit");
  EXPECT_EQ(ErrorKey({{"hector_leg_actuators.xml", "data=\"21.0 21.0 21.0 13.6 21.0\"",
                       "data=\"21.0 21.0 21.0 0 21.0\""}}),
            "hector_leg_velocity_limit");
}

TEST(ModelLoaderTest, EditedLimitsArePickedUp) {
  // torque (ctrlrange x gear) and speed limits come from the MJCF: one source of truth
  const model::RobotModel robot = BuildEdited(
      {{"hector_leg_actuators.xml", "data=\"21.0 21.0 21.0 13.6 21.0\"",
        "data=\"21.0 21.0 21.0 12.5 21.0\""},
       {"hector_common.xml", "<motor ctrlrange=\"-51.9 51.9\"/>",
        "<motor ctrlrange=\"-60 60\"/>"}});
  for (int leg = 0; leg < kNumLegs; ++leg) {
    EXPECT_DOUBLE_EQ(robot.legs[leg].links[model::kKnee].limits.qd_max, 12.5);
    EXPECT_DOUBLE_EQ(robot.legs[leg].links[model::kKnee].limits.tau_max, 60.0);
    EXPECT_DOUBLE_EQ(robot.legs[leg].links[model::kThigh].limits.tau_max, 33.5);
  }
}

TEST(ModelLoaderTest, ShiftedJointIsAConfigError) {
  EXPECT_EQ(ErrorKey({{"hector_legs.xml", "<joint name=\"right_ankle\"",
                       "<joint name=\"right_ankle\" pos=\"0 0 0.01\""}}),
            "right_ankle");
}

TEST(ModelLoaderTest, EditedGeometryIsPickedUp) {
  // a longer shank in the MJCF shows up in the model: one source of truth
  const model::RobotModel robot =
      BuildEdited({{"hector_legs.xml", "<body name=\"left_foot\" pos=\"0 0 -0.22\">",
                    "<body name=\"left_foot\" pos=\"0 0 -0.25\">"}});
  EXPECT_NEAR(robot.legs[kLeft].links[model::kAnkle].p_PL.z(), -0.25, 1e-12);
  EXPECT_NEAR(robot.legs[kRight].links[model::kAnkle].p_PL.z(), -0.22, 1e-12);
}

}  // namespace
}  // namespace hector::sim

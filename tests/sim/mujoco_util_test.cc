#include "hector/sim/mujoco_util.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <fstream>
#include <string>

#include "hector/common/error.h"

namespace hector::sim {
namespace {

namespace fs = std::filesystem;

constexpr char kBox[] = R"(<mujoco model="box">
  <worldbody><body name="box"><freejoint/><geom type="box" size="0.1 0.1 0.1"/></body></worldbody>
</mujoco>)";

fs::path FreshDir(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("hector_mujoco_util_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string MessageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(MujocoUtilTest, MjuErrorThrowsInsteadOfWaitingForEnter) {
  InstallMujocoErrorHandlers();
  InstallMujocoErrorHandlers();  // idempotent
  try {
    mju_error_i("made up failure %d", 7);
    FAIL() << "mju_error returned";
  } catch (const MujocoError& e) {
    EXPECT_NE(std::string(e.what()).find("made up failure 7"), std::string::npos) << e.what();
  }
  // a warning is printed, never thrown
  EXPECT_NO_THROW(mju_warning("made up warning"));
}

TEST(MujocoUtilTest, LoadsMjcfText) {
  ModelPtr m = LoadModelString(kBox, "box");
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->nbody, 2);  // world and box
  EXPECT_EQ(m->nq, 7);
}

TEST(MujocoUtilTest, TextIncludesFilesOfItsFolder) {
  const fs::path dir = FreshDir("include");
  std::ofstream(dir / "part.xml") << "<mujoco><worldbody><geom name=\"floor\" type=\"plane\" "
                                     "size=\"1 1 0.1\"/></worldbody></mujoco>";
  const std::string xml = "<mujoco><include file=\"part.xml\"/></mujoco>";
  ModelPtr m = LoadModelString(xml, "with_include", dir.string());
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_GEOM, "floor"), 0);
  // without the folder the include cannot be found: a ConfigError naming the model
  const std::string what = MessageOf([&] { LoadModelString(xml, "with_include"); });
  EXPECT_NE(what.find("with_include"), std::string::npos) << what;
}

TEST(MujocoUtilTest, BadMjcfIsAConfigErrorNamingTheSource) {
  const std::string text = MessageOf([] { LoadModelString("<mujoco><worldbody>", "broken"); });
  EXPECT_EQ(text.rfind("broken: ", 0), 0u) << text;
  const fs::path file = FreshDir("bad") / "bad.xml";
  std::ofstream(file) << "<mujoco><worldbody><geom type=\"nonsense\"/></worldbody></mujoco>";
  const std::string from_file = MessageOf([&] { LoadModelFile(file.string()); });
  EXPECT_NE(from_file.find(file.string()), std::string::npos) << from_file;
  EXPECT_NE(from_file.find("MJCF error"), std::string::npos) << from_file;
}

TEST(MujocoUtilTest, MissingModelFileIsAConfigError) {
  const std::string path = (FreshDir("missing") / "nothing.xml").string();
  const std::string what = MessageOf([&] { LoadModelFile(path); });
  EXPECT_NE(what.find(path), std::string::npos) << what;
  EXPECT_NE(what.find("does not exist"), std::string::npos) << what;
}

TEST(MujocoUtilTest, ModelPathPointsIntoTheRepositoryModels) {
  const fs::path path = ModelPath("hector_humanoid.xml");
  EXPECT_EQ(path.filename(), "hector_humanoid.xml");
  EXPECT_EQ(path.parent_path().filename(), "models");
  ASSERT_TRUE(fs::exists(path)) << path;
  ModelPtr m = LoadModelFile(path.string());
  EXPECT_GT(m->nu, 0);
}

}  // namespace
}  // namespace hector::sim

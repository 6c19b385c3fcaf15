#include "hector/sim/mujoco_util.h"

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>

#include "hector/common/error.h"

namespace hector::sim {
namespace {

void ErrorCallback(const char* msg) { throw MujocoError(std::string("MuJoCo error: ") + msg); }

void WarningCallback(const char* msg) { std::fprintf(stderr, "MuJoCo warning: %s\n", msg); }

}  // namespace

void InstallMujocoErrorHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = ErrorCallback;
    mju_user_warning = WarningCallback;
  });
}

ModelPtr LoadModelFile(const std::string& path) {
  InstallMujocoErrorHandlers();
  if (!std::filesystem::exists(path)) {
    throw ConfigError(path, 0, "", "model file does not exist");
  }
  char error[1024] = "";
  mjModel* m = nullptr;
  try {
    m = mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
  } catch (const MujocoError& e) {
    throw ConfigError(path, 0, "", e.what());
  }
  if (m == nullptr) throw ConfigError(path, 0, "", std::string("MJCF error: ") + error);
  return ModelPtr(m);
}

ModelPtr LoadModelString(const std::string& xml, const std::string& name,
                         const std::string& dir) {
  InstallMujocoErrorHandlers();
  // 2.2.2 has no mjSpec: write the text into a VFS together with the files of `dir` that it
  // may include (SPEC section 13).
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  const std::string main_name = "hector_generated_model.xml";
  mj_makeEmptyFileVFS(&vfs, main_name.c_str(), static_cast<int>(xml.size()));
  const int idx = mj_findFileVFS(&vfs, main_name.c_str());
  std::memcpy(vfs.filedata[idx], xml.data(), xml.size());
  if (!dir.empty() && std::filesystem::is_directory(dir)) {
    // 2.2.2 reads `filename` as a path of its own (its `directory` argument does not locate the
    // file) and names the VFS entry by the file name alone: add each file by its full path
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
      if (!entry.is_regular_file()) continue;
      if (mj_addFileVFS(&vfs, "", entry.path().c_str()) != 0) {
        mj_deleteVFS(&vfs);
        throw ConfigError(name, 0, "", "cannot add " + entry.path().string() + " to the VFS");
      }
    }
  }
  char error[1024] = "";
  mjModel* m = nullptr;
  try {
    m = mj_loadXML(main_name.c_str(), &vfs, error, sizeof(error));
  } catch (const MujocoError& e) {
    mj_deleteVFS(&vfs);
    throw ConfigError(name, 0, "", e.what());
  }
  mj_deleteVFS(&vfs);
  if (m == nullptr) throw ConfigError(name, 0, "", std::string("MJCF error: ") + error);
  return ModelPtr(m);
}

std::string ModelPath(const std::string& file_name) {
  return (std::filesystem::path(HECTOR_SOURCE_DIR) / "models" / file_name).string();
}

}  // namespace hector::sim

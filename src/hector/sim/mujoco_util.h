// MuJoCo helpers (the only folder besides viewer/ that includes mujoco.h).
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>

namespace hector::sim {

/// Installs mju_user_error / mju_user_warning so that a MuJoCo error throws
/// hector::sim::MujocoError instead of waiting for Enter (2.2.2 default, SPEC section 13),
/// and warnings are counted and printed once. Idempotent; call before loading any model.
void InstallMujocoErrorHandlers();

/// Thrown from the error callback. After it, reset the mjData before using it again.
class MujocoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

/// Loads an MJCF file; a parse error becomes hector::ConfigError naming the file.
ModelPtr LoadModelFile(const std::string& path);
/// Loads MJCF text (through a virtual file system, so <include> of the files directly in `dir`
/// works when dir is given; MuJoCo 2.2.2's VFS knows files by name only, not subfolders).
/// Errors become ConfigError naming `name`.
ModelPtr LoadModelString(const std::string& xml, const std::string& name,
                         const std::string& dir = "");

/// Absolute path of a file in the repository's models/ folder.
std::string ModelPath(const std::string& file_name);

}  // namespace hector::sim

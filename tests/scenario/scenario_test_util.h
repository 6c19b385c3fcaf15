// Small scenario files for the runner and suite tests: the baseline PD stand controller on the
// repository's humanoid, a fraction of a second long.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace hector::scenario::test {

/// A fresh, empty folder under the test temp dir.
inline std::filesystem::path FreshDir(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::path(::testing::TempDir()) / ("hector_scenario_test_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// Writes a stand_pd-like scenario named `name` of `duration_s` to dir/file and returns the
/// path; `extra` is appended as YAML (e.g. a pass: section).
inline std::string WriteStandScenario(const std::filesystem::path& dir, const std::string& file,
                                      const std::string& name, double duration_s,
                                      const std::string& extra = "") {
  const std::filesystem::path path = dir / file;
  std::ofstream(path) << "name: " << name << "\n"
                      << "description: PD stand, short\n"
                      << "robot: humanoid\n"
                      << "use_fixture: true\n"
                      << "duration_s: " << duration_s << "\n"
                      << extra;
  return path.string();
}

/// The whole text of a file ("" when it cannot be read).
inline std::string ReadFile(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace hector::scenario::test

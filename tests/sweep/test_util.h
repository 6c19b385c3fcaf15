// Helpers of the sweep tests: temporary folders, sweep files written on the fly, a fake worker.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

namespace hector::sweep::test {

/// A fresh folder under the system temp dir, removed by the destructor.
class TempDir {
 public:
  explicit TempDir(const std::string& name)
      : path_(std::filesystem::temp_directory_path() /
              (name + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::filesystem::path& path() const { return path_; }
  /// Writes text to path()/name and returns the file's path.
  std::string Write(const std::string& name, const std::string& text) const {
    const std::filesystem::path file = path_ / name;
    std::ofstream(file) << text;
    return file.string();
  }

 private:
  std::filesystem::path path_;
};

/// The repository's scenario file `name` (scenarios/NAME).
inline std::string ScenarioPath(const std::string& name) {
  return std::string(HECTOR_SOURCE_DIR) + "/scenarios/" + name;
}

/// A fake `hector run` for the runner tests: reads --out DIR (DIR ends in trial_K); trial 1
/// hangs, trial 2 dies by SIGSEGV, trial 3 exits 1 without metrics, every other trial writes
/// a metrics.json that fails when K % 4 == 0 (criterion max_recovery_error).
inline constexpr char kFakeWorker[] = R"(#!/bin/sh
out=""
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out="$2"; shift 2 ;;
    *) shift ;;
  esac
done
k="${out##*trial_}"
case "$k" in
  1) sleep 30 ;;
  2) kill -SEGV $$ ;;
  3) echo "setup failed" >&2; exit 1 ;;
esac
passed=true
if [ $((k % 4)) -eq 0 ]; then passed=false; fi
cat > "$out/metrics.json" <<JSON
{"passed": $passed, "error": false, "interrupted": false,
 "metrics": {"duration_s": 1.5, "fell": false, "fall_time_s": null},
 "criteria": [{"name": "max_recovery_error", "value": 0.$k, "threshold": 0.02, "passed": $passed}]}
JSON
exit 0
)";

}  // namespace hector::sweep::test

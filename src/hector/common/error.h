// Error mechanisms (STYLE.md section 7): ConfigError for bad user input (exit code 2),
// HECTOR_DEMAND for always-on invariants, HECTOR_ASSERT for debug-only hot-path checks.
#pragma once

#include <stdexcept>
#include <string>

namespace hector {

/// Bad user input (YAML, MJCF, CLI, data files). The message names the file, the line (0 when
/// unknown), the key and the reason, e.g. "scenarios/walk.yaml:12: key 'mpc.horizon': must be
/// in [1, 100], got 500".
class ConfigError : public std::runtime_error {
 public:
  ConfigError(std::string file, int line, std::string key, std::string reason);
  /// Free-form message when there is no file/key context (still a user-input error).
  explicit ConfigError(const std::string& message);

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& key() const { return key_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string file_;
  int line_ = 0;
  std::string key_;
  std::string reason_;
};

/// A broken invariant: a bug in the program, not in the input.
class InvariantError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

[[noreturn]] void DemandFailed(const char* condition, const char* file, int line);

}  // namespace hector

/// Always-on invariant check (DR DRAKE_DEMAND). Never use for user input.
#define HECTOR_DEMAND(cond)                                 \
  do {                                                      \
    if (!(cond)) ::hector::DemandFailed(#cond, __FILE__, __LINE__); \
  } while (0)

/// Debug-only check for hot paths (sizes, indices).
#ifdef NDEBUG
#define HECTOR_ASSERT(cond) \
  do {                      \
  } while (0)
#else
#define HECTOR_ASSERT(cond) HECTOR_DEMAND(cond)
#endif

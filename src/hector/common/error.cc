#include "hector/common/error.h"

#include <sstream>

namespace hector {
namespace {

std::string Format(const std::string& file, int line, const std::string& key,
                   const std::string& reason) {
  std::ostringstream os;
  if (!file.empty()) {
    os << file;
    if (line > 0) os << ":" << line;
    os << ": ";
  }
  if (!key.empty()) os << "key '" << key << "': ";
  os << reason;
  return os.str();
}

}  // namespace

ConfigError::ConfigError(std::string file, int line, std::string key, std::string reason)
    : std::runtime_error(Format(file, line, key, reason)),
      file_(std::move(file)),
      line_(line),
      key_(std::move(key)),
      reason_(std::move(reason)) {}

ConfigError::ConfigError(const std::string& message)
    : std::runtime_error(message), reason_(message) {}

void DemandFailed(const char* condition, const char* file, int line) {
  std::ostringstream os;
  os << "HECTOR_DEMAND failed: " << condition << " at " << file << ":" << line;
  throw InvariantError(os.str());
}

}  // namespace hector

// Helpers for the closed-loop tests that run the repository's scenario files.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "hector/scenario/closed_loop.h"
#include "hector/scenario/runner.h"

namespace hector::scenario::test {

/// The repository's scenarios/<scenario> with `--set`-style overrides.
inline RunConfig LoadRepoScenario(const std::string& scenario,
                                  const std::vector<std::string>& overrides = {}) {
  LoadOptions options;
  options.overrides = overrides;
  return LoadRunConfig(std::string(HECTOR_SOURCE_DIR) + "/scenarios/" + scenario, options);
}

/// Steps the loop to the scenario's duration; false if it stopped before.
inline bool RunToEnd(ClosedLoop* loop) {
  const auto ticks = static_cast<std::int64_t>(
      std::llround(loop->config().scenario.duration_s / loop->dt()));
  while (loop->tick() < ticks) {
    if (!loop->Step().ok) return false;
  }
  return true;
}

}  // namespace hector::scenario::test

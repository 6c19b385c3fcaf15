// Timed command script of a scenario (SPEC section 10): the command at time t, held from each
// entry's t until the next, or blended linearly over the entry's ramp_s.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "hector/gait/gait_scheduler.h"

#include "hector/scenario/scenario_config.h"

namespace hector::scenario {

/// The operator command at one instant (yaw frame Y velocities, SI units).
struct Command {
  double vx = 0.0;        // m/s
  double vy = 0.0;        // m/s
  double yaw_rate = 0.0;  // rad/s
  double height = 0.0;    // m, 0 = nominal
  std::optional<gait::GaitId> gait;  // gait of the latest entry that names one (none: none did)
};

/// Command at time t [s]. `entries` must be sorted by t (checked by ValidateCommandScript).
/// No allocation.
Command CommandAt(const std::vector<CommandEntry>& entries, double t);

/// Throws ConfigError(file, 0, "control.commands", ...) if entries are not sorted by t.
void ValidateCommandScript(const std::vector<CommandEntry>& entries, const std::string& file);

}  // namespace hector::scenario

// Timed command script of a scenario (SPEC section 10): the command at time t, held from each
// entry's t until the next, or blended linearly over the entry's ramp_s. Hand targets (the
// entries' `hands`, trunk frame B) are blended over ramp_s with a quintic (zero velocity and
// acceleration at both ends), so p_BE_des is smooth and v_BE_des is its exact derivative.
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

/// Hand target of one arm at one instant, in the trunk frame B.
struct HandTarget {
  bool scripted = false;      // some entry at or before t names this hand (else: nominal)
  Vec3 p_BE = Vec3::Zero();   // m, hand position target
  Vec3 v_BE = Vec3::Zero();   // m/s, its time derivative (feed-forward velocity)
};

/// Quintic blend s(u) = 10u^3 - 15u^4 + 6u^5 of u in [0, 1] (clamped) and ds/du.
void QuinticBlend(double u, double* s, double* ds_du);

/// Target of hand `arm` (kLeft / kRight) at time t [s]: the entries naming it, in order, each
/// moving the target from its value at the entry's t to the entry's position over ramp_s.
/// p_nominal_B is the target before the first such entry. No allocation.
HandTarget HandTargetAt(const std::vector<CommandEntry>& entries, int arm,
                        const Vec3& p_nominal_B, double t);

/// Command at time t [s]. `entries` must be sorted by t (checked by ValidateCommandScript).
/// No allocation.
Command CommandAt(const std::vector<CommandEntry>& entries, double t);

/// Throws ConfigError(file, 0, "control.commands", ...) if entries are not sorted by t.
void ValidateCommandScript(const std::vector<CommandEntry>& entries, const std::string& file);

}  // namespace hector::scenario

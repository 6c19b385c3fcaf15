// The scenario's payloads[] entries (scenario_config.h) checked and turned into the plant's
// payload bodies (sim/payload.h).
#pragma once

#include <string>
#include <vector>

#include "hector/gait/load_schedule.h"
#include "hector/scenario/scenario_config.h"
#include "hector/sim/payload.h"

namespace hector::scenario {

/// Checks what the per-field ranges cannot: each entry's t_drop after its t_pick, entries in
/// time order without overlap (one payload held at a time), each mass_profile sorted by t with
/// positive masses. Throws ConfigError naming `file` and the key.
void ValidatePayloads(const std::vector<PayloadConfig>& payloads, const std::string& file);

/// The plant's payload bodies of the entries.
std::vector<sim::PayloadSpec> PayloadSpecs(const std::vector<PayloadConfig>& payloads);

/// The controller's load schedule of the entries (validated, in time order): pick and drop
/// times, mass and mass profile, and where the payload sits: on a robot with arms the plant
/// holds its centre at the hands' midpoint (sim/payload.h), so the offset from there is 0; a
/// robot without arms has it strapped at r_o from the trunk origin.
gait::LoadSchedule LoadScheduleOf(const std::vector<PayloadConfig>& payloads, bool has_arms);

}  // namespace hector::scenario

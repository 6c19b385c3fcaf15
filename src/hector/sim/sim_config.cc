#include "hector/sim/sim_config.h"

#include <cmath>
#include <string>

#include "hector/common/error.h"

namespace hector::sim {

int SubstepsPerTick(const SimConfig& config, double model_timestep) {
  const double dt = config.timestep > 0.0 ? config.timestep : model_timestep;
  return static_cast<int>(std::lround(config.control_period / dt));
}

void ValidateSimConfig(const SimConfig& config, double model_timestep) {
  const double dt = config.timestep > 0.0 ? config.timestep : model_timestep;
  if (!(dt > 0.0) || dt > 1e-3 + 1e-12) {
    throw ConfigError("sim", 0, "sim.timestep",
                      "physics timestep must be in (0, 1 ms], got " + std::to_string(dt));
  }
  const int n = SubstepsPerTick(config, model_timestep);
  if (n < 1 || std::abs(n * dt - config.control_period) > 1e-9) {
    throw ConfigError("sim", 0, "sim.control_period",
                      "control period " + std::to_string(config.control_period) +
                          " s is not a whole multiple of the timestep " + std::to_string(dt) +
                          " s");
  }
}

}  // namespace hector::sim

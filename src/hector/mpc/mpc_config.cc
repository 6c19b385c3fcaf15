#include "hector/mpc/mpc_config.h"

#include <cstdio>

#include "hector/common/error.h"
#include "hector/gait/contact_schedule.h"

namespace hector::mpc {

namespace {
std::string Format(const char* what, double model, double config) {
  char buf[160];
  std::snprintf(buf, sizeof(buf), "mpc: %s overridden by config: %.6g (robot model %.6g)", what,
                config, model);
  return buf;
}
}  // namespace

std::vector<std::string> ResolveSrbdParams(const SrbdParams& model, const MpcConfig& config,
                                           SrbdParams* out) {
  std::vector<std::string> warnings;
  *out = model;
  if (config.mass_override > 0.0) {
    warnings.push_back(Format("mass [kg]", model.mass, config.mass_override));
    out->mass = config.mass_override;
  }
  if (config.inertia_override.minCoeff() > 0.0) {
    const char* names[3] = {"inertia Ixx [kg m^2]", "inertia Iyy [kg m^2]",
                            "inertia Izz [kg m^2]"};
    for (int i = 0; i < 3; ++i)
      warnings.push_back(Format(names[i], model.inertia_B(i, i), config.inertia_override[i]));
    out->inertia_B = config.inertia_override.asDiagonal();
  } else if (config.inertia_override.maxCoeff() > 0.0) {
    throw ConfigError("", 0, "mpc.inertia_override", "all three entries must be > 0, or all 0");
  }
  if (config.toe_length > 0.0) {
    if (config.toe_length != model.toe_length)
      warnings.push_back(Format("toe length l_t [m]", model.toe_length, config.toe_length));
    out->toe_length = config.toe_length;
  }
  if (config.heel_length > 0.0) {
    if (config.heel_length != model.heel_length)
      warnings.push_back(Format("heel length l_h [m]", model.heel_length, config.heel_length));
    out->heel_length = config.heel_length;
  }
  return warnings;
}

void ValidateMpcConfig(const MpcConfig& c) {
  if (c.horizon < 1 || c.horizon > gait::kMaxHorizon)
    throw ConfigError("", 0, "mpc.horizon", "must be in [1, " +
                                                std::to_string(gait::kMaxHorizon) + "]");
  if (!(c.dt > 0.0)) throw ConfigError("", 0, "mpc.dt", "must be > 0");
  if (c.f_min < 0.0 || c.f_min > c.f_max)
    throw ConfigError("", 0, "mpc.f_min", "must satisfy 0 <= f_min <= f_max");
  if (c.r_weights.minCoeff() <= 0.0)
    throw ConfigError("", 0, "mpc.r_weights", "every entry must be > 0 (R must be PD)");
  if (c.q_weights.head<12>().minCoeff() < 0.0)
    throw ConfigError("", 0, "mpc.q_weights", "entries must be >= 0");
}

}  // namespace hector::mpc

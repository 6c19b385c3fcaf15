#include "hector/scenario/payloads.h"

#include "hector/common/error.h"

namespace hector::scenario {
namespace {

std::string Key(std::size_t i, const std::string& field) {
  return "payloads[" + std::to_string(i) + "]." + field;
}

}  // namespace

void ValidatePayloads(const std::vector<PayloadConfig>& payloads, const std::string& file) {
  for (std::size_t i = 0; i < payloads.size(); ++i) {
    const PayloadConfig& p = payloads[i];
    if (p.t_drop <= p.t_pick) {
      throw ConfigError(file, 0, Key(i, "t_drop"),
                        "must come after t_pick (" + std::to_string(p.t_drop) + " <= " +
                            std::to_string(p.t_pick) + ")");
    }
    if (i > 0 && p.t_pick < payloads[i - 1].t_drop) {
      throw ConfigError(file, 0, Key(i, "t_pick"),
                        "payloads must be in time order without overlap: picked at " +
                            std::to_string(p.t_pick) + " before payloads[" +
                            std::to_string(i - 1) + "] is dropped at " +
                            std::to_string(payloads[i - 1].t_drop));
    }
    for (std::size_t k = 0; k < p.mass_profile.size(); ++k) {
      if (p.mass_profile[k].y() <= 0.0) {
        throw ConfigError(file, 0, Key(i, "mass_profile[" + std::to_string(k) + "]"),
                          "masses must be positive");
      }
      if (k > 0 && p.mass_profile[k].x() < p.mass_profile[k - 1].x()) {
        throw ConfigError(file, 0, Key(i, "mass_profile[" + std::to_string(k) + "]"),
                          "breakpoints must be sorted by t");
      }
    }
  }
}

std::vector<sim::PayloadSpec> PayloadSpecs(const std::vector<PayloadConfig>& payloads) {
  std::vector<sim::PayloadSpec> specs;
  for (const PayloadConfig& p : payloads) {
    sim::PayloadSpec s;
    s.shape = p.shape;
    s.size = p.size;
    s.mass = p.mass_profile.empty() ? p.mass : p.mass_profile.front().y();
    s.p0_W = p.position;
    s.t_pick = p.t_pick;
    s.t_drop = p.t_drop;
    s.trunk_offset_B = p.r_o;
    for (const Vec2& b : p.mass_profile) s.mass_profile.emplace_back(b.x(), b.y());
    specs.push_back(std::move(s));
  }
  return specs;
}

gait::LoadSchedule LoadScheduleOf(const std::vector<PayloadConfig>& payloads, bool has_arms) {
  gait::LoadSchedule schedule;
  for (const PayloadConfig& p : payloads) {
    gait::LoadEntry e;
    e.pick_time = p.t_pick;
    e.drop_time = p.t_drop;
    e.mass = p.mass_profile.empty() ? p.mass : p.mass_profile.front().y();
    e.num_breakpoints = static_cast<int>(p.mass_profile.size());
    if (e.num_breakpoints > gait::kMaxMassBreakpoints) {
      throw ConfigError("", 0, "payloads[].mass_profile",
                        "more than " + std::to_string(gait::kMaxMassBreakpoints) +
                            " breakpoints");
    }
    for (int k = 0; k < e.num_breakpoints; ++k) e.mass_profile[k] = p.mass_profile[k];
    e.offset_B = has_arms ? Vec3::Zero() : p.r_o;
    schedule.Add(e);
  }
  return schedule;
}

}  // namespace hector::scenario

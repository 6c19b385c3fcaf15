#include "hector/gait/load_schedule.h"

#include <string>

#include "hector/common/error.h"

namespace hector::gait {

double LoadEntry::MassAt(double t) const {
  if (num_breakpoints == 0) return mass;
  const Vec2* prof = mass_profile.data();
  if (t <= prof[0].x()) return prof[0].y();
  for (int k = 1; k < num_breakpoints; ++k) {
    if (t <= prof[k].x()) {
      const double t0 = prof[k - 1].x(), t1 = prof[k].x();
      const double a = t1 > t0 ? (t - t0) / (t1 - t0) : 1.0;
      return prof[k - 1].y() + a * (prof[k].y() - prof[k - 1].y());
    }
  }
  return prof[num_breakpoints - 1].y();
}

void LoadSchedule::Add(const LoadEntry& e) {
  const std::string key = "payloads[" + std::to_string(num_entries_) + "]";
  if (num_entries_ == kMaxLoadEntries) {
    throw ConfigError("", 0, key, "more than " + std::to_string(kMaxLoadEntries) + " payloads");
  }
  if (!(e.drop_time > e.pick_time)) throw ConfigError("", 0, key, "t_drop must follow t_pick");
  if (num_entries_ > 0 && e.pick_time < entries_[num_entries_ - 1].drop_time) {
    throw ConfigError("", 0, key, "picked before the previous payload is dropped");
  }
  if (e.num_breakpoints < 0 || e.num_breakpoints > kMaxMassBreakpoints) {
    throw ConfigError("", 0, key + ".mass_profile",
                      "more than " + std::to_string(kMaxMassBreakpoints) + " breakpoints");
  }
  for (int k = 1; k < e.num_breakpoints; ++k) {
    if (e.mass_profile[k].x() < e.mass_profile[k - 1].x()) {
      throw ConfigError("", 0, key + ".mass_profile", "breakpoints must be sorted by t");
    }
  }
  entries_[num_entries_++] = e;
}

int LoadSchedule::EntryAt(double t) const {
  for (int i = 0; i < num_entries_; ++i) {
    if (entries_[i].Held(t)) return i;
  }
  return -1;
}

double LoadSchedule::MassAt(double t) const {
  const int i = EntryAt(t);
  return i >= 0 ? entries_[i].MassAt(t) : 0.0;
}

void LoadSchedule::FillHorizon(double t, double dt, int steps, HorizonSchedule* out) const {
  HECTOR_DEMAND(steps >= 0 && steps <= kMaxHorizon);
  for (int k = 0; k < steps; ++k) {
    // sample at the start of step k (a tiny offset keeps exact boundaries deterministic)
    const double tk = t + k * dt + 1e-9;
    const int i = EntryAt(tk);
    out->sigma_o[k] = i >= 0 ? 1 : 0;
    out->m_o[k] = i >= 0 ? entries_[i].MassAt(tk) : 0.0;
  }
}

}  // namespace hector::gait

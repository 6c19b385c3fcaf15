// Load schedule over the MPC horizon (SPEC sections 4 and 8; issue #15 item 3): every
// payload entry of a scenario in time order, each held for pick_time <= t < drop_time with a
// mass that may vary while held (a container being filled: (t, m_o) breakpoints, linear in
// between, flat outside them). The MPC samples it at the start of each horizon step:
// sigma_o[k] = 1 and m_o[k] = the mass while a payload is held during [t + k dt, ...), so a
// pick, a drop or a mass change inside the horizon is anticipated. Fixed capacity, no heap.
#pragma once

#include <array>
#include <limits>

#include "hector/common/types.h"
#include "hector/gait/contact_schedule.h"

namespace hector::gait {

/// Most payload entries a LoadSchedule holds.
inline constexpr int kMaxLoadEntries = 16;
/// Most mass-profile breakpoints per entry.
inline constexpr int kMaxMassBreakpoints = 32;

/// One payload held from pick_time to drop_time.
struct LoadEntry {
  double pick_time = std::numeric_limits<double>::infinity();  // s
  double drop_time = std::numeric_limits<double>::infinity();  // s
  double mass = 0.0;            // m_o [kg] without a profile
  int num_breakpoints = 0;      // entries of mass_profile in use (0: constant mass)
  std::array<Vec2, kMaxMassBreakpoints> mass_profile{};  // (t [s], m_o [kg]), sorted by t
  // m, B: payload CoM from the hands' midpoint (a robot with arms) or from the trunk origin
  // (a robot without arms, where it is strapped on)
  Vec3 offset_B = Vec3::Zero();

  /// Whether the entry is held at time t.
  bool Held(double t) const { return t >= pick_time && t < drop_time; }
  /// Mass [kg] at time t (profile interpolated, flat outside its breakpoints), held or not.
  double MassAt(double t) const;
};

/// The payload entries of a run in time order (see the file comment).
class LoadSchedule {
 public:
  /// Appends an entry. Throws ConfigError when full, when drop_time <= pick_time, when it
  /// starts before the previous entry's drop, or when its profile is unsorted or too long.
  void Add(const LoadEntry& entry);
  int size() const { return num_entries_; }
  const LoadEntry& entry(int i) const { return entries_[i]; }

  /// Index of the entry held at time t, or -1.
  int EntryAt(double t) const;
  /// sigma_o(t).
  bool Held(double t) const { return EntryAt(t) >= 0; }
  /// Mass [kg] held at time t (0 when none).
  double MassAt(double t) const;
  /// Fills out->sigma_o[k] and out->m_o[k] at t + k dt for k < steps (<= kMaxHorizon).
  void FillHorizon(double t, double dt, int steps, HorizonSchedule* out) const;

 private:
  std::array<LoadEntry, kMaxLoadEntries> entries_{};
  int num_entries_ = 0;
};

}  // namespace hector::gait

#include "hector/gait/gait_scheduler.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "hector/common/error.h"

namespace hector::gait {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// start times are shifted by this much so that the event at the switch time (liftoff or
// touchdown) is already on the new side of the phase boundary despite rounding
constexpr double kPhaseEpsilon = 1e-9;  // s

double Frac(double x) { return x - std::floor(x); }

}  // namespace

const char* GaitName(GaitId id) {
  // the table's names are string literals, so data() is null-terminated
  const std::string_view name = EnumToName(id);
  return name.empty() ? "unknown" : name.data();
}

std::optional<GaitId> GaitIdFromName(std::string_view name) { return EnumFromName<GaitId>(name); }

const GaitConfig& GaitLibrary::Get(GaitId id) const {
  switch (id) {
    case GaitId::kStanding:
      return standing;
    case GaitId::kWalk:
      return walk;
    case GaitId::kStepInPlace:
      return step_in_place;
  }
  return standing;
}

void GaitLibrary::Validate() const {
  const std::string file = "gaits";
  if (!standing.standing) throw ConfigError(file, 0, "standing.standing", "must be true");
  if (!(min_period > 0.0 && min_period <= max_period)) {
    throw ConfigError(file, 0, "min_period", "must be positive and <= max_period");
  }
  for (GaitId id : {GaitId::kWalk, GaitId::kStepInPlace}) {
    const GaitConfig& g = Get(id);
    const std::string name = GaitName(id);
    if (g.standing) throw ConfigError(file, 0, name + ".standing", "must be false");
    if (g.period < min_period || g.period > max_period) {
      throw ConfigError(file, 0, name + ".period",
                        "must be in [" + std::to_string(min_period) + ", " +
                            std::to_string(max_period) + "], got " + std::to_string(g.period));
    }
    if (!(g.duty > 0.0 && g.duty < 1.0)) {
      throw ConfigError(file, 0, name + ".duty", "must be in (0, 1) for a walking gait");
    }
    // at the first liftoff of either leg, the other leg must be in stance
    for (int first = 0; first < kNumLegs; ++first) {
      const int other = 1 - first;
      const double phase_other =
          Frac(g.duty - g.phase_offset[first] + g.phase_offset[other] + 1e-12);
      if (phase_other >= g.duty) {
        throw ConfigError(file, 0, name + ".phase_offset",
                          "leaves no leg in stance at the first liftoff");
      }
    }
  }
  if (first_swing_leg != kLeft && first_swing_leg != kRight) {
    throw ConfigError(file, 0, "first_swing_leg", "must be 0 (left) or 1 (right)");
  }
  if (start_delay < 0.0) throw ConfigError(file, 0, "start_delay", "must be >= 0");
}

void GaitScheduler::Setup(const GaitLibrary& library, double t) {
  library.Validate();
  library_ = library;
  current_ = GaitId::kStanding;
  current_schedule_.SetGait(library_.standing, t);
  pending_.reset();
  switch_time_ = t;
  last_walking_ = GaitId::kWalk;
}

bool GaitScheduler::RequestGait(std::string_view name, double t) {
  const std::optional<GaitId> id = GaitIdFromName(name);
  if (!id) return false;
  RequestGait(*id, t);
  return true;
}

void GaitScheduler::RequestGait(GaitId id, double t, int first_swing_leg) {
  Update(t);
  // repeated requests keep the switch already planned
  if (pending_ && *pending_ == id) return;
  pending_.reset();
  if (id == current_) return;
  const GaitConfig& next = library_.Get(id);
  const ContactSchedule& now = current_schedule_;
  if (now.gait().standing) {
    // standing -> walking: the first swing leg lifts off at t_s
    const int first = first_swing_leg < 0 ? library_.first_swing_leg : first_swing_leg;
    HECTOR_DEMAND(first == kLeft || first == kRight);
    const double ts = t + library_.start_delay;
    const double start =
        ts - (next.duty - next.phase_offset[first]) * next.period - kPhaseEpsilon;
    pending_schedule_.SetGait(next, start);
    switch_time_ = ts;
    pending_ = id;
    return;
  }
  // walking -> standing or another walking gait: at the next touchdown of any leg
  double ts = kInf;
  int touchdown_leg = kLeft;
  bool all_down = true;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    double td = 0.0;
    if (now.InContact(leg, t)) {
      td = now.TimeToLiftoff(leg, t) + now.SwingDuration();
    } else {
      td = now.TimeToTouchdown(leg, t);
      all_down = false;
    }
    if (t + td < ts) {
      ts = t + td;
      touchdown_leg = leg;
    }
  }
  if (next.standing) {
    // both feet down now (double support): stop at once
    if (all_down) ts = t;
    pending_schedule_.SetGait(next, ts);
  } else {
    // touchdown_leg's stance starts at t_s in the new schedule
    const double start = ts + next.phase_offset[touchdown_leg] * next.period - kPhaseEpsilon;
    pending_schedule_.SetGait(next, start);
  }
  switch_time_ = ts;
  pending_ = id;
}

void GaitScheduler::Update(double t) {
  if (pending_ && t >= switch_time_) {
    current_ = *pending_;
    current_schedule_ = pending_schedule_;
    if (current_ != GaitId::kStanding) last_walking_ = current_;
    pending_.reset();
  }
}

GaitId GaitScheduler::GaitAt(double t) const {
  if (pending_ && t >= switch_time_) return *pending_;
  return current_;
}

const ContactSchedule& GaitScheduler::ScheduleAt(double t) const {
  if (pending_ && t >= switch_time_) return pending_schedule_;
  return current_schedule_;
}

const GaitConfig& GaitScheduler::DurationGait(double t) const {
  const ContactSchedule& s = ScheduleAt(t);
  if (!s.gait().standing) return s.gait();
  if (pending_ && *pending_ != GaitId::kStanding) return pending_schedule_.gait();
  return library_.Get(last_walking_);
}

LegPhase GaitScheduler::PhaseOf(int leg, double t) const {
  HECTOR_ASSERT(leg == kLeft || leg == kRight);
  LegPhase p;
  const ContactSchedule& s = ScheduleAt(t);
  const GaitConfig& d = DurationGait(t);
  p.stance_duration = d.duty * d.period;
  p.swing_duration = (1.0 - d.duty) * d.period;
  const bool pending_ahead = pending_ && t < switch_time_;
  if (s.gait().standing) {
    p.contact = true;
    p.time_to_liftoff = kInf;
    if (pending_ahead && *pending_ != GaitId::kStanding) {
      // the pending walk: liftoff times counted from just before the switch
      const double before = switch_time_ - 2.0 * kPhaseEpsilon;
      p.time_to_liftoff =
          std::max(0.0, before - t) + pending_schedule_.TimeToLiftoff(leg, before);
    }
    return p;
  }
  const double phase = s.Phase(leg, t);
  const double duty = s.gait().duty;
  p.contact = s.InContact(leg, t);
  if (p.contact) {
    p.stance_phase = std::clamp(phase / duty, 0.0, 1.0);
  } else {
    p.swing_phase = std::clamp((phase - duty) / (1.0 - duty), 0.0, 1.0);
    p.time_to_touchdown = s.TimeToTouchdown(leg, t);
  }
  p.time_to_liftoff = s.TimeToLiftoff(leg, t);
  if (pending_ahead && t + p.time_to_liftoff > switch_time_ - 1e-6) {
    // the liftoff falls at or after the switch: the pending gait decides
    p.time_to_liftoff =
        pending_schedule_.gait().standing
            ? kInf
            : (switch_time_ - t) +
                  pending_schedule_.TimeToLiftoff(leg, switch_time_ - 2.0 * kPhaseEpsilon);
  }
  return p;
}

void GaitScheduler::FillHorizon(double t, double dt, int steps, HorizonSchedule* out) const {
  HECTOR_DEMAND(steps >= 0 && steps <= kMaxHorizon);
  out->horizon = steps;
  for (int k = 0; k < steps; ++k) {
    // sample at the start of step k, as ContactSchedule::FillHorizon
    const double tk = t + k * dt + 1e-9;
    const ContactSchedule& s = ScheduleAt(tk);
    for (int leg = 0; leg < kNumLegs; ++leg) out->sigma[leg][k] = s.InContact(leg, tk) ? 1 : 0;
  }
}

}  // namespace hector::gait

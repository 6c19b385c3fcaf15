#include "hector/gait/contact_schedule.h"

#include <cmath>

#include "hector/common/error.h"

namespace hector::gait {

void HorizonSchedule::SetStanding(int steps) {
  HECTOR_DEMAND(steps >= 0 && steps <= kMaxHorizon);
  horizon = steps;
  sigma[kLeft].fill(1);
  sigma[kRight].fill(1);
  sigma_o.fill(0);
  m_o.fill(0.0);
}

double ContactSchedule::Phase(int leg, double t) const {
  if (gait_.standing) return 0.0;
  const double cycles = (t - start_time_) / gait_.period + gait_.phase_offset[leg];
  const double phase = cycles - std::floor(cycles);
  return phase >= 1.0 ? 0.0 : phase;
}

bool ContactSchedule::InContact(int leg, double t) const {
  if (gait_.standing || gait_.duty >= 1.0) return true;
  return Phase(leg, t) < gait_.duty;
}

double ContactSchedule::StanceDuration() const {
  if (gait_.standing) return std::numeric_limits<double>::infinity();
  return gait_.duty * gait_.period;
}

double ContactSchedule::SwingDuration() const {
  if (gait_.standing) return 0.0;
  return (1.0 - gait_.duty) * gait_.period;
}

double ContactSchedule::TimeToTouchdown(int leg, double t) const {
  if (InContact(leg, t)) return 0.0;
  return (1.0 - Phase(leg, t)) * gait_.period;
}

double ContactSchedule::TimeToLiftoff(int leg, double t) const {
  if (gait_.standing || gait_.duty >= 1.0) return std::numeric_limits<double>::infinity();
  const double phase = Phase(leg, t);
  if (phase < gait_.duty) return (gait_.duty - phase) * gait_.period;
  return (1.0 - phase + gait_.duty) * gait_.period;
}

void ContactSchedule::FillHorizon(double t, double dt, int steps, HorizonSchedule* out) const {
  HECTOR_DEMAND(steps >= 0 && steps <= kMaxHorizon);
  out->horizon = steps;
  for (int k = 0; k < steps; ++k) {
    // sample at the start of step k (a tiny offset keeps exact boundaries deterministic)
    const double tk = t + k * dt + 1e-9;
    for (int leg = 0; leg < kNumLegs; ++leg) out->sigma[leg][k] = InContact(leg, tk) ? 1 : 0;
  }
}

}  // namespace hector::gait

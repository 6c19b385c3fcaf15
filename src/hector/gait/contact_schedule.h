// Time-based periodic contact schedule and load schedule over an MPC horizon (SPEC section 8).
//
// A leg's gait phase is phi = frac((t - start_time) / period + phase_offset[leg]) in [0, 1);
// the leg is in stance while phi < duty. Standing means both legs in contact at all times.
// The MPC samples the schedule at the start of each horizon step: sigma[leg][k] is the contact
// during [t + k dt, t + (k + 1) dt). The load schedule sigma_o says when the payload is held
// and its mass m_o at each step (gait/load_schedule.h fills both), so the MPC anticipates a
// pick or a drop inside the horizon.
#pragma once

#include <array>
#include <cstdint>
#include <limits>

#include "hector/common/types.h"
#include "hector/common/visit.h"

namespace hector::gait {

/// Longest MPC horizon any schedule buffer holds (steps). MpcConfig::horizon is checked
/// against it at setup.
inline constexpr int kMaxHorizon = 100;

/// Periodic gait description (data, STYLE.md section 8).
struct GaitConfig {
  double period = 0.4;                    // s, gait period (SPEC: 0.3 to 0.7 s)
  double duty = 0.5;                      // stance fraction of the period per leg, (0, 1]
  Vec2 phase_offset = Vec2(0.0, 0.5);     // per leg (left, right), fraction of the period
  bool standing = true;                   // both feet in contact, period and duty ignored
  double swing_height = 0.0;              // m, swing apex above the higher of liftoff and
                                          // touchdown; 0: the swing gains' apex_height

  template <typename Archive>
  void Visit(Archive* a) {
    a->Visit("period", &period, "gait period [s]", Range{0.1, 2.0});
    a->Visit("duty", &duty, "stance fraction of the period per leg", Range{0.05, 1.0});
    a->Visit("phase_offset", &phase_offset, "phase offset per leg (left, right)",
             Range{0.0, 1.0});
    a->Visit("standing", &standing, "both feet in contact (no stepping)");
    a->Visit("swing_height", &swing_height,
             "swing apex above the higher of liftoff and touchdown [m] (0: gains swing.apex_height)",
             Range{0.0, 0.4});
  }
};

/// Contact and load flags over an MPC horizon; fixed capacity (no heap).
struct HorizonSchedule {
  int horizon = 0;  // steps in use, <= kMaxHorizon
  std::array<std::array<std::uint8_t, kMaxHorizon>, kNumLegs> sigma{};  // 1 = leg in stance
  std::array<std::uint8_t, kMaxHorizon> sigma_o{};                       // 1 = payload held
  std::array<double, kMaxHorizon> m_o{};  // kg, payload mass held at step k (0 when sigma_o = 0)

  /// Number of stance legs at step k.
  int StanceCount(int k) const { return sigma[kLeft][k] + sigma[kRight][k]; }
  /// Sets every step to double stance and no payload.
  void SetStanding(int steps);
};

/// Periodic contact schedule (SPEC section 8).
class ContactSchedule {
 public:
  ContactSchedule() = default;
  explicit ContactSchedule(const GaitConfig& gait, double start_time = 0.0)
      : gait_(gait), start_time_(start_time) {}

  /// Replaces the gait; the phase restarts at start_time.
  void SetGait(const GaitConfig& gait, double start_time) {
    gait_ = gait;
    start_time_ = start_time;
  }
  const GaitConfig& gait() const { return gait_; }
  double start_time() const { return start_time_; }

  /// Gait phase of a leg at time t, in [0, 1) (0 at touchdown). 0 when standing.
  double Phase(int leg, double t) const;
  /// True if the leg is scheduled in stance at time t.
  bool InContact(int leg, double t) const;
  /// Stance duration duty * period [s] (infinite when standing).
  double StanceDuration() const;
  /// Swing duration (1 - duty) * period [s] (0 when standing).
  double SwingDuration() const;
  /// Time from t to the leg's next touchdown [s] (0 if in stance or standing).
  double TimeToTouchdown(int leg, double t) const;
  /// Time from t to the leg's next liftoff [s] (infinite when standing).
  double TimeToLiftoff(int leg, double t) const;
  /// Fills sigma[leg][k] = InContact(leg, t + k dt) for k < steps; leaves sigma_o alone.
  void FillHorizon(double t, double dt, int steps, HorizonSchedule* out) const;

 private:
  GaitConfig gait_;
  double start_time_ = 0.0;
};

}  // namespace hector::gait

// Shared fixtures of the MPC tests: a HECTOR-like robot standing or walking.
#pragma once

#include <array>
#include <cmath>
#include <random>

#include "hector/common/rotation.h"
#include "hector/gait/contact_schedule.h"
#include "hector/mpc/mpc_horizon.h"

namespace hector::mpc::test {

/// Inputs of one MPC tick with storage for the schedule and foot plan.
struct Scenario {
  MpcConfig config;
  SrbdParams params;
  gait::HorizonSchedule schedule;
  FootPlan feet;
  MpcInput input;

  /// Standing (walking = false) or alternating single support, feet at y = +-0.1 m, CoM
  /// set point 0.46 m above flat ground, state offset by `push` (scaled excursions).
  Scenario(int horizon, double dt, bool walking, double push = 0.0, double phase_time = 0.0) {
    config.horizon = horizon;
    config.dt = dt;
    gait::GaitConfig g;
    g.standing = !walking;
    g.period = 0.4;
    g.duty = 0.5;
    const gait::ContactSchedule cs(g, 0.0);
    cs.FillHorizon(phase_time, dt, horizon, &schedule);
    const std::array<Vec3, kNumLegs> p{Vec3(0.0, 0.1, 0.0), Vec3(0.0, -0.1, 0.0)};
    const std::array<Mat3, kNumLegs> R{Mat3::Identity(), Mat3::Identity()};
    if (walking) {
      const std::array<Vec3, kNumLegs> next{Vec3(0.12, 0.1, 0.0), Vec3(0.12, -0.1, 0.0)};
      FillFootPlan(cs, phase_time, dt, horizon, p, R, next, {0.0, 0.0}, Vec3(0.24, 0, 0), 0.0,
                   &feet);
      input.command.walking = true;
      input.command.vx = 0.3;
    } else {
      feet.SetFixed(p, R, horizon);
    }
    input.x0 = StateVector::Zero();
    input.x0[kPz] = 0.46;
    input.x0[kOne] = 1.0;
    input.setpoint.p_W = Vec3(0.0, 0.0, 0.46);
    input.schedule = &schedule;
    input.feet = &feet;
    if (push != 0.0) Push(push);
  }
  /// Offsets the state as after a push (amp 1: 1 cm, 0.03-0.05 rad, 0.05 m/s).
  void Push(double amp) {
    input.x0[kPx] += 0.01 * amp;
    input.x0[kPy] -= 0.008 * amp;
    input.x0[kPz] -= 0.005 * amp;
    input.x0[kRoll] += 0.03 * amp;
    input.x0[kPitch] -= 0.04 * amp;
    input.x0[kYaw] += 0.05 * amp;
    input.x0[kVx] += 0.05 * amp;
    input.x0[kVy] -= 0.04 * amp;
    input.x0[kWx] += 0.05 * amp;
    input.x0[kWy] -= 0.03 * amp;
  }
};

/// One tick of the benchmark / test sequence (bench/mpc_bench.cc, tests/mpc/sparse_qp_test.cc)
/// with storage for its schedule and foot plan.
struct SequenceTick {
  gait::HorizonSchedule schedule;
  FootPlan feet;
  MpcInput input;
};

/// Tick i of a sequence of `length` ticks: standing or alternating single support (period
/// 0.4 s, feet at y = +-0.1 m), the gait phase advancing at rate_hz (MPC ticks per second),
/// the state drifting along a circle of amplitude amp (amp 1: 1 cm, 0.03-0.05 rad, 0.05 m/s)
/// around the set point 0.46 m above the feet, one turn per sequence. H and A change every
/// tick, as in the real loop.
inline void MakeSequenceTick(int i, int length, int h, double dt, bool walking, double amp,
                             SequenceTick* t, double rate_hz = 300.0) {
  const double time = i / rate_hz;
  gait::GaitConfig g;
  g.standing = !walking;
  const gait::ContactSchedule cs(g, 0.0);
  cs.FillHorizon(time, dt, h, &t->schedule);
  const std::array<Vec3, kNumLegs> p{Vec3(0.0, 0.1, 0.0), Vec3(0.0, -0.1, 0.0)};
  const std::array<Mat3, kNumLegs> R{Mat3::Identity(), Mat3::Identity()};
  if (walking) {
    const std::array<Vec3, kNumLegs> next{Vec3(0.12, 0.1, 0.0), Vec3(0.12, -0.1, 0.0)};
    FillFootPlan(cs, time, dt, h, p, R, next, {0.0, 0.0}, Vec3(0.24, 0.0, 0.0), 0.0, &t->feet);
    t->input.command.walking = true;
    t->input.command.vx = 0.3;
  } else {
    t->feet.SetFixed(p, R, h);
  }
  const double s = std::sin(2.0 * M_PI * i / length), c = std::cos(2.0 * M_PI * i / length);
  StateVector& x = t->input.x0;
  x.setZero();
  x[kPx] = 0.01 * amp * s;
  x[kPy] = -0.008 * amp * c;
  x[kPz] = 0.46 - 0.005 * amp * s;
  x[kRoll] = 0.03 * amp * c;
  x[kPitch] = -0.04 * amp * s;
  x[kYaw] = 0.05 * amp * c;
  x[kVx] = 0.05 * amp * c + (walking ? 0.3 : 0.0);
  x[kVy] = -0.04 * amp * s;
  x[kWx] = 0.05 * amp * s;
  x[kWy] = -0.03 * amp * c;
  x[kOne] = 1.0;
  t->input.setpoint.p_W = Vec3(0.0, 0.0, 0.46);
  t->input.schedule = &t->schedule;
  t->input.feet = &t->feet;
}

}  // namespace hector::mpc::test

// Shared fixtures of the MPC tests: a HECTOR-like robot standing or walking.
#pragma once

#include <array>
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

}  // namespace hector::mpc::test

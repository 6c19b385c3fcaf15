// One external push on the robot (SPEC section 10, push scenarios): plain data without MuJoCo,
// so that a scenario file lists its pushes as this type (YAML key `disturbances`) and the
// plant applies the same values (sim/disturbance.h).
#pragma once

#include <string>

#include "hector/common/types.h"
#include "hector/common/visit.h"

namespace hector::sim {

/// A wrench on a body's centre of mass, in W, active for t <= time < t + duration.
struct Disturbance {
  double t = 0.0;                   // s, start, simulated time since the reset
  double duration = 0.1;            // s
  std::string body = "trunk";       // MJCF body name; the wrench acts at its CoM
  Vec3 force_W = Vec3::Zero();      // N, in W
  Vec3 torque_W = Vec3::Zero();     // N m, in W

  template <typename Archive>
  void Visit(Archive* a) {
    a->VisitRequired("t", &t, "start time [s]", Range{0.0, 1e6});
    a->Visit("duration", &duration, "length of the push [s]", Range{0.0, 1e6});
    a->Visit("body", &body, "MJCF body the wrench acts on");
    a->Visit("force", &force_W, "force at the body's CoM, W [N]", Range{-1e4, 1e4});
    a->Visit("torque", &torque_W, "torque, W [N m]", Range{-1e4, 1e4});
  }
};

}  // namespace hector::sim

// All low-level control gains in one visitable struct: the layout of config/gains.yaml.
#pragma once

#include "hector/common/visit.h"
#include "hector/control/arm_control.h"
#include "hector/control/joint_limits.h"
#include "hector/control/stance_leg.h"
#include "hector/control/swing_leg.h"

namespace hector::control {

/// config/gains.yaml: swing, stance, arm and limit options (SPEC section 7).
struct GainsConfig {
  SwingConfig swing;
  StanceConfig stance;
  ArmConfig arm;
  LimitsConfig limits;

  template <typename Archive>
  void Visit(Archive* a) {
    a->Visit("swing", &swing, "swing leg: Raibert foothold, trajectory, Cartesian PD");
    a->Visit("stance", &stance, "stance leg: tau = -J^T w");
    a->Visit("arm", &arm, "arms: hand Cartesian PD");
    a->Visit("limits", &limits, "joint range, velocity and torque limits");
  }
};

}  // namespace hector::control

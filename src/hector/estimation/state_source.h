// The seam between the robot's sensors and the controller's state (SPEC section 9): each
// tick the closed loop reads the robot interface, hands the sensors to a StateSource and the
// state it returns to the controller. Two implementations: the state estimator
// (estimator_source.h: IMU, encoders, VIO, what hardware has) and the simulator's ground
// truth (ground_truth_source.h, wired by the scenario runner only with
// control.state_source: ground_truth).
#pragma once

#include <array>

#include "hector/common/types.h"
#include "hector/estimation/base_state.h"
#include "hector/robot/robot_interface.h"

namespace hector::estimation {

/// What the controller tells the state source about each foot (from its contact estimate of
/// the last tick): how much the foot may be trusted as a fixed point on the ground.
struct FootContactHint {
  std::array<double, kNumLegs> trust{1.0, 1.0};  // 0 swing / unknown .. 1 firm contact
};

/// A source of the trunk state for the controller.
class StateSource {
 public:
  virtual ~StateSource() = default;
  /// `sensors`: what the robot interface read this tick; `contact`: the controller's contact
  /// trust of the last tick. Writes the state for the controller; returns false when there is
  /// none this tick (the loop stops with failure()). No heap allocation.
  virtual bool Update(const robot::Sensors& sensors, const FootContactHint& contact,
                      BaseState* state) = 0;
  /// Why the last Update() returned false (a static string).
  virtual const char* failure() const = 0;
};

}  // namespace hector::estimation

// Controller state machine (SPEC section 8, STYLE.md section 10): passive -> stand up ->
// balance -> walk, and a latched damping state entered from any state on a fault. The
// transitions live in one function, NextState(), tested transition by transition.
#pragma once

#include <string_view>

namespace hector::control {

enum class FsmState : int {
  kPassive = 0,  // zero torque
  kStandUp = 1,  // joint-space blend from the measured pose to the nominal stance
  kBalance = 2,  // double-stance MPC, reference held at the stance set point
  kWalk = 3,     // MPC with the gait scheduler, reference integrated from the command
  kDamping = 4,  // latched: joint damping only
};

std::string_view FsmStateName(FsmState state);

/// What the transitions look at, computed by the controller each tick.
struct FsmInputs {
  bool start_requested = false;   // operator (or scenario) asked the robot to stand up
  bool stand_up_done = false;     // the stand-up blend has finished
  bool walk_requested = false;    // a stepping gait or a nonzero velocity is commanded
  bool both_feet_down = true;     // both legs scheduled in stance (walk may end)
  bool fall_detected = false;     // controller fall detector (estimated state, SPEC sec. 10)
  bool inputs_non_finite = false; // a sensor value or the state estimate is NaN/inf
  bool mpc_failed_repeatedly = false;  // consecutive MPC failures over the limit
  bool damping_requested = false; // operator e-stop
};

/// The state after `current` given `in`. Damping is latched; faults win over everything; the
/// fall detector only acts in balance and walk.
FsmState NextState(FsmState current, const FsmInputs& in);

}  // namespace hector::control

// Controller state machine (SPEC section 8, STYLE.md section 10): passive -> stand up ->
// balance -> walk, and a latched damping state entered from any state on a fault (non-finite
// or stale inputs, e-stop, fall, repeated MPC failures). The way back from damping is
// commanded: a reset request (a key, a gamepad button or the link's reset mode) takes
// damping -> passive when the inputs are healthy, and passive -> stand up -> balance follows.
// The transitions live in one function, NextState(), tested transition by transition.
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
  bool state_stale = false;       // no new robot state for longer than the allowed age
  bool reset_requested = false;   // operator asks for the way back from damping
};

/// Why the state machine entered damping (the first fault that holds, in NextState's order).
enum class DampingCause : int {
  kNone = 0,       // not in damping
  kNonFinite,      // a sensor value or the state estimate was NaN/inf
  kStaleState,     // no new robot state for longer than the allowed age
  kRequested,      // operator e-stop
  kFall,           // the fall detector (tilt or trunk height over the feet)
  kMpcFailed,      // consecutive MPC failures over the limit
};

std::string_view DampingCauseName(DampingCause cause);

/// The cause of a transition into damping from `in` (kNone when no fault holds).
DampingCause DampingCauseOf(const FsmInputs& in);

/// The state after `current` given `in`. Faults win over everything; the fall detector only
/// acts in balance and walk. Damping is latched until a reset request arrives with finite,
/// fresh inputs and no e-stop; it then goes to passive (and passive to stand up on a start).
FsmState NextState(FsmState current, const FsmInputs& in);

}  // namespace hector::control

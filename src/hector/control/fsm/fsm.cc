#include "hector/control/fsm/fsm.h"

namespace hector::control {

std::string_view FsmStateName(FsmState s) {
  switch (s) {
    case FsmState::kPassive: return "passive";
    case FsmState::kStandUp: return "stand_up";
    case FsmState::kBalance: return "balance";
    case FsmState::kWalk: return "walk";
    case FsmState::kDamping: return "damping";
  }
  return "unknown";
}

std::string_view DampingCauseName(DampingCause c) {
  switch (c) {
    case DampingCause::kNone: return "none";
    case DampingCause::kNonFinite: return "non_finite";
    case DampingCause::kStaleState: return "stale_state";
    case DampingCause::kRequested: return "requested";
    case DampingCause::kFall: return "fall";
    case DampingCause::kMpcFailed: return "mpc_failed";
  }
  return "unknown";
}

DampingCause DampingCauseOf(const FsmInputs& in) {
  if (in.inputs_non_finite) return DampingCause::kNonFinite;
  if (in.state_stale) return DampingCause::kStaleState;
  if (in.damping_requested) return DampingCause::kRequested;
  if (in.fall_detected) return DampingCause::kFall;
  if (in.mpc_failed_repeatedly) return DampingCause::kMpcFailed;
  return DampingCause::kNone;
}

FsmState NextState(FsmState current, const FsmInputs& in) {
  // faults, from any state; damping is latched until a reset with healthy inputs
  const bool input_fault = in.inputs_non_finite || in.state_stale;
  if (current == FsmState::kDamping) {
    const bool may_leave = in.reset_requested && !input_fault && !in.damping_requested;
    return may_leave ? FsmState::kPassive : FsmState::kDamping;
  }
  if (input_fault || in.damping_requested) return FsmState::kDamping;
  const bool on_mpc = current == FsmState::kBalance || current == FsmState::kWalk;
  if (on_mpc && (in.fall_detected || in.mpc_failed_repeatedly)) return FsmState::kDamping;

  switch (current) {
    case FsmState::kPassive:
      return in.start_requested ? FsmState::kStandUp : FsmState::kPassive;
    case FsmState::kStandUp:
      return in.stand_up_done ? FsmState::kBalance : FsmState::kStandUp;
    case FsmState::kBalance:
      return in.walk_requested ? FsmState::kWalk : FsmState::kBalance;
    case FsmState::kWalk:
      return (!in.walk_requested && in.both_feet_down) ? FsmState::kBalance : FsmState::kWalk;
    case FsmState::kDamping:
      return FsmState::kDamping;
  }
  return FsmState::kDamping;
}

}  // namespace hector::control

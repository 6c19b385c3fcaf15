// Every transition of the controller state machine (STYLE.md section 10).
#include "hector/control/fsm/fsm.h"

#include <gtest/gtest.h>

namespace hector::control {
namespace {

TEST(FsmTest, PassiveWaitsForStart) {
  FsmInputs in;
  EXPECT_EQ(NextState(FsmState::kPassive, in), FsmState::kPassive);
  in.start_requested = true;
  EXPECT_EQ(NextState(FsmState::kPassive, in), FsmState::kStandUp);
}

TEST(FsmTest, StandUpThenBalance) {
  FsmInputs in;
  in.start_requested = true;
  EXPECT_EQ(NextState(FsmState::kStandUp, in), FsmState::kStandUp);
  in.stand_up_done = true;
  EXPECT_EQ(NextState(FsmState::kStandUp, in), FsmState::kBalance);
}

TEST(FsmTest, BalanceToWalkAndBack) {
  FsmInputs in;
  EXPECT_EQ(NextState(FsmState::kBalance, in), FsmState::kBalance);
  in.walk_requested = true;
  EXPECT_EQ(NextState(FsmState::kBalance, in), FsmState::kWalk);
  // walk ends only when no walk is requested and both feet are down
  in.walk_requested = false;
  in.both_feet_down = false;
  EXPECT_EQ(NextState(FsmState::kWalk, in), FsmState::kWalk);
  in.both_feet_down = true;
  EXPECT_EQ(NextState(FsmState::kWalk, in), FsmState::kBalance);
}

TEST(FsmTest, FallDetectorActsOnlyOnTheMpcStates) {
  FsmInputs in;
  in.fall_detected = true;
  EXPECT_EQ(NextState(FsmState::kBalance, in), FsmState::kDamping);
  EXPECT_EQ(NextState(FsmState::kWalk, in), FsmState::kDamping);
  // a crouching robot looks "fallen" to the height check: not acted on before balance
  EXPECT_EQ(NextState(FsmState::kPassive, in), FsmState::kPassive);
  EXPECT_EQ(NextState(FsmState::kStandUp, in), FsmState::kStandUp);
}

TEST(FsmTest, FaultsFromAnyStateAndDampingIsLatched) {
  for (FsmState s : {FsmState::kPassive, FsmState::kStandUp, FsmState::kBalance,
                     FsmState::kWalk}) {
    FsmInputs nan;
    nan.inputs_non_finite = true;
    EXPECT_EQ(NextState(s, nan), FsmState::kDamping) << FsmStateName(s);
    FsmInputs estop;
    estop.damping_requested = true;
    EXPECT_EQ(NextState(s, estop), FsmState::kDamping) << FsmStateName(s);
    FsmInputs stale;
    stale.state_stale = true;
    EXPECT_EQ(NextState(s, stale), FsmState::kDamping) << FsmStateName(s);
    // a reset request outside damping changes nothing
    FsmInputs reset;
    reset.reset_requested = true;
    EXPECT_EQ(NextState(s, reset), NextState(s, FsmInputs{})) << FsmStateName(s);
  }
  FsmInputs mpc;
  mpc.mpc_failed_repeatedly = true;
  EXPECT_EQ(NextState(FsmState::kBalance, mpc), FsmState::kDamping);
  EXPECT_EQ(NextState(FsmState::kWalk, mpc), FsmState::kDamping);
  // latched: nothing but a reset request brings it back
  FsmInputs all;
  all.start_requested = all.stand_up_done = all.walk_requested = true;
  EXPECT_EQ(NextState(FsmState::kDamping, all), FsmState::kDamping);
}

TEST(FsmTest, ResetLeadsFromDampingBackToBalance) {
  FsmInputs in;
  in.start_requested = true;
  EXPECT_EQ(NextState(FsmState::kDamping, in), FsmState::kDamping);
  in.reset_requested = true;
  EXPECT_EQ(NextState(FsmState::kDamping, in), FsmState::kPassive);
  // the rest of the way: passive -> stand up -> balance
  in.reset_requested = false;
  EXPECT_EQ(NextState(FsmState::kPassive, in), FsmState::kStandUp);
  in.stand_up_done = true;
  EXPECT_EQ(NextState(FsmState::kStandUp, in), FsmState::kBalance);
}

TEST(FsmTest, ResetIsRefusedWhileTheInputsAreBadOrTheEstopHolds) {
  FsmInputs in;
  in.reset_requested = true;
  in.inputs_non_finite = true;
  EXPECT_EQ(NextState(FsmState::kDamping, in), FsmState::kDamping);
  in.inputs_non_finite = false;
  in.state_stale = true;
  EXPECT_EQ(NextState(FsmState::kDamping, in), FsmState::kDamping);
  in.state_stale = false;
  in.damping_requested = true;
  EXPECT_EQ(NextState(FsmState::kDamping, in), FsmState::kDamping);
  in.damping_requested = false;
  EXPECT_EQ(NextState(FsmState::kDamping, in), FsmState::kPassive);
}

TEST(FsmTest, DampingCauseNamesTheFaultThatSentTheStateMachineToDamping) {
  FsmInputs in;
  EXPECT_EQ(DampingCauseOf(in), DampingCause::kNone);
  in.mpc_failed_repeatedly = true;
  EXPECT_EQ(DampingCauseOf(in), DampingCause::kMpcFailed);
  in.fall_detected = true;
  EXPECT_EQ(DampingCauseOf(in), DampingCause::kFall);
  in.damping_requested = true;
  EXPECT_EQ(DampingCauseOf(in), DampingCause::kRequested);
  in.state_stale = true;
  EXPECT_EQ(DampingCauseOf(in), DampingCause::kStaleState);
  in.inputs_non_finite = true;
  EXPECT_EQ(DampingCauseOf(in), DampingCause::kNonFinite);
  EXPECT_EQ(DampingCauseName(DampingCause::kStaleState), "stale_state");
  // every cause that DampingCauseOf reports does send balance to damping
  for (const DampingCause c : {DampingCause::kNonFinite, DampingCause::kStaleState,
                               DampingCause::kRequested, DampingCause::kFall,
                               DampingCause::kMpcFailed}) {
    FsmInputs one;
    one.inputs_non_finite = c == DampingCause::kNonFinite;
    one.state_stale = c == DampingCause::kStaleState;
    one.damping_requested = c == DampingCause::kRequested;
    one.fall_detected = c == DampingCause::kFall;
    one.mpc_failed_repeatedly = c == DampingCause::kMpcFailed;
    EXPECT_EQ(DampingCauseOf(one), c);
    EXPECT_EQ(NextState(FsmState::kBalance, one), FsmState::kDamping);
  }
}

}  // namespace
}  // namespace hector::control

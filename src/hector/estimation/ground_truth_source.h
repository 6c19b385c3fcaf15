// The simulator's ground truth as the controller's state ("cheater" mode, SPEC section 9),
// for comparisons with the estimator. The scenario runner wires it only with
// control.state_source: ground_truth; the controller library never sees ground truth.
#pragma once

#include "hector/common/rotation.h"
#include "hector/estimation/state_source.h"
#include "hector/robot/ground_truth.h"

namespace hector::estimation {

/// Reads the plant's ground truth (a pointer the plant keeps current) as the trunk state.
class GroundTruthSource final : public StateSource {
 public:
  /// `truth` must outlive the source (the plant's ground_truth()).
  explicit GroundTruthSource(const robot::GroundTruth* truth) : truth_(truth) {}
  bool Update(const robot::Sensors&, const FootContactHint&, BaseState* state) override {
    if (truth_ == nullptr || !truth_->valid) return false;
    state->p_WB = truth_->p_WB;
    state->R_WB = RotationFromQuat(truth_->quat_WB(0), truth_->quat_WB(1), truth_->quat_WB(2),
                                   truth_->quat_WB(3));
    state->v_WB = truth_->v_WB;
    state->w_W = state->R_WB * truth_->w_B;
    return true;
  }
  const char* failure() const override {
    return "control.state_source ground_truth: the robot gives no ground truth (simulator only)";
  }

 private:
  const robot::GroundTruth* truth_;
};

}  // namespace hector::estimation

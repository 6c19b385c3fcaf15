// The state estimator as the controller's state source (SPEC section 9): each tick the leg
// kinematics of the encoders (model::ComputeLegKinematics: foot contact point p_BF and its
// velocity J_B qd relative to the trunk), the IMU, the VIO samples and the controller's contact
// trust go into the StateEstimator (state_estimator.h), whose trunk pose and velocity the
// controller runs on. What a real robot has; no ground truth.
#pragma once

#include "hector/estimation/state_estimator.h"
#include "hector/estimation/state_source.h"
#include "hector/model/robot_model.h"

namespace hector::estimation {

/// StateEstimator behind the StateSource seam.
class EstimatorSource final : public StateSource {
 public:
  /// Copies the model; sizes the estimator's history for the control period dt [s].
  EstimatorSource(const model::RobotModel& model, const EstimatorConfig& config, double dt);
  /// Starts at a known pose, at rest, with the joint angles q [rad]: the trunk origin p_WB and
  /// orientation R_WB (the start frame on hardware; the scenario's initial pose in simulation).
  void Reset(double time, const Vec3& p_WB, const Mat3& R_WB, const JointVector& q);
  bool Update(const robot::Sensors& sensors, const FootContactHint& contact,
              BaseState* state) override;
  /// Never fails: a tick with non-finite readings keeps the last estimate.
  const char* failure() const override { return "state estimator"; }
  /// The estimator's last output (biases, feet, VIO age, covariances).
  const Estimate& estimate() const { return estimator_.estimate(); }
  const StateEstimator& estimator() const { return estimator_; }

 private:
  model::RobotModel model_;
  StateEstimator estimator_;
  EstimatorInput input_;
  Estimate estimate_;
};

}  // namespace hector::estimation

#include "hector/estimation/estimator_source.h"

#include <cmath>

#include "hector/model/kinematics.h"

namespace hector::estimation {

EstimatorSource::EstimatorSource(const model::RobotModel& model, const EstimatorConfig& config,
                                 double dt)
    : model_(model) {
  estimator_.Setup(config, dt);
}

void EstimatorSource::Reset(double time, const Vec3& p_WB, const Mat3& R_WB,
                            const JointVector& q) {
  std::array<Vec3, kNumLegs> p_BF;
  model::LegKinematics kin;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    model::ComputeLegKinematics(model_, leg, model::LegJointsOf(q, leg), &kin);
    p_BF[leg] = kin.p_BE;
  }
  estimator_.Reset(time, p_WB, R_WB, p_BF);
}

bool EstimatorSource::Update(const robot::Sensors& sensors, const FootContactHint& contact,
                             BaseState* state) {
  input_.time = sensors.time;
  input_.gyro_B = sensors.imu.gyro_B;
  input_.accel_B = sensors.imu.accel_B;
  input_.vio = sensors.vio;
  model::LegKinematics kin;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec5 q = model::LegJointsOf(sensors.joints.q, leg);
    const Vec5 qd = model::LegJointsOf(sensors.joints.qd, leg);
    model::ComputeLegKinematics(model_, leg, q, &kin);
    LegInput& in = input_.legs[leg];
    in.p_BF = kin.p_BE;
    in.v_BF.noalias() = kin.J_B.topRows<3>() * qd;
    in.trust = contact.trust[leg];
  }
  // a non-finite reading is not fused: the last estimate stands (the controller sees the
  // reading itself and goes to damping)
  const bool finite = input_.gyro_B.allFinite() && input_.accel_B.allFinite() &&
                      input_.legs[0].p_BF.allFinite() && input_.legs[1].p_BF.allFinite() &&
                      input_.legs[0].v_BF.allFinite() && input_.legs[1].v_BF.allFinite();
  if (finite) estimator_.Update(input_, &estimate_);
  state->p_WB = estimate_.p_WB;
  state->R_WB = estimate_.R_WB;
  state->v_WB = estimate_.v_WB;
  state->w_W = estimate_.R_WB * estimate_.w_B;
  return true;
}

}  // namespace hector::estimation

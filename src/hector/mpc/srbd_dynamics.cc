#include "hector/mpc/srbd_dynamics.h"

#include "hector/common/error.h"
#include "hector/common/rotation.h"

namespace hector::mpc {

void LinearizeSrbdStep(const SrbdParams& params, const SrbdStepInput& in, double dt,
                       SrbdStep* step) {
  step->dt = dt;
  // SPEC section 4: exact Z-Y-X map Theta_dot = E^-1(Theta) omega_W at the linearization point
  step->euler_rate_map = WorldOmegaToEulerRate(in.rpy_lin);
  // I_W = R I_B R^T with R from current roll/pitch and predicted yaw
  const Mat3 R_WB = RotationFromEulerZyx(in.rpy_lin);
  const Mat3 inertia_W = R_WB * params.inertia_B * R_WB.transpose();
  step->inertia_W_inv = inertia_W.inverse();
  // SPEC section 4: m dv/dt = sum F - (m + sigma_o m_o) g e_z (the payload pulls down)
  const double m_o = in.payload_held ? in.payload_mass : 0.0;
  // plus the estimated external force at the CoM
  step->accel_affine =
      Vec3(0.0, 0.0, -(params.mass + m_o) * kGravity / params.mass) + in.f_ext_W / params.mass;
  // sigma_o r_o x (-m_o g e_z) + m_ext + m_legs; the payload's own inertia is ignored
  // (external-force model)
  step->angular_affine =
      step->inertia_W_inv *
      (in.r_payload.cross(Vec3(0.0, 0.0, -m_o * kGravity)) + in.m_ext_W + in.m_legs_W);
  step->velocity_gain = dt / params.mass;
  int s = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (!in.stance[leg]) continue;
    step->stance_leg[s] = leg;
    step->R_WF[s] = in.R_WF[leg];
    step->r_foot[s] = in.r_foot[leg];
    Eigen::Matrix<double, 3, kFootInputs>& Bw = step->B_omega[s];
    Bw.leftCols<3>().noalias() = dt * step->inertia_W_inv * Skew(in.r_foot[leg]);
    // M_W = R_WF [0; M_y; M_z] = M_y R_WF e_y + M_z R_WF e_z
    Bw.col(kMy).noalias() = dt * step->inertia_W_inv * in.R_WF[leg].col(1);
    Bw.col(kMz).noalias() = dt * step->inertia_W_inv * in.R_WF[leg].col(2);
    ++s;
  }
  step->num_stance = s;
}

void DiscreteA(const SrbdStep& step, StateMatrix* A) {
  A->setIdentity();
  A->block<3, 3>(kPx, kVx) = step.dt * Mat3::Identity();
  A->block<3, 3>(kRoll, kWx) = step.dt * step.euler_rate_map;
  A->block<3, 1>(kVx, kOne) = step.dt * step.accel_affine;
  A->block<3, 1>(kWx, kOne) = step.dt * step.angular_affine;
}

void DiscreteB(const SrbdStep& step, StepInputMatrix* B) {
  B->setZero(kStateSize, step.num_inputs());
  for (int s = 0; s < step.num_stance; ++s) {
    B->block<3, 3>(kVx, kFootInputs * s) = step.velocity_gain * Mat3::Identity();
    B->block<3, kFootInputs>(kWx, kFootInputs * s) = step.B_omega[s];
  }
}

void DiscreteB12(const SrbdStep& step, Eigen::Matrix<double, kStateSize, kPaperInputs>* B) {
  B->setZero();
  for (int s = 0; s < step.num_stance; ++s) {
    const int leg = step.stance_leg[s];
    B->block<3, 3>(kVx, 3 * leg) = step.velocity_gain * Mat3::Identity();
    B->block<3, 3>(kWx, 3 * leg) = step.B_omega[s].leftCols<3>();
    B->block<3, 3>(kWx, 6 + 3 * leg) = step.dt * step.inertia_W_inv;
  }
}

void StepForward(const SrbdStep& step, const StateVector& x, const double* u,
                 StateVector* x_next) {
  StateVector& y = *x_next;
  const double dt = step.dt;
  y.segment<3>(kPx) = x.segment<3>(kPx) + dt * x.segment<3>(kVx);
  y.segment<3>(kRoll) = x.segment<3>(kRoll) + dt * step.euler_rate_map * x.segment<3>(kWx);
  y.segment<3>(kVx) = x.segment<3>(kVx) + dt * x[kOne] * step.accel_affine;
  y.segment<3>(kWx) = x.segment<3>(kWx) + dt * x[kOne] * step.angular_affine;
  y[kOne] = x[kOne];
  for (int s = 0; s < step.num_stance; ++s) {
    const Eigen::Map<const FootInputVector> us(u + kFootInputs * s);
    y.segment<3>(kVx) += step.velocity_gain * us.head<3>();
    y.segment<3>(kWx) += step.B_omega[s] * us;
  }
}

StateVector ContinuousDerivative(const SrbdStep& step, const StateVector& x,
                                 const WrenchVector& u12) {
  StateVector d = StateVector::Zero();
  d.segment<3>(kPx) = x.segment<3>(kVx);
  d.segment<3>(kRoll) = step.euler_rate_map * x.segment<3>(kWx);
  const double inv_mass = step.velocity_gain / step.dt;
  Vec3 force = Vec3::Zero(), torque = Vec3::Zero();
  for (int s = 0; s < step.num_stance; ++s) {
    const int leg = step.stance_leg[s];
    const Vec3 F = u12.segment<3>(3 * leg), M = u12.segment<3>(6 + 3 * leg);
    force += F;
    torque += step.r_foot[s].cross(F) + M;
  }
  d.segment<3>(kVx) = inv_mass * force + x[kOne] * step.accel_affine;
  d.segment<3>(kWx) = step.inertia_W_inv * torque + x[kOne] * step.angular_affine;
  return d;
}

void FootWrenchWorld(const Mat3& R_WF, const FootInputVector& u, Vec3* F_W, Vec3* M_W) {
  *F_W = u.head<3>();
  *M_W = u[kMy] * R_WF.col(1) + u[kMz] * R_WF.col(2);
}

}  // namespace hector::mpc

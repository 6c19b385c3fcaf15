#include "hector/mpc/srbd_dynamics.h"

#include "hector/common/error.h"
#include "hector/common/rotation.h"

namespace hector::mpc {

CombinedBody CombineWithPayload(double mass, const Mat3& inertia_B, double payload_mass,
                                const Vec3& r_o_B) {
  CombinedBody body;
  body.mass = mass + payload_mass;
  body.c_B = payload_mass / body.mass * r_o_B;
  // parallel axis: the robot's CoM at -c, the point payload at d = r_o - c
  const Vec3 a = -body.c_B, d = r_o_B - body.c_B;
  body.inertia_B = inertia_B + mass * (a.squaredNorm() * Mat3::Identity() - a * a.transpose()) +
                   payload_mass * (d.squaredNorm() * Mat3::Identity() - d * d.transpose());
  return body;
}

void LinearizeSrbdStep(const SrbdParams& params, const SrbdStepInput& in, double dt,
                       SrbdStep* step) {
  step->dt = dt;
  // SPEC section 4: exact Z-Y-X map Theta_dot = E^-1(Theta) omega_W at the linearization point
  step->euler_rate_map = WorldOmegaToEulerRate(in.rpy_lin);
  // I_W = R I_B R^T with R from current roll/pitch and predicted yaw
  const Mat3 R_WB = RotationFromEulerZyx(in.rpy_lin);
  const bool held = in.payload_held && in.payload_mass > 0.0 &&
                    in.payload_model != PayloadModel::kOff;
  const double m_o = held ? in.payload_mass : 0.0;
  // combined rigid body: mass, CoM offset c and inertia of robot plus payload (W); else c = 0
  const bool combined = held && in.payload_model == PayloadModel::kCombinedBody;
  Vec3 c_W = Vec3::Zero();
  Mat3 inertia_W = R_WB * params.inertia_B * R_WB.transpose();
  step->mass = params.mass;
  if (combined) {
    const CombinedBody body =
        CombineWithPayload(params.mass, params.inertia_B, m_o, R_WB.transpose() * in.r_payload);
    step->mass = body.mass;
    c_W = R_WB * body.c_B;
    inertia_W = R_WB * body.inertia_B * R_WB.transpose();
  }
  step->inertia_W_inv = inertia_W.inverse();
  if (combined) {
    // M dv/dt = sum F - M g e_z + f_ext; the moments about the combined CoM
    step->accel_affine = Vec3(0.0, 0.0, -kGravity) + in.f_ext_W / step->mass;
    step->angular_affine =
        step->inertia_W_inv * ((-c_W).cross(in.f_ext_W) + in.m_ext_W + in.m_legs_W);
  } else {
    // SPEC section 4: m dv/dt = sum F - (m + sigma_o m_o) g e_z (the payload pulls down)
    // plus the estimated external force at the CoM
    step->accel_affine =
        Vec3(0.0, 0.0, -(params.mass + m_o) * kGravity / params.mass) + in.f_ext_W / params.mass;
    // sigma_o r_o x (-m_o g e_z) + m_ext + m_legs; the payload's own inertia is ignored
    // (external-force model)
    step->angular_affine =
        step->inertia_W_inv *
        (in.r_payload.cross(Vec3(0.0, 0.0, -m_o * kGravity)) + in.m_ext_W + in.m_legs_W);
  }
  step->velocity_gain = dt / step->mass;
  int s = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (!in.stance[leg]) continue;
    step->stance_leg[s] = leg;
    step->R_WF[s] = in.R_WF[leg];
    // moment arm from the body's CoM (the combined one: r_m - c)
    step->r_foot[s] = in.r_foot[leg] - c_W;
    Eigen::Matrix<double, 3, kFootInputs>& Bw = step->B_omega[s];
    Bw.leftCols<3>().noalias() = dt * step->inertia_W_inv * Skew(step->r_foot[s]);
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

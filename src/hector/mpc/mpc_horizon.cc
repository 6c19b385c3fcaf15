#include "hector/mpc/mpc_horizon.h"

#include "hector/common/error.h"
#include "hector/common/rotation.h"

namespace hector::mpc {

void MpcHorizon::Allocate(int h_max) {
  HECTOR_DEMAND(h_max >= 1 && h_max <= gait::kMaxHorizon);
  steps.assign(h_max, SrbdStep{});
  nominal_fz.assign(h_max, 0.0);
  x_ref = Eigen::MatrixXd::Zero(kStateSize, h_max + 1);
  input_offset.assign(h_max + 1, 0);
  row_offset.assign(h_max + 1, 0);
}

void MpcHorizon::UpdateLayout() {
  HECTOR_ASSERT(horizon <= static_cast<int>(steps.size()));
  int n = 0, m = 0;
  for (int k = 0; k < horizon; ++k) {
    input_offset[k] = n;
    row_offset[k] = m;
    n += steps[k].num_inputs();
    m += rows_per_foot * steps[k].num_stance;
  }
  input_offset[horizon] = n;
  row_offset[horizon] = m;
  num_inputs = n;
  num_rows = m;
}

void BuildHorizon(const SrbdParams& model_params, const MpcConfig& config, const MpcInput& in,
                  MpcHorizon* hz) {
  // this tick's inertia (the model's at the current pose) unless the config overrides it
  SrbdParams params = model_params;
  if (in.inertia_B != nullptr && config.inertia_override.isZero()) params.inertia_B = *in.inertia_B;
  const int h = config.horizon;
  HECTOR_DEMAND(in.schedule != nullptr && in.feet != nullptr);
  HECTOR_DEMAND(h <= static_cast<int>(hz->steps.size()) && in.schedule->horizon >= h);
  hz->horizon = h;
  hz->dt = config.dt;
  hz->x0 = in.x0;
  hz->x0[kOne] = 1.0;
  // reference: the set point in stance, the integrated command while walking (SPEC section 6)
  if (in.x_ref != nullptr) {
    hz->x_ref.leftCols(h + 1) = in.x_ref->leftCols(h + 1);
  } else {
    BuildReference(hz->x0, in.command, in.setpoint, config.dt, h, config.hold_yaw_when_walking,
                   hz->x_ref.leftCols(h + 1));
  }
  // weights: Q over the state, R per leg over [F_W; M_y; M_z] from the paper's 12-vector
  hz->q = config.q_weights;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    hz->r[leg].head<3>() = config.r_weights.segment<3>(3 * leg);
    hz->r[leg][kMy] = config.r_weights[6 + 3 * leg + 1];
    hz->r[leg][kMz] = config.r_weights[6 + 3 * leg + 2];
  }
  hz->limits.mu = in.mu > 0.0 ? in.mu : config.mu;
  hz->limits.mu_lateral = in.mu_lateral > 0.0 ? in.mu_lateral : hz->limits.mu;
  hz->limits.f_min = config.f_min;
  hz->limits.f_max = config.f_max;
  hz->limits.toe_length = params.toe_length;
  hz->limits.heel_length = params.heel_length;
  // linearization: current roll/pitch, yaw and CoM along the reference shifted to start at x0
  const Vec3 p_shift = hz->x0.segment<3>(kPx) - hz->x_ref.col(0).segment<3>(kPx);
  const double yaw_shift = hz->x0[kYaw] - hz->x_ref(kYaw, 0);
  const Vec3 r_payload_Y = RotZ(-hz->x0[kYaw]) * in.r_payload_W;
  bool all_flat = true;
  // the load the feet carry now (the MPC's model of it; none with payload_model off)
  const double held_now = in.schedule->sigma_o[0] != 0 && config.payload_model != PayloadModel::kOff
                              ? in.schedule->m_o[0]
                              : 0.0;
  SrbdStepInput si;
  for (int k = 0; k < h; ++k) {
    const double yaw_k = hz->x_ref(kYaw, k) + yaw_shift;
    si.rpy_lin = Vec3(hz->x0[kRoll], hz->x0[kPitch], yaw_k);
    const Vec3 p_c = k == 0 ? Vec3(hz->x0.segment<3>(kPx))
                            : Vec3(hz->x_ref.col(k).segment<3>(kPx) + p_shift);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      si.stance[leg] = in.schedule->sigma[leg][k] != 0;
      si.r_foot[leg] = in.feet->p_WF[leg][k] - p_c;
      si.R_WF[leg] = in.feet->R_WF[leg][k];
      if (si.stance[leg] && !FootIsFlat(si.R_WF[leg])) all_flat = false;
    }
    si.payload_held = in.schedule->sigma_o[k] != 0;
    si.payload_mass = in.schedule->m_o[k];
    si.payload_model = config.payload_model;
    // the payload is held in the hands: it turns with the predicted yaw
    si.r_payload = RotZ(yaw_k) * r_payload_Y;
    si.f_ext_W = in.f_ext_W;
    si.m_ext_W = in.m_ext_W;
    si.m_legs_W.setZero();
    if (in.legs != nullptr && k < in.legs->steps) {
      const LegMomentumPlan& legs = *in.legs;
      si.m_legs_W = k == 0 && legs.first_dt > 0.0
                        ? Vec3(-(legs.L_first_W - legs.L_W[0]) / legs.first_dt)
                        : Vec3(-(legs.L_W[k + 1] - legs.L_W[k]) / config.dt);
      si.m_legs_W = si.m_legs_W.cwiseProduct(legs.axes);
    }
    LinearizeSrbdStep(params, si, config.dt, &hz->steps[k]);
    const int n_stance = hz->steps[k].num_stance;
    hz->nominal_fz[k] =
        (config.input_reference == InputReference::kGravity && n_stance > 0)
            ? ((params.mass + held_now) * kGravity -
               in.f_ext_W.z()) /
                  n_stance
            : 0.0;
  }
  hz->rows_per_foot = all_flat ? kFootRowsFlat : kFootRowsSloped;
  hz->UpdateLayout();
}

void RolloutHorizon(const MpcHorizon& hz, const Eigen::VectorXd& U, Eigen::MatrixXd* X) {
  HECTOR_ASSERT(X->rows() == kStateSize && X->cols() >= hz.horizon + 1);
  StateVector x = hz.x0, y;
  X->col(0) = x;
  for (int k = 0; k < hz.horizon; ++k) {
    StepForward(hz.steps[k], x, U.data() + hz.input_offset[k], &y);
    x = y;
    X->col(k + 1) = x;
  }
}

void StepWrench(const MpcHorizon& hz, const Eigen::VectorXd& U, int k, WrenchVector* w) {
  w->setZero();
  const SrbdStep& st = hz.steps[k];
  for (int s = 0; s < st.num_stance; ++s) {
    const int leg = st.stance_leg[s];
    const FootInputVector u = U.segment<kFootInputs>(hz.input_offset[k] + kFootInputs * s);
    Vec3 F, M;
    FootWrenchWorld(st.R_WF[s], u, &F, &M);
    w->segment<3>(3 * leg) = F;
    w->segment<3>(6 + 3 * leg) = M;
  }
}

double HorizonCost(const MpcHorizon& hz, const Eigen::VectorXd& U) {
  StateVector x = hz.x0, y;
  double cost = 0.0;
  for (int k = 0; k < hz.horizon; ++k) {
    const SrbdStep& st = hz.steps[k];
    StepForward(st, x, U.data() + hz.input_offset[k], &y);
    x = y;
    const StateVector e = x - hz.x_ref.col(k + 1);
    cost += e.dot(hz.q.cwiseProduct(e));
    for (int s = 0; s < st.num_stance; ++s) {
      FootInputVector u = U.segment<kFootInputs>(hz.input_offset[k] + kFootInputs * s);
      u[kFz] -= hz.nominal_fz[k];
      cost += u.dot(hz.r[st.stance_leg[s]].cwiseProduct(u));
    }
  }
  return cost;
}

}  // namespace hector::mpc

#include "hector/control/payload_estimator.h"

#include <algorithm>
#include <cmath>

#include "hector/common/error.h"

namespace hector::control {
namespace {

// cross-product matrix: Skew(a) b = a x b
Mat3 Skew(const Vec3& a) {
  Mat3 s;
  s << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return s;
}

}  // namespace

PayloadEstimator::PayloadEstimator(const model::RobotModel& model,
                                   const PayloadEstimatorConfig& config, double dt)
    : model_(&model), config_(config) {
  HECTOR_DEMAND(model.has_arms);
  HECTOR_DEMAND(dt > 0.0);
  lambda_ = std::exp(-dt / config.time_constant);
  beta_ = dt / (config.filter_time_constant + dt);
  Reset();
}

PayloadEstimator::LinkComJacobian PayloadEstimator::LinkCom(int arm, int link) const {
  // CoM of link `link` and its linear Jacobian in B from the arm kinematics in kin_:
  // column j <= link is a_j x (p_C - p_Lj)
  const model::ArmChain& chain = model_->arms[arm];
  LinkComJacobian out;
  out.p_BC = kin_.p_BL[link] + kin_.R_BL[link] * chain.links[link].inertia.p_LC;
  out.J.setZero();
  for (int j = 0; j <= link; ++j) {
    const Vec3 axis_B = kin_.R_BL[j] * chain.links[j].axis_L;
    out.J.col(j) = axis_B.cross(out.p_BC - kin_.p_BL[j]);
  }
  return out;
}

void PayloadEstimator::Reset() {
  s_ff_ = s_fy_ = 0.0;
  a_c_.setZero();
  b_c_.setZero();
  b_prior_.setZero();
  first_ = true;
  estimate_ = PayloadEstimate{};
}

void PayloadEstimator::Update(const PayloadEstimatorInput& in) {
  // the trunk origin's specific force in B: the IMU's, or gravity alone
  const Vec3 gravity_B = in.R_WB.transpose() * Vec3(0.0, 0.0, kGravity);
  const Vec3 f_B = config_.use_imu_acceleration ? in.accel_B : gravity_B;
  const Vec3 w_B = config_.use_trunk_rotation ? in.gyro_B : Vec3::Zero();

  // the filters start at the first input (at rest)
  const double tf = config_.filter_time_constant;
  if (first_) {
    f_f_ = f_B;
    w_f_ = w_B;
    for (int arm = 0; arm < kNumArms; ++arm) {
      qd_f_[arm] = in.qd[arm];
      model::ComputeArmKinematics(*model_, arm, in.q[arm], &kin_);
      v_f_[arm] = kin_.J_B.topRows<3>() * in.qd[arm];
      tau_f_[arm] = in.tau[arm];
      for (int i = 0; i < kArmJoints; ++i) v_link_f_[arm][i] = LinkCom(arm, i).J * in.qd[arm];
    }
    first_ = false;
  }
  f_f_ += beta_ * (f_B - f_f_);
  w_f_ += beta_ * (w_B - w_f_);
  const Vec3 alpha_B = (w_B - w_f_) / tf;
  // specific force of a point p (B) moving at v_rel, a_rel relative to the trunk
  const auto specific_force = [&](const Vec3& p, const Vec3& v_rel, const Vec3& a_rel) {
    return Vec3(f_f_ + alpha_B.cross(p) + w_f_.cross(w_f_.cross(p)) + 2.0 * w_f_.cross(v_rel) +
                a_rel);
  };

  // hand forces on the load from each arm's balance, tau - D qd - A qdd - links = J_v^T F
  // (damped least squares), on the filtered signals; the load's specific force at the hands
  Vec3 F_sum = Vec3::Zero();
  Vec3 M_sum = Vec3::Zero();
  Vec3 p_mid = Vec3::Zero();
  Vec3 phi = Vec3::Zero();
  const double mu2 = config_.jacobian_damping * config_.jacobian_damping;
  for (int arm = 0; arm < kNumArms; ++arm) {
    const model::ArmChain& chain = model_->arms[arm];
    model::ComputeArmKinematics(*model_, arm, in.q[arm], &kin_);
    Vec3 tau_net = in.tau[arm];
    Vec3 armature = Vec3::Zero();
    for (int j = 0; j < kArmJoints; ++j) {
      tau_net(j) -= chain.links[j].limits.damping * in.qd[arm](j);
      armature(j) = chain.links[j].limits.armature;
    }
    tau_f_[arm] += beta_ * (tau_net - tau_f_[arm]);
    qd_f_[arm] += beta_ * (in.qd[arm] - qd_f_[arm]);
    const Vec3 qdd_f = (in.qd[arm] - qd_f_[arm]) / tf;
    // the links' own gravity and inertial forces: m_k phi at each link CoM
    Vec3 tau_links = Vec3::Zero();
    for (int i = 0; i < kArmJoints; ++i) {
      const LinkComJacobian link = LinkCom(arm, i);
      const Vec3 v = link.J * in.qd[arm];
      v_link_f_[arm][i] += beta_ * (v - v_link_f_[arm][i]);
      const Vec3 a_rel = (v - v_link_f_[arm][i]) / tf;
      tau_links.noalias() += link.J.transpose() *
                             (chain.links[i].inertia.mass *
                              specific_force(link.p_BC, v_link_f_[arm][i], a_rel));
    }
    const Mat3 J_v = kin_.J_B.topRows<3>();
    const Vec3 v = J_v * in.qd[arm];
    v_f_[arm] += beta_ * (v - v_f_[arm]);
    phi += 0.5 * specific_force(kin_.p_BE, v_f_[arm], (v - v_f_[arm]) / tf);
    const Mat3 JJt = J_v * J_v.transpose() + mu2 * Mat3::Identity();
    const Vec3 F =
        JJt.ldlt().solve(J_v * (tau_f_[arm] - tau_links - armature.cwiseProduct(qdd_f)));
    F_sum += F;
    M_sum += kin_.p_BE.cross(F);
    p_mid += 0.5 * kin_.p_BE;
  }

  // mass: exponentially forgotten least squares of F_sum = m phi
  s_ff_ = lambda_ * s_ff_ + phi.squaredNorm();
  s_fy_ = lambda_ * s_fy_ + phi.dot(F_sum);
  const double mass = s_ff_ > 1e-9 ? std::clamp(s_fy_ / s_ff_, 0.0, config_.max_mass) : 0.0;

  // first moment c = m p_BO: M_sum = c x phi = -[phi]x c, plus the prior c = m p_mid
  // along phi only (the direction the moments cannot see)
  const Mat3 S = Skew(phi);
  const Mat3 P_phi = phi * phi.transpose();
  const double w2 = config_.offset_prior_weight * config_.offset_prior_weight;
  a_c_ = lambda_ * a_c_ + S.transpose() * S + w2 * P_phi;
  b_c_ = lambda_ * b_c_ - S.transpose() * M_sum;
  b_prior_ = lambda_ * b_prior_ + w2 * P_phi * p_mid;
  const Vec3 c = a_c_.ldlt().solve(b_c_ + mass * b_prior_);

  // pick and drop with hysteresis
  if (!estimate_.held && mass > config_.pick_mass) estimate_.held = true;
  if (estimate_.held && mass < config_.drop_mass) estimate_.held = false;
  estimate_.mass = mass;
  estimate_.p_B_hands = p_mid;
  estimate_.p_BO = mass > config_.drop_mass ? Vec3(c / mass) : p_mid;
  estimate_.F_hands_B = F_sum;
  estimate_.phi_B = phi;
}

}  // namespace hector::control

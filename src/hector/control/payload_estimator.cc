#include "hector/control/payload_estimator.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "hector/common/error.h"
#include "hector/control/chain_gravity.h"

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

void PayloadEstimator::Reset() {
  s_ff_ = s_fy_ = 0.0;
  a_c_.setZero();
  b_c_.setZero();
  b_prior_.setZero();
  first_ = true;
  estimate_ = PayloadEstimate{};
}

void PayloadEstimator::Update(const PayloadEstimatorInput& in) {
  // the load's specific force in B: the IMU's, or gravity alone
  const Vec3 gravity_B = in.R_WB.transpose() * Vec3(0.0, 0.0, kGravity);
  const Vec3 f_B = config_.use_imu_acceleration ? in.accel_B : gravity_B;
  const double f_norm = f_B.norm();
  // a rotation whose "up" is along f_B: the arm links' holding torques for that specific
  // force are ChainGravityTorque's at this orientation, scaled by |f| / g
  const Mat3 R_up = f_norm > 1e-6
                        ? Quat::FromTwoVectors(f_B / f_norm, Vec3::UnitZ()).toRotationMatrix()
                        : in.R_WB;
  const double f_scale = f_norm > 1e-6 ? f_norm / kGravity : 0.0;

  // the filters start at the first input (at rest)
  const double tf = config_.filter_time_constant;
  if (first_) {
    f_f_ = f_B;
    for (int arm = 0; arm < kNumArms; ++arm) {
      qd_f_[arm] = in.qd[arm];
      model::ComputeArmKinematics(*model_, arm, in.q[arm], &kin_);
      v_f_[arm] = kin_.J_B.topRows<3>() * in.qd[arm];
      tau_f_[arm] = in.tau[arm] - f_scale * ChainGravityTorque(model_->arms[arm], kin_, R_up);
    }
    first_ = false;
  }
  f_f_ += beta_ * (f_B - f_f_);

  // hand forces on the load from each arm's balance, tau - g - A qdd - D qd = J_v^T F (damped
  // least squares), on the filtered signals; the hands' acceleration in B likewise
  Vec3 F_sum = Vec3::Zero();
  Vec3 M_sum = Vec3::Zero();
  Vec3 p_mid = Vec3::Zero();
  Vec3 a_mid = Vec3::Zero();
  const double mu2 = config_.jacobian_damping * config_.jacobian_damping;
  for (int arm = 0; arm < kNumArms; ++arm) {
    const model::ArmChain& chain = model_->arms[arm];
    model::ComputeArmKinematics(*model_, arm, in.q[arm], &kin_);
    Vec3 tau_net = in.tau[arm] - f_scale * ChainGravityTorque(chain, kin_, R_up);
    Vec3 armature = Vec3::Zero();
    for (int j = 0; j < kArmJoints; ++j) {
      tau_net(j) -= chain.links[j].limits.damping * in.qd[arm](j);
      armature(j) = chain.links[j].limits.armature;
    }
    tau_f_[arm] += beta_ * (tau_net - tau_f_[arm]);
    qd_f_[arm] += beta_ * (in.qd[arm] - qd_f_[arm]);
    const Vec3 qdd_f = (in.qd[arm] - qd_f_[arm]) / tf;
    const Mat3 J_v = kin_.J_B.topRows<3>();
    const Vec3 v = J_v * in.qd[arm];
    v_f_[arm] += beta_ * (v - v_f_[arm]);
    a_mid += 0.5 * (v - v_f_[arm]) / tf;
    const Mat3 JJt = J_v * J_v.transpose() + mu2 * Mat3::Identity();
    const Vec3 F = JJt.ldlt().solve(J_v * (tau_f_[arm] - armature.cwiseProduct(qdd_f)));
    F_sum += F;
    M_sum += kin_.p_BE.cross(F);
    p_mid += 0.5 * kin_.p_BE;
  }
  const Vec3 phi = f_f_ + a_mid;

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

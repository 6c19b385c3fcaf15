#include "hector/hw/transmission.h"

#include "hector/robot/robot_interface.h"

namespace hector::hw {
namespace {

constexpr int kKnee = 3;   // leg joint index of the knee (robot_interface.h order)
constexpr int kAnkle = 4;  // leg joint index of the ankle

}  // namespace

Transmission::Transmission(const TransmissionConfig& config) : config_(config) {
  ratio_.setConstant(config.gear);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    ratio_[robot::LegJointIndex(leg, kKnee)] = config.gear * config.knee_belt;
    ratio_[robot::LegJointIndex(leg, kAnkle)] = config.gear * config.ankle_linkage;
  }
  coupling_ = config.gear * config.ankle_linkage * config.ankle_knee_coupling;
}

void Transmission::JointToMotorPosition(const JointVector& q, JointVector* theta) const {
  // theta = G q: diagonal, plus the ankle motor's share of the knee angle
  *theta = ratio_.cwiseProduct(q);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    (*theta)[robot::LegJointIndex(leg, kAnkle)] += coupling_ * q[robot::LegJointIndex(leg, kKnee)];
  }
}

void Transmission::MotorToJointPosition(const JointVector& theta, JointVector* q) const {
  // q = G^-1 theta: the knee first, then the ankle relative to the shank
  *q = theta.cwiseQuotient(ratio_);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const int knee = robot::LegJointIndex(leg, kKnee);
    const int ankle = robot::LegJointIndex(leg, kAnkle);
    (*q)[ankle] = (theta[ankle] - coupling_ * (*q)[knee]) / ratio_[ankle];
  }
}

void Transmission::JointToMotorTorque(const JointVector& tau, JointVector* tau_m) const {
  // tau_m = G^-T tau: the knee motor also holds the ankle's reaction on the thigh
  *tau_m = tau.cwiseQuotient(ratio_);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const int knee = robot::LegJointIndex(leg, kKnee);
    const int ankle = robot::LegJointIndex(leg, kAnkle);
    (*tau_m)[knee] -= coupling_ * tau[ankle] / (ratio_[knee] * ratio_[ankle]);
  }
}

void Transmission::MotorToJointTorque(const JointVector& tau_m, JointVector* tau) const {
  // tau = G^T tau_m
  *tau = ratio_.cwiseProduct(tau_m);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const int knee = robot::LegJointIndex(leg, kKnee);
    const int ankle = robot::LegJointIndex(leg, kAnkle);
    (*tau)[knee] += coupling_ * tau_m[ankle];
  }
}

void Transmission::JointToMotorGains(const JointVector& k, JointVector* k_m) const {
  // (G^-T K G^-1)_ii = sum_j k_j (dq_j / dtheta_i)^2; dq_ankle / dtheta_knee = -c_a / (n_k n_a)
  *k_m = k.cwiseQuotient(ratio_.cwiseProduct(ratio_));
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const int knee = robot::LegJointIndex(leg, kKnee);
    const int ankle = robot::LegJointIndex(leg, kAnkle);
    const double d = coupling_ / (ratio_[knee] * ratio_[ankle]);
    (*k_m)[knee] += k[ankle] * d * d;
  }
}

void Transmission::MotorToJointGains(const JointVector& k_m, JointVector* k) const {
  // the ankle gain first (its motor sees it alone), then the knee's without the ankle's share
  *k = k_m.cwiseProduct(ratio_.cwiseProduct(ratio_));
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const int knee = robot::LegJointIndex(leg, kKnee);
    const int ankle = robot::LegJointIndex(leg, kAnkle);
    const double d = coupling_ / (ratio_[knee] * ratio_[ankle]);
    (*k)[knee] -= (*k)[ankle] * d * d * ratio_[knee] * ratio_[knee];
  }
}

void Transmission::JointToMotor(const robot::JointCommand& joint,
                                robot::JointCommand* motor) const {
  JointToMotorTorque(joint.tau_ff, &motor->tau_ff);
  JointToMotorPosition(joint.q_des, &motor->q_des);
  JointToMotorPosition(joint.qd_des, &motor->qd_des);
  JointToMotorGains(joint.kp, &motor->kp);
  JointToMotorGains(joint.kd, &motor->kd);
}

void Transmission::MotorToJoint(const robot::JointCommand& motor,
                                robot::JointCommand* joint) const {
  MotorToJointTorque(motor.tau_ff, &joint->tau_ff);
  MotorToJointPosition(motor.q_des, &joint->q_des);
  MotorToJointPosition(motor.qd_des, &joint->qd_des);
  MotorToJointGains(motor.kp, &joint->kp);
  MotorToJointGains(motor.kd, &joint->kd);
}

void Transmission::MotorToJoint(const robot::JointReading& motor,
                                robot::JointReading* joint) const {
  MotorToJointPosition(motor.q, &joint->q);
  MotorToJointPosition(motor.qd, &joint->qd);
  MotorToJointTorque(motor.tau, &joint->tau);
}

void Transmission::JointToMotor(const robot::JointReading& joint,
                                robot::JointReading* motor) const {
  JointToMotorPosition(joint.q, &motor->q);
  JointToMotorPosition(joint.qd, &motor->qd);
  JointToMotorTorque(joint.tau, &motor->tau);
}

}  // namespace hector::hw

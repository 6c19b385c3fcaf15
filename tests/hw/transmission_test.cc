#include "hector/hw/transmission.h"

#include <gtest/gtest.h>

#include <random>

#include "common/alloc_counter.h"
#include "hector/robot/robot_interface.h"

namespace hector::hw {
namespace {

JointVector Random(std::mt19937* rng, double lo, double hi) {
  std::uniform_real_distribution<double> u(lo, hi);
  JointVector v;
  for (int i = 0; i < kMaxJoints; ++i) v[i] = u(*rng);
  return v;
}

constexpr int kKnee = 3;
constexpr int kAnkle = 4;

TEST(TransmissionTest, RatiosOfHector) {
  const Transmission t;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    for (int j = 0; j < kLegJoints; ++j) {
      const double expected = j == kKnee ? 9.1 * 1.55 : 9.1;
      EXPECT_DOUBLE_EQ(t.ratio(robot::LegJointIndex(leg, j)), expected);
    }
  }
  for (int arm = 0; arm < kNumArms; ++arm) {
    for (int j = 0; j < kArmJoints; ++j)
      EXPECT_DOUBLE_EQ(t.ratio(robot::ArmJointIndex(arm, j)), 9.1);
  }
}

// the same actuator behind every joint (SPEC section 3): the joint peak torques and speeds of
// the paper map to one motor peak torque and one motor peak speed
TEST(TransmissionTest, PaperPeaksAreOneMotor) {
  const Transmission t;
  const int hip = robot::LegJointIndex(kLeft, 2);
  const int knee = robot::LegJointIndex(kLeft, kKnee);
  EXPECT_NEAR(33.5 / t.ratio(hip), 51.9 / t.ratio(knee), 0.01);  // 3.68 N m at the rotor
  EXPECT_NEAR(21.0 * t.ratio(hip), 13.6 * t.ratio(knee), 0.01 * 21.0 * t.ratio(hip));
}

TEST(TransmissionTest, AnkleMotorSetsTheFootAngleRelativeToTheThigh) {
  const Transmission t;
  JointVector q = JointVector::Zero();
  const int knee = robot::LegJointIndex(kRight, kKnee);
  const int ankle = robot::LegJointIndex(kRight, kAnkle);
  q[knee] = -1.2;
  q[ankle] = 0.5;
  JointVector theta;
  t.JointToMotorPosition(q, &theta);
  EXPECT_DOUBLE_EQ(theta[ankle], 9.1 * (0.5 - 1.2));
  EXPECT_DOUBLE_EQ(theta[knee], 9.1 * 1.55 * -1.2);
  // bending the knee with the ankle motor held turns the foot the other way at the ankle
  JointVector theta_bent = theta;
  theta_bent[knee] += 9.1 * 1.55 * 0.1;
  JointVector q_bent;
  t.MotorToJointPosition(theta_bent, &q_bent);
  EXPECT_NEAR(q_bent[knee], -1.1, 1e-12);
  EXPECT_NEAR(q_bent[ankle], 0.4, 1e-12);
  // without the coupling the ankle is a plain gear
  TransmissionConfig direct;
  direct.ankle_knee_coupling = 0.0;
  Transmission(direct).JointToMotorPosition(q, &theta);
  EXPECT_DOUBLE_EQ(theta[ankle], 9.1 * 0.5);
}

TEST(TransmissionTest, RoundTripsOfEveryQuantity) {
  std::mt19937 rng(11);
  for (const double coupling : {1.0, 0.0, -0.7}) {
    TransmissionConfig config;
    config.ankle_knee_coupling = coupling;
    config.ankle_linkage = coupling == -0.7 ? 1.3 : 1.0;
    const Transmission t(config);
    for (int trial = 0; trial < 100; ++trial) {
      const JointVector q = Random(&rng, -2, 2);
      JointVector m, back;
      t.JointToMotorPosition(q, &m);
      t.MotorToJointPosition(m, &back);
      EXPECT_TRUE(back.isApprox(q, 1e-12));
      const JointVector tau = Random(&rng, -50, 50);
      t.JointToMotorTorque(tau, &m);
      t.MotorToJointTorque(m, &back);
      EXPECT_TRUE(back.isApprox(tau, 1e-12));
      const JointVector k = Random(&rng, 0, 100);
      t.JointToMotorGains(k, &m);
      EXPECT_TRUE((m.array() >= 0).all());
      t.MotorToJointGains(m, &back);
      EXPECT_TRUE(back.isApprox(k, 1e-10));
    }
  }
}

// tau_m . qd_m = tau . qd for any torques and velocities (the transmission is lossless)
TEST(TransmissionTest, PowerIsConserved) {
  std::mt19937 rng(12);
  const Transmission t;
  for (int trial = 0; trial < 200; ++trial) {
    const JointVector tau = Random(&rng, -50, 50);
    const JointVector qd = Random(&rng, -20, 20);
    JointVector tau_m, qd_m;
    t.JointToMotorTorque(tau, &tau_m);
    t.JointToMotorPosition(qd, &qd_m);
    const double joint_power = tau.dot(qd);
    EXPECT_NEAR(tau_m.dot(qd_m), joint_power, 1e-9 * (1.0 + std::abs(joint_power)));
  }
}

// the knee motor holds the ankle's reaction: an ankle torque alone needs both motors
TEST(TransmissionTest, AnkleTorqueLoadsTheKneeMotor) {
  const Transmission t;
  JointVector tau = JointVector::Zero();
  const int knee = robot::LegJointIndex(kLeft, kKnee);
  const int ankle = robot::LegJointIndex(kLeft, kAnkle);
  tau[ankle] = 10.0;
  JointVector tau_m;
  t.JointToMotorTorque(tau, &tau_m);
  EXPECT_DOUBLE_EQ(tau_m[ankle], 10.0 / 9.1);
  EXPECT_DOUBLE_EQ(tau_m[knee], -10.0 / (9.1 * 1.55));
}

// each motor's gain is the stiffness it sees with the other motors held: a small motor
// displacement d theta_i gives the motor torque k_m,i d theta_i under the joint PD
TEST(TransmissionTest, MotorGainIsTheStiffnessSeenWithOthersHeld) {
  const Transmission t;
  std::mt19937 rng(13);
  const JointVector k = Random(&rng, 1, 100);
  JointVector k_m;
  t.JointToMotorGains(k, &k_m);
  for (int i = 0; i < kMaxJoints; ++i) {
    JointVector dtheta = JointVector::Zero();
    dtheta[i] = 1e-3;
    JointVector dq, tau, tau_m;
    t.MotorToJointPosition(dtheta, &dq);
    tau = -k.cwiseProduct(dq);
    t.JointToMotorTorque(tau, &tau_m);
    EXPECT_NEAR(-tau_m[i] / dtheta[i], k_m[i], 1e-9 * k_m[i]) << "motor " << i;
  }
}

TEST(TransmissionTest, CommandAndReadingRoundTripWithoutAllocation) {
  std::mt19937 rng(14);
  const Transmission t;
  robot::JointCommand joint;
  joint.tau_ff = Random(&rng, -30, 30);
  joint.q_des = Random(&rng, -1, 1);
  joint.qd_des = Random(&rng, -5, 5);
  joint.kp = Random(&rng, 0, 80);
  joint.kd = Random(&rng, 0, 3);
  robot::JointCommand motor, back;
  robot::JointReading reading, motor_reading, reading_back;
  reading.q = Random(&rng, -1, 1);
  reading.qd = Random(&rng, -10, 10);
  reading.tau = Random(&rng, -30, 30);
  test::AllocCounter counter;
  t.JointToMotor(joint, &motor);
  t.MotorToJoint(motor, &back);
  t.JointToMotor(reading, &motor_reading);
  t.MotorToJoint(motor_reading, &reading_back);
  EXPECT_EQ(counter.count(), 0);
  EXPECT_TRUE(back.tau_ff.isApprox(joint.tau_ff, 1e-12));
  EXPECT_TRUE(back.q_des.isApprox(joint.q_des, 1e-12));
  EXPECT_TRUE(back.qd_des.isApprox(joint.qd_des, 1e-12));
  EXPECT_TRUE(back.kp.isApprox(joint.kp, 1e-10));
  EXPECT_TRUE(back.kd.isApprox(joint.kd, 1e-10));
  EXPECT_TRUE(reading_back.q.isApprox(reading.q, 1e-12));
  EXPECT_TRUE(reading_back.qd.isApprox(reading.qd, 1e-12));
  EXPECT_TRUE(reading_back.tau.isApprox(reading.tau, 1e-12));
  EXPECT_NEAR(motor.kp[0], joint.kp[0] / (9.1 * 9.1), 1e-12);
}

}  // namespace
}  // namespace hector::hw

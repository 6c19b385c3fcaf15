// Physical test of the stance law (SPEC section 7): hold the humanoid quasi-static in double
// stance in MuJoCo with stance torques tau = -J^T w (+ leg gravity holding, joint damping) from
// a wrench split computed here, and compare the commanded wrench per foot with the plant's
// measured contact force and moment (ground truth, about the foot site).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include <Eigen/Dense>

#include "common/alloc_counter.h"
#include "control/control_test_util.h"
#include "hector/common/rotation.h"
#include "hector/control/arm_control.h"
#include "hector/control/joint_limits.h"
#include "hector/control/stance_leg.h"
#include "hector/model/kinematics.h"
#include "hector/robot/robot_interface.h"
#include "hector/sim/mujoco_plant.h"

namespace hector::control {
namespace {

using Split = Eigen::Matrix<double, 10, 1>;

// Balance wrench split for double stance: total wrench [F; M about the CoM] from a PD on the
// CoM and the trunk orientation, distributed over [F1; F2; M1_y, M1_z; M2_y, M2_z] (line feet:
// no foot-frame roll moment) by weighted least norm subject to the 6 balance equations.
struct BalanceSplit {
  double mass = 16.0;
  double kp_p = 600.0, kd_p = 120.0;  // N/m, N s/m
  double kp_R = 150.0, kd_R = 15.0;   // N m/rad, N m s/rad
  double moment_weight = 20.0;        // cost of foot moments relative to forces

  std::array<Vec6, kNumLegs> Compute(const Vec3& p_WC, const Vec3& v_WC, const Vec3& p_WC_des,
                                     const Mat3& R_WB, const Mat3& R_WB_des, const Vec3& w_W,
                                     const std::array<Vec3, kNumLegs>& p_WF,
                                     const std::array<Mat3, kNumLegs>& R_WF) const {
    Vec6 b;
    b.head<3>() = mass * kGravity * Vec3::UnitZ() + kp_p * (p_WC_des - p_WC) - kd_p * v_WC;
    b.tail<3>() = kp_R * test::RotationVector(R_WB_des * R_WB.transpose()) - kd_R * w_W;
    Eigen::Matrix<double, 6, 10> A = Eigen::Matrix<double, 6, 10>::Zero();
    for (int leg = 0; leg < kNumLegs; ++leg) {
      A.block<3, 3>(0, 3 * leg) = Mat3::Identity();
      A.block<3, 3>(3, 3 * leg) = Skew(p_WF[leg] - p_WC);
      A.block<3, 2>(3, 6 + 2 * leg) = R_WF[leg].rightCols<2>();
    }
    Split w_inv = Split::Ones();
    w_inv.tail<4>().setConstant(1.0 / moment_weight);
    const Eigen::Matrix<double, 10, 6> WA = w_inv.asDiagonal() * A.transpose();
    const Mat6 S = A * WA;
    const Split x = WA * S.ldlt().solve(b);
    std::array<Vec6, kNumLegs> wrench;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      wrench[leg].head<3>() = x.segment<3>(3 * leg);
      wrench[leg].tail<3>() = R_WF[leg].rightCols<2>() * x.segment<2>(6 + 2 * leg);
    }
    return wrench;
  }
};

sim::SimConfig NoiselessConfig() {
  sim::SimConfig c;
  c.imu.enabled = false;
  c.encoder.enabled = false;
  c.vio.enabled = false;
  return c;
}

struct StanceRun {
  double mg = 0.0;
  double max_force_err = 0.0;     // N, max over ticks, feet and components
  double max_moment_ratio = 0.0;  // m, max |M error| / F_z
  double com_error = 0.0;         // m, final |p_WC - p_WC_des|
  bool body_touched = false;
  int saturated_ticks = 0;
  std::int64_t allocations = 0;
  std::array<Vec3, kNumLegs> force{Vec3::Zero(), Vec3::Zero()};   // final measured
  std::array<Vec3, kNumLegs> moment{Vec3::Zero(), Vec3::Zero()};  // final measured
};

// Runs 1 s: the CoM target moves by com_offset (W) and the trunk pitches by `pitch` over the
// first 0.3 s (ramped, quasi-static), errors are measured after `settle` ticks.
StanceRun RunStance(const Vec3& com_offset, double pitch, bool gravity_compensation) {
  StanceRun run;
  const std::string path = test::ModelFile("hector_humanoid.xml");
  const model::RobotModel& m = test::Humanoid();
  sim::MujocoPlant plant(path, NoiselessConfig());
  plant.Reset("stand");
  EXPECT_EQ(plant.num_joints(), kMaxJoints);

  BalanceSplit split;
  split.mass = m.total_mass;
  EXPECT_NEAR(m.total_mass, plant.robot_mass(), 1e-6);
  StanceConfig stance;
  stance.joint_damping = 0.3;
  stance.gravity_compensation = gravity_compensation;
  ArmController arms(m, ArmConfig{});
  ArmInput arm_in;
  for (int arm = 0; arm < kNumArms; ++arm) {
    arm_in.q_des[arm] = model::ArmJointsOf(m.q_nominal, arm);
    arm_in.p_BE_des[arm] = arms.HandPosition(arm, arm_in.q_des[arm]);
  }
  ArmOutput arm_out;
  const JointLimiter limiter(m, LimitsConfig{});
  LimitsReport limits;

  robot::Sensors s;
  plant.ReadSensors(&s);
  const robot::GroundTruth& truth = plant.ground_truth();  // the plant's state, not a sensor
  const Vec3 p_WC_start = truth.p_WC;
  const Mat3 R_WB_start = RotationFromQuat(truth.quat_WB(0), truth.quat_WB(1),
                                         truth.quat_WB(2), truth.quat_WB(3));
  std::array<model::LegKinematics, kNumLegs> kin;
  // commanded wrenches of the last two ticks: the plant applies a command one tick late
  std::array<std::array<Vec6, kNumLegs>, 2> commanded{};
  const double mg = m.total_mass * kGravity;
  const int ticks = 1000;  // 1 s
  const int settle = 300;
  double max_force_err = 0.0;
  double max_moment_ratio = 0.0;
  int samples = 0;
  int saturated_ticks = 0;
  robot::JointCommand cmd;
  std::int64_t allocations = 0;
  Vec3 p_WC_des = p_WC_start;
  for (int tick = 0; tick < ticks; ++tick) {
    plant.ReadSensors(&s);
    // quasi-static ramp of the targets
    const double ramp = std::min(1.0, tick / 300.0);
    p_WC_des = p_WC_start + ramp * com_offset;
    const Mat3 R_WB_des = R_WB_start * RotY(ramp * pitch);
    const hector::test::AllocCounter counter;  // the controller part of the tick
    const Mat3 R_WB = RotationFromQuat(truth.quat_WB(0), truth.quat_WB(1),
                                       truth.quat_WB(2), truth.quat_WB(3));
    const Vec3 w_W = R_WB * truth.w_B;
    std::array<Vec3, kNumLegs> p_WF;
    std::array<Mat3, kNumLegs> R_WF;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      model::ComputeLegKinematics(m, leg, model::LegJointsOf(s.joints.q, leg), truth.p_WB, R_WB,
                                  &kin[leg]);
      p_WF[leg] = kin[leg].p_WE;
      R_WF[leg] = kin[leg].R_WE;
    }
    const std::array<Vec6, kNumLegs> wrench =
        split.Compute(truth.p_WC, truth.v_WC, p_WC_des, R_WB, R_WB_des, w_W, p_WF, R_WF);
    JointVector tau = JointVector::Zero();
    for (int leg = 0; leg < kNumLegs; ++leg) {
      tau.segment<kLegJoints>(leg * kLegJoints) =
          StanceLegTorque(stance, m, leg, kin[leg], R_WB, wrench[leg],
                          s.joints.qd.segment<kLegJoints>(leg * kLegJoints));
    }
    arm_in.R_WB = R_WB;
    for (int arm = 0; arm < kNumArms; ++arm) {
      arm_in.q[arm] = model::ArmJointsOf(s.joints.q, arm);
      arm_in.qd[arm] = model::ArmJointsOf(s.joints.qd, arm);
    }
    arms.Compute(arm_in, &arm_out);
    for (int arm = 0; arm < kNumArms; ++arm) {
      tau.segment<kArmJoints>(kLegJointsTotal + arm * kArmJoints) = arm_out.tau[arm];
    }
    limiter.Apply(s.joints.q, s.joints.qd, &tau, &limits);
    allocations += counter.count();
    if (limits.any_saturated()) ++saturated_ticks;
    cmd.tau_ff = tau;
    plant.WriteCommand(cmd);
    commanded[1] = commanded[0];
    commanded[0] = wrench;
    if (!plant.Advance()) {
      ADD_FAILURE() << "plant stopped";
      return run;
    }

    // compare the wrench applied in this tick with the measured contact wrench
    if (tick < settle) continue;
    ++samples;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      EXPECT_TRUE(truth.foot_contact[leg]);
      const Vec6& applied = commanded[1][leg];
      const Vec3 f_err = applied.head<3>() - truth.contact_force_W[leg];
      const Vec3 m_err = applied.tail<3>() - truth.contact_moment_W[leg];
      max_force_err = std::max(max_force_err, f_err.cwiseAbs().maxCoeff());
      max_moment_ratio = std::max(
          max_moment_ratio, m_err.cwiseAbs().maxCoeff() / truth.contact_force_W[leg].z());
    }
  }
  run.mg = mg;
  run.max_force_err = max_force_err;
  run.max_moment_ratio = max_moment_ratio;
  run.com_error = (truth.p_WC - p_WC_des).norm();
  run.body_touched = truth.body_touches_ground;
  run.saturated_ticks = saturated_ticks;
  run.allocations = allocations;
  run.force = truth.contact_force_W;
  run.moment = truth.contact_moment_W;
  std::printf("stance sim (CoM offset %.3f %.3f %.3f m, pitch %.2f rad, leg gravity %s): "
              "mg = %.2f N, %d samples\n"
              "  max |F_cmd - F_meas| per component = %.3f N = %.3f %% of mg (limit 5 %%)\n"
              "  max |M_cmd - M_meas| per component / F_z = %.5f m (limit 0.05 m)\n"
              "  final F_meas left (%.2f %.2f %.2f) right (%.2f %.2f %.2f) N\n"
              "  final M_meas left (%.3f %.3f %.3f) right (%.3f %.3f %.3f) N m\n"
              "  CoM error %.4f m, saturated ticks %d\n",
              com_offset.x(), com_offset.y(), com_offset.z(), pitch,
              gravity_compensation ? "held" : "not held", mg, samples, max_force_err,
              100.0 * max_force_err / mg, max_moment_ratio, run.force[0].x(), run.force[0].y(),
              run.force[0].z(), run.force[1].x(), run.force[1].y(), run.force[1].z(),
              run.moment[0].x(), run.moment[0].y(), run.moment[0].z(), run.moment[1].x(),
              run.moment[1].y(), run.moment[1].z(), run.com_error, saturated_ticks);
  return run;
}

void ExpectAgreement(const StanceRun& run) {
  EXPECT_LT(run.max_force_err, 0.05 * run.mg);
  EXPECT_LT(run.max_moment_ratio, 0.05);
  EXPECT_LT(run.com_error, 0.02);  // it held the stance
  EXPECT_FALSE(run.body_touched);
  EXPECT_EQ(run.saturated_ticks, 0);
  EXPECT_EQ(run.allocations, 0);  // kinematics, split, stance, arms and limits in the loop
}

TEST(StanceSimTest, CommandedAndMeasuredWrenchesAgreeInTheStandPose) {
  ExpectAgreement(RunStance(Vec3::Zero(), 0.0, true));
}

// the CoM shifted towards the left foot and forward, trunk pitched: unequal forces and
// non-zero foot moments
TEST(StanceSimTest, CommandedAndMeasuredWrenchesAgreeWithAShiftedCom) {
  const StanceRun run = RunStance(Vec3(0.015, 0.04, -0.02), 0.08, true);
  ExpectAgreement(run);
  EXPECT_GT(run.force[kLeft].z(), run.force[kRight].z() + 0.3 * run.mg);
  EXPECT_GT(std::abs(run.moment[kLeft].y()) + std::abs(run.moment[kRight].y()), 0.2);
}

// without holding the legs' own weight each foot sees a share of its leg's links on top of
// the commanded wrench (reported, the size depends on the model)
TEST(StanceSimTest, WithoutLegGravityHoldingTheFeetCarryTheLegWeight) {
  const StanceRun run = RunStance(Vec3::Zero(), 0.0, false);
  EXPECT_GT(run.max_force_err, 0.2);
}

}  // namespace
}  // namespace hector::control

#include "hector/sim/mujoco_plant.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <vector>

#include "common/alloc_counter.h"
#include "hector/common/error.h"
#include "sim/sim_test_models.h"

namespace hector::sim {
namespace {

using robot::JointCommand;
using robot::Sensors;

SimConfig NoiselessConfig() {
  SimConfig c;
  c.imu.enabled = false;
  c.encoder.enabled = false;
  c.vio.enabled = false;
  return c;
}

ModelPtr TestBiped() { return LoadModelString(test::TestBipedRobotXml(true), "test_biped"); }

/// Joint PD hold at the current joint angles (SPEC-like stand gains kp 200, kd 5).
JointCommand HoldCommand(const MujocoPlant& plant, double kp = 200.0, double kd = 5.0) {
  JointCommand c;
  c.q_des = plant.true_q();
  for (int j = 0; j < plant.num_joints(); ++j) {
    c.kp[j] = kp;
    c.kd[j] = kd;
  }
  return c;
}

bool HasKeyframe(const MujocoPlant& plant, const std::string& name) {
  for (const std::string& k : plant.keyframe_names()) {
    if (k == name) return true;
  }
  return false;
}

TEST(MujocoPlantTest, DetectsFormAndKeyframes) {
  MujocoPlant plant(TestBiped(), NoiselessConfig());
  EXPECT_EQ(plant.num_joints(), 10);
  EXPECT_FALSE(plant.is_humanoid());
  EXPECT_EQ(plant.substeps(), 2);
  EXPECT_NEAR(plant.robot_mass(), 13.0, 1e-9);
  EXPECT_TRUE(HasKeyframe(plant, "stand"));
  EXPECT_TRUE(HasKeyframe(plant, "crouch"));
  EXPECT_THROW(plant.Reset("no_such_key"), ConfigError);
  // started at "stand"
  EXPECT_NEAR(plant.true_q()[robot::LegJointIndex(kLeft, 3)], -1.0, 1e-12);
}

TEST(MujocoPlantTest, DetectsFormOfRepositoryModels) {
  const std::string humanoid = ModelPath("hector_humanoid.xml");
  const std::string biped = ModelPath("hector_biped.xml");
  ASSERT_TRUE(std::filesystem::exists(humanoid)) << "missing model " << humanoid;
  ASSERT_TRUE(std::filesystem::exists(biped)) << "missing model " << biped;
  MujocoPlant h(humanoid, NoiselessConfig());
  EXPECT_EQ(h.num_joints(), 16);
  EXPECT_TRUE(h.is_humanoid());
  MujocoPlant b(biped, NoiselessConfig());
  EXPECT_EQ(b.num_joints(), 10);
}

TEST(MujocoPlantTest, RejectsModelWithoutLegs) {
  const char* xml = R"(<mujoco><worldbody><body name="trunk"><freejoint/>
    <geom type="box" size="0.1 0.1 0.1"/></body></worldbody></mujoco>)";
  EXPECT_THROW(MujocoPlant(LoadModelString(xml, "nolegs"), NoiselessConfig()), ConfigError);
}

TEST(MujocoPlantTest, RejectsTimestepNotDividingThePeriod) {
  SimConfig c = NoiselessConfig();
  c.timestep = 0.0007;
  EXPECT_THROW(MujocoPlant(TestBiped(), c), ConfigError);
}

/// Runs `ticks` ticks of a PD hold and returns the final qpos.
std::vector<double> RunHold(MujocoPlant* plant, int ticks, std::vector<Sensors>* sensors) {
  const JointCommand hold = HoldCommand(*plant);
  for (int k = 0; k < ticks; ++k) {
    plant->WriteCommand(hold);
    EXPECT_TRUE(plant->Advance());
    if (sensors != nullptr) {
      Sensors s;
      plant->ReadSensors(&s);
      sensors->push_back(s);
    }
  }
  const mjData* d = plant->data();
  return std::vector<double>(d->qpos, d->qpos + plant->model()->nq);
}

TEST(MujocoPlantTest, DeterministicForASeed) {
  SimConfig c;  // full noise
  c.seed = 7;
  MujocoPlant a(TestBiped(), c);
  MujocoPlant b(TestBiped(), c);
  std::vector<Sensors> sa, sb;
  const std::vector<double> qa = RunHold(&a, 1000, &sa);
  const std::vector<double> qb = RunHold(&b, 1000, &sb);
  ASSERT_EQ(qa.size(), qb.size());
  EXPECT_EQ(std::memcmp(qa.data(), qb.data(), qa.size() * sizeof(double)), 0);
  EXPECT_EQ(a.ground_truth().p_WC, b.ground_truth().p_WC);
  EXPECT_EQ(a.ground_truth().contact_force_W[0], b.ground_truth().contact_force_W[0]);
  for (std::size_t k = 0; k < sa.size(); ++k) {
    ASSERT_EQ(sa[k].imu.gyro_B, sb[k].imu.gyro_B) << k;
    ASSERT_EQ(sa[k].imu.accel_B, sb[k].imu.accel_B) << k;
    ASSERT_EQ(sa[k].joints.q, sb[k].joints.q) << k;
    ASSERT_EQ(sa[k].vio.p_WB, sb[k].vio.p_WB) << k;
  }
  // a reset replays the same run
  a.Reset("stand");
  std::vector<Sensors> sa2;
  const std::vector<double> qa2 = RunHold(&a, 1000, &sa2);
  EXPECT_EQ(std::memcmp(qa.data(), qa2.data(), qa.size() * sizeof(double)), 0);
  EXPECT_EQ(sa.back().imu.gyro_B, sa2.back().imu.gyro_B);
}

TEST(MujocoPlantTest, DifferentSeedsGiveDifferentImuNoise) {
  SimConfig c;
  c.seed = 1;
  MujocoPlant a(TestBiped(), c);
  c.seed = 2;
  MujocoPlant b(TestBiped(), c);
  std::vector<Sensors> sa, sb;
  RunHold(&a, 10, &sa);
  RunHold(&b, 10, &sb);
  // the noise enters the sensors only, never the physics
  EXPECT_EQ(a.ground_truth().p_WB, b.ground_truth().p_WB);
  EXPECT_NE(sa.back().imu.gyro_B, sb.back().imu.gyro_B);
  EXPECT_NE(sa.back().imu.accel_B, sb.back().imu.accel_B);
}

TEST(MujocoPlantTest, CommandReachesTheActuatorsOneTickLater) {
  for (const int latency : {0, 1, 3}) {
    SimConfig c = NoiselessConfig();
    c.command_latency_ticks = latency;
    MujocoPlant plant(TestBiped(), c);
    const int j = robot::LegJointIndex(kLeft, 0);
    JointCommand cmd;
    cmd.tau_ff[j] = 5.0;
    plant.WriteCommand(cmd);
    for (int k = 0; k < latency; ++k) {
      ASSERT_TRUE(plant.Advance());
      EXPECT_EQ(plant.torque_record().applied[j], 0.0) << "latency " << latency << " tick " << k;
    }
    ASSERT_TRUE(plant.Advance());
    EXPECT_EQ(plant.torque_record().applied[j], 5.0) << "latency " << latency;
    Sensors s;
    plant.ReadSensors(&s);
    EXPECT_EQ(s.joints.tau[j], 5.0);
    EXPECT_EQ(plant.data()->ctrl[plant.actuator_id(j)], 5.0);
  }
}

TEST(MujocoPlantTest, TorqueSpeedEnvelope) {
  // motoring: limit falls linearly with speed
  EXPECT_DOUBLE_EQ(LimitTorqueSpeed(100.0, 0.0, 33.5, 21.0, true), 33.5);
  EXPECT_DOUBLE_EQ(LimitTorqueSpeed(100.0, 10.5, 33.5, 21.0, true), 16.75);
  EXPECT_DOUBLE_EQ(LimitTorqueSpeed(-100.0, -10.5, 33.5, 21.0, true), -16.75);
  EXPECT_DOUBLE_EQ(LimitTorqueSpeed(100.0, 30.0, 33.5, 21.0, true), 0.0);
  EXPECT_DOUBLE_EQ(LimitTorqueSpeed(10.0, 10.5, 33.5, 21.0, true), 10.0);
  // braking: full torque with full_braking, the same line without
  EXPECT_DOUBLE_EQ(LimitTorqueSpeed(-100.0, 10.5, 33.5, 21.0, true), -33.5);
  EXPECT_DOUBLE_EQ(LimitTorqueSpeed(-100.0, 10.5, 33.5, 21.0, false), -16.75);
  // knee line
  EXPECT_DOUBLE_EQ(LimitTorqueSpeed(100.0, 6.8, 51.9, 13.6, true), 25.95);
}

TEST(MujocoPlantTest, EnvelopeLimitsAFastJointInThePlant) {
  SimConfig c = NoiselessConfig();
  c.command_latency_ticks = 0;
  c.timestep = 0.001;  // one substep: the record's velocity is the one at the tick start
  MujocoPlant plant(TestBiped(), c);
  const int j = robot::LegJointIndex(kLeft, 0);  // hip yaw
  plant.mutable_data()->qvel[plant.model()->jnt_dofadr[mj_name2id(plant.model(), mjOBJ_JOINT,
                                                                   "left_hip_yaw")]] = 10.5;
  JointCommand cmd;
  cmd.tau_ff[j] = 30.0;
  plant.WriteCommand(cmd);
  ASSERT_TRUE(plant.Advance());
  EXPECT_NEAR(plant.torque_record().applied[j], 16.75, 1e-9);
  EXPECT_EQ(plant.torque_record().commanded[j], 30.0);
  EXPECT_TRUE(plant.torque_record().saturated[j]);
}

TEST(MujocoPlantTest, EnvelopeUsesTheModelsLimits) {
  // the MJCF is the one owner of peak torque and speed: a slower knee in the MJCF (10 rad/s
  // instead of 13.6) is what the plant's envelope applies, through its RobotModel
  std::string xml = test::TestBipedRobotXml(true);
  const std::string from = "data=\"21.0 21.0 21.0 13.6 21.0\"";
  ASSERT_NE(xml.find(from), std::string::npos);
  xml.replace(xml.find(from), from.size(), "data=\"21.0 21.0 21.0 10.0 21.0\"");
  SimConfig c = NoiselessConfig();
  c.command_latency_ticks = 0;
  c.timestep = 0.001;  // one substep: the record's velocity is the one at the tick start
  MujocoPlant plant(LoadModelString(xml, "slow_knee"), c);
  const int knee = robot::LegJointIndex(kRight, model::kKnee);
  const model::JointLimits& limits = model::JointLimitsOf(plant.robot_model(), knee);
  EXPECT_EQ(model::JointOf(plant.robot_model(), knee).joint_name, "right_knee");
  EXPECT_DOUBLE_EQ(limits.qd_max, 10.0);
  EXPECT_DOUBLE_EQ(limits.tau_max, 51.9);
  plant.mutable_data()->qvel[plant.model()->jnt_dofadr[mj_name2id(plant.model(), mjOBJ_JOINT,
                                                                   "right_knee")]] = 5.0;
  JointCommand cmd;
  cmd.tau_ff[knee] = 100.0;
  plant.WriteCommand(cmd);
  ASSERT_TRUE(plant.Advance());
  EXPECT_NEAR(plant.torque_record().applied[knee], 51.9 * (1.0 - 5.0 / 10.0), 1e-9);
}

TEST(MujocoPlantTest, CtrlrangeClamp) {
  SimConfig c = NoiselessConfig();
  c.actuator.torque_speed_envelope = false;
  c.command_latency_ticks = 0;
  MujocoPlant plant(TestBiped(), c);
  const int hip = robot::LegJointIndex(kLeft, 2);
  const int knee = robot::LegJointIndex(kRight, 3);
  const int ankle = robot::LegJointIndex(kRight, 4);
  JointCommand cmd;
  cmd.tau_ff[hip] = 100.0;
  cmd.tau_ff[knee] = -100.0;
  cmd.tau_ff[ankle] = 3.0;
  plant.WriteCommand(cmd);
  ASSERT_TRUE(plant.Advance());
  const TorqueRecord& r = plant.torque_record();
  EXPECT_EQ(r.applied[hip], 33.5);
  EXPECT_EQ(r.applied[knee], -51.9);
  EXPECT_EQ(r.applied[ankle], 3.0);
  EXPECT_EQ(r.commanded[hip], 100.0);
  EXPECT_EQ(r.commanded_max_abs[knee], 100.0);
  EXPECT_TRUE(r.saturated[hip]);
  EXPECT_TRUE(r.saturated[knee]);
  EXPECT_FALSE(r.saturated[ankle]);
  EXPECT_EQ(r.num_saturated(), 2);
}

TEST(MujocoPlantTest, ModelErrorChangesThePlantOnly) {
  // heavier trunk with a shifted CoM and weaker motors in the plant; the RobotModel the
  // controller gets keeps the model file's limits
  SimConfig c = NoiselessConfig();
  c.actuator.torque_speed_envelope = false;
  c.command_latency_ticks = 0;
  MujocoPlant nominal(TestBiped(), c);
  c.model_error.trunk_mass_scale = 1.1;
  c.model_error.trunk_com_offset_B = Vec3(0.02, -0.01, 0.0);
  c.model_error.trunk_inertia_scale = 1.5;
  c.model_error.motor_strength = 0.5;
  MujocoPlant plant(TestBiped(), c);
  const int b = plant.trunk_body();
  EXPECT_NEAR(plant.model()->body_mass[b], 1.1 * nominal.model()->body_mass[b], 1e-12);
  EXPECT_NEAR(plant.model()->body_ipos[3 * b], nominal.model()->body_ipos[3 * b] + 0.02, 1e-12);
  EXPECT_NEAR(plant.model()->body_ipos[3 * b + 1], nominal.model()->body_ipos[3 * b + 1] - 0.01,
              1e-12);
  EXPECT_NEAR(plant.model()->body_inertia[3 * b + 2],
              1.65 * nominal.model()->body_inertia[3 * b + 2], 1e-12);
  const int hip = robot::LegJointIndex(kLeft, 2);
  EXPECT_DOUBLE_EQ(model::JointLimitsOf(plant.robot_model(), hip).tau_max, 33.5);
  JointCommand cmd;
  cmd.tau_ff[hip] = 100.0;
  plant.WriteCommand(cmd);
  ASSERT_TRUE(plant.Advance());
  EXPECT_NEAR(plant.torque_record().applied[hip], 0.5 * 33.5, 1e-9);
}

TEST(MujocoPlantTest, AccelerometerAtRestMeasuresGravityUpInBodyFrame) {
  SimConfig c = NoiselessConfig();
  c.imu.orientation_sensor = true;  // the opt-in orientation sensor, checked here too
  MujocoPlant plant(TestBiped(), c);
  const double yaw = 0.7;
  JointVector q = plant.true_q();
  plant.Reset(q, Vec3(0.3, -0.2, 0.5262), Vec4(std::cos(yaw / 2), 0, 0, std::sin(yaw / 2)));
  RunHold(&plant, 1000, nullptr);
  Sensors s;
  plant.ReadSensors(&s);
  EXPECT_NEAR(s.imu.accel_B.x(), 0.0, 0.3);
  EXPECT_NEAR(s.imu.accel_B.y(), 0.0, 0.3);
  EXPECT_NEAR(s.imu.accel_B.z(), 9.81, 0.3);
  EXPECT_LT(s.imu.gyro_B.norm(), 0.1);
  ASSERT_TRUE(s.orientation.valid);
  const Quat q_WB(s.orientation.quat_WB[0], s.orientation.quat_WB[1], s.orientation.quat_WB[2],
                  s.orientation.quat_WB[3]);
  const Quat expected(Eigen::AngleAxisd(yaw, Vec3::UnitZ()));
  EXPECT_LT(q_WB.angularDistance(expected), 0.05);
}

TEST(MujocoPlantTest, GyroIsAngularVelocityInBodyFrame) {
  SimConfig c = NoiselessConfig();
  MujocoPlant plant(TestBiped(), c);
  // in the air, rolled and yawed, spinning about a known body axis
  const Quat q0 = Quat(Eigen::AngleAxisd(0.7, Vec3::UnitZ())) *
                  Quat(Eigen::AngleAxisd(0.4, Vec3::UnitX()));
  plant.Reset(plant.true_q(), Vec3(0, 0, 3.0), Vec4(q0.w(), q0.x(), q0.y(), q0.z()));
  const int dof = plant.model()->jnt_dofadr[plant.model()->body_jntadr[plant.trunk_body()]];
  const Vec3 w_B(0.5, 1.0, -0.8);
  for (int k = 0; k < 3; ++k) plant.mutable_data()->qvel[dof + 3 + k] = w_B[k];
  JointCommand hold = HoldCommand(plant);
  plant.WriteCommand(hold);
  ASSERT_TRUE(plant.Advance());
  Sensors s1, s2;
  plant.ReadSensors(&s1);
  EXPECT_FALSE(s1.orientation.valid);  // no orientation sensor unless asked for
  const robot::GroundTruth t1 = plant.ground_truth();
  plant.WriteCommand(hold);
  ASSERT_TRUE(plant.Advance());
  plant.ReadSensors(&s2);
  const robot::GroundTruth t2 = plant.ground_truth();
  // body-frame finite difference of the true orientation: q2 = q1 exp(w_B dt)
  const Quat q1(t1.quat_WB[0], t1.quat_WB[1], t1.quat_WB[2], t1.quat_WB[3]);
  const Quat q2(t2.quat_WB[0], t2.quat_WB[1], t2.quat_WB[2], t2.quat_WB[3]);
  const Eigen::AngleAxisd dq(q1.conjugate() * q2);
  const Vec3 w_fd = dq.axis() * dq.angle() / plant.control_period();
  const Vec3 w_mean = 0.5 * (s1.imu.gyro_B + s2.imu.gyro_B);
  EXPECT_LT((w_fd - w_mean).norm(), 0.02 * w_B.norm()) << w_fd.transpose() << " vs "
                                                        << w_mean.transpose();
  EXPECT_LT((s1.imu.gyro_B - w_B).norm(), 0.1 * w_B.norm());
  EXPECT_EQ(s1.imu.gyro_B, t1.w_B);
  // free fall: specific force near 0
  EXPECT_LT(s2.imu.accel_B.norm(), 0.5);
  EXPECT_FALSE(t2.foot_contact[0]);
}

/// Stands with a joint PD hold for 2 s and checks height, contact and force balance.
void CheckStanding(MujocoPlant* plant) {
  plant->Reset("stand");
  const double z0 = plant->ground_truth().p_WB.z();
  const Vec3 com0 = plant->ground_truth().p_WC;
  const JointCommand hold = HoldCommand(*plant);
  Vec3 force_sum = Vec3::Zero();
  int samples = 0;
  for (int k = 0; k < 2000; ++k) {
    plant->WriteCommand(hold);
    ASSERT_TRUE(plant->Advance());
    if (k >= 1000) {
      const robot::GroundTruth& t = plant->ground_truth();
      force_sum += t.contact_force_W[kLeft] + t.contact_force_W[kRight];
      ++samples;
    }
  }
  const robot::GroundTruth& t = plant->ground_truth();
  const double weight = plant->robot_mass() * 9.81;
  EXPECT_GT(t.p_WB.z(), z0 - 0.05);
  EXPECT_TRUE(t.foot_contact[kLeft]);
  EXPECT_TRUE(t.foot_contact[kRight]);
  EXPECT_FALSE(t.body_touches_ground);
  EXPECT_NEAR(t.terrain_height_below, 0.0, 1e-9);
  EXPECT_LT((t.p_WC - com0).head<2>().norm(), 0.02);
  const Vec3 mean_force = force_sum / samples;
  EXPECT_NEAR(mean_force.z(), weight, 0.05 * weight);  // the ground pushes up: + m g
  EXPECT_LT(mean_force.head<2>().norm(), 0.05 * weight);
  const Vec3 now = t.contact_force_W[kLeft] + t.contact_force_W[kRight];
  EXPECT_NEAR(now.z(), weight, 0.05 * weight);
  // each foot carries part of the weight, and the moment about the foot site is small
  for (int leg = 0; leg < kNumLegs; ++leg) {
    EXPECT_GT(t.contact_force_W[leg].z(), 0.2 * weight);
    EXPECT_LT(t.contact_moment_W[leg].norm(), 0.2 * weight * 0.1);
  }
}

TEST(MujocoPlantTest, StandsWithJointPdAndFeetCarryTheWeight) {
  MujocoPlant plant(TestBiped(), NoiselessConfig());
  CheckStanding(&plant);
}

TEST(MujocoPlantTest, RepositoryHumanoidStandsWithJointPd) {
  const std::string path = ModelPath("hector_humanoid.xml");
  ASSERT_TRUE(std::filesystem::exists(path)) << "missing model " << path;
  MujocoPlant plant(path, NoiselessConfig());
  ASSERT_TRUE(HasKeyframe(plant, "stand")) << path << " has no 'stand' keyframe";
  EXPECT_NEAR(plant.robot_mass(), 16.0, 0.2);
  CheckStanding(&plant);
}

TEST(MujocoPlantTest, RepositoryBipedStandsWithJointPd) {
  const std::string path = ModelPath("hector_biped.xml");
  ASSERT_TRUE(std::filesystem::exists(path)) << "missing model " << path;
  MujocoPlant plant(path, NoiselessConfig());
  ASSERT_TRUE(HasKeyframe(plant, "stand")) << path << " has no 'stand' keyframe";
  CheckStanding(&plant);
}

TEST(MujocoPlantTest, TrunkOnTheFloorIsABodyContact) {
  MujocoPlant plant(TestBiped(), NoiselessConfig());
  // lying on its back: pitched by -90 deg, trunk box touching the floor
  const Quat q(Eigen::AngleAxisd(-std::numbers::pi / 2, Vec3::UnitY()));
  plant.Reset(JointVector::Zero(), Vec3(0, 0, 0.065), Vec4(q.w(), q.x(), q.y(), q.z()));
  EXPECT_FALSE(plant.ground_truth().body_touches_ground);
  RunHold(&plant, 150, nullptr);
  EXPECT_TRUE(plant.ground_truth().body_touches_ground);
}

TEST(MujocoPlantTest, DisturbanceMovesTheRobotInThePushedDirection) {
  for (const Vec3& dir : {Vec3(1, 0, 0), Vec3(0, -1, 0)}) {
    MujocoPlant pushed(TestBiped(), NoiselessConfig());
    MujocoPlant still(TestBiped(), NoiselessConfig());
    Disturbance push;
    push.t = 0.2;
    push.duration = 0.1;
    push.force_W = 40.0 * dir;
    pushed.SetDisturbances({push});
    pushed.Reset("stand");
    RunHold(&pushed, 400, nullptr);
    RunHold(&still, 400, nullptr);
    const Vec3 moved = pushed.ground_truth().p_WC - still.ground_truth().p_WC;
    EXPECT_GT(moved.dot(dir), 0.005) << moved.transpose();
    const Vec3 v = pushed.ground_truth().v_WC - still.ground_truth().v_WC;
    EXPECT_GT(v.dot(dir), 0.0);
  }
}

TEST(MujocoPlantTest, UnknownDisturbanceBodyIsAConfigError) {
  MujocoPlant plant(TestBiped(), NoiselessConfig());
  Disturbance push;
  push.body = "no_such_body";
  EXPECT_THROW(plant.SetDisturbances({push}), ConfigError);
}

TEST(MujocoPlantTest, DivergingSimulationThrowsInsteadOfHanging) {
  MujocoPlant plant(TestBiped(), NoiselessConfig());
  mjData* d = plant.mutable_data();
  for (int i = 0; i < plant.model()->nv; ++i) d->qvel[i] = 1e12;
  EXPECT_THROW(plant.Advance(), MujocoError);
  EXPECT_FALSE(plant.Advance());  // gone until Reset
  plant.Reset("stand");
  EXPECT_TRUE(plant.Advance());
}

// Forces mju_error inside mj_step through the control callback (MJ MujocoErrorTestGuard idea:
// the handler installed by sim/ turns it into MujocoError).
int g_error_countdown = -1;
void ErrorInControlCallback(const mjModel*, mjData*) {
  if (g_error_countdown > 0 && --g_error_countdown == 0) mju_error("forced test error");
}

struct ControlCallbackGuard {
  ControlCallbackGuard() { mjcb_control = ErrorInControlCallback; }
  ~ControlCallbackGuard() {
    mjcb_control = nullptr;
    g_error_countdown = -1;
  }
};

TEST(MujocoPlantTest, MujocoErrorBecomesAnExceptionAndTheDataIsReset) {
  MujocoPlant plant(TestBiped(), NoiselessConfig());
  ControlCallbackGuard guard;
  g_error_countdown = 5;
  try {
    for (int k = 0; k < 10; ++k) plant.Advance();
    FAIL() << "no exception";
  } catch (const MujocoError& e) {
    EXPECT_NE(std::string(e.what()).find("forced test error"), std::string::npos);
  }
  EXPECT_EQ(plant.data()->time, 0.0);
  EXPECT_FALSE(plant.Advance());
  plant.Reset("stand");
  EXPECT_TRUE(plant.Advance());
}

TEST(MujocoPlantTest, AdvanceDoesNotAllocate) {
  SimConfig c;  // all sensor models on
  MujocoPlant plant(TestBiped(), c);
  Disturbance push;
  push.t = 0.05;
  push.force_W = Vec3(10, 0, 0);
  plant.SetDisturbances({push});
  plant.Reset("stand");
  const JointCommand hold = HoldCommand(plant);
  Sensors s;
  for (int k = 0; k < 10; ++k) {  // warm up
    plant.WriteCommand(hold);
    plant.Advance();
    plant.ReadSensors(&s);
  }
  hector::test::AllocCounter counter;
  for (int k = 0; k < 1000; ++k) {
    plant.WriteCommand(hold);
    plant.Advance();
    plant.ReadSensors(&s);
  }
  EXPECT_EQ(counter.count(), 0);
}

TEST(MujocoPlantTest, MjStepDoesNotAllocateAfterMakeData) {
  ModelPtr m = TestBiped();
  DataPtr d(mj_makeData(m.get()));
  mj_resetDataKeyframe(m.get(), d.get(), 0);
  mj_step(m.get(), d.get());
  hector::test::AllocCounter counter;
  for (int k = 0; k < 1000; ++k) mj_step(m.get(), d.get());
  EXPECT_EQ(counter.count(), 0);
}

TEST(MujocoPlantTest, VioArrivesAt200HzWithLatency) {
  SimConfig c = NoiselessConfig();
  c.vio.enabled = true;
  c.vio.position_noise = 0.0;
  c.vio.velocity_noise = 0.0;
  c.vio.orientation_noise_deg = 0.0;
  c.vio.dropout_probability = 0.0;
  MujocoPlant plant(TestBiped(), c);
  const JointCommand hold = HoldCommand(plant);
  std::vector<Vec3> truth{plant.ground_truth().p_WB};  // index = tick
  int fresh = 0;
  for (int k = 0; k < 200; ++k) {
    plant.WriteCommand(hold);
    ASSERT_TRUE(plant.Advance());
    truth.push_back(plant.ground_truth().p_WB);
    Sensors s;
    plant.ReadSensors(&s);
    if (!s.vio.fresh) continue;
    ++fresh;
    EXPECT_NEAR(s.time - s.vio.stamp, 0.010, 1e-9);
    const int measured_tick = static_cast<int>(std::lround(s.vio.stamp / 0.001));
    EXPECT_EQ(measured_tick % 5, 0);
    EXPECT_LT((s.vio.p_WB - truth[measured_tick]).norm(), 1e-4);
  }
  EXPECT_EQ(fresh, 39);  // ticks 10, 15, ..., 200 (samples at 0, 5, ..., 190 ms + 10 ms)
}

TEST(MujocoPlantTest, EncodersQuantizeThroughTheGear) {
  SimConfig c = NoiselessConfig();
  c.encoder.enabled = true;
  MujocoPlant plant(TestBiped(), c);
  Sensors s;
  plant.ReadSensors(&s);
  const double res = 2.0 * std::numbers::pi / (16384 * 9.1);
  const int j = robot::LegJointIndex(kLeft, 2);
  EXPECT_LE(std::abs(s.joints.q[j] - plant.true_q()[j]), 0.5 * res + 1e-15);
  EXPECT_NEAR(std::remainder(s.joints.q[j], res), 0.0, 1e-12);
}

}  // namespace
}  // namespace hector::sim

// The product controller in closed loop with the MuJoCo plant: the state machine's transitions
// on the real robot (stand-up from a crouch, walk and back, fall -> damping, NaN -> damping)
// and the allocation-free control tick (SPEC sections 8, 10; STYLE.md section 5).
#include "hector/control/hector_controller.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>

#include "common/alloc_counter.h"
#include "control/control_test_util.h"
#include "hector/estimation/ground_truth_source.h"
#include "hector/io/config_io.h"
#include "hector/model/kinematics.h"
#include "hector/model/srbd_params.h"
#include "hector/sim/mujoco_plant.h"

namespace hector::control {
namespace {

struct Loop {
  sim::MujocoPlant plant;
  HectorController controller;
  robot::Sensors sensors;
  robot::JointCommand command;
  // these tests judge the controller on the simulator's state (the estimator's own closed
  // loop is tests/estimation and the scenario suite)
  estimation::GroundTruthSource truth_source{&plant.ground_truth()};
  estimation::BaseState base;

  explicit Loop(const std::string& keyframe,
                const std::function<void(ControllerConfig*)>& edit = nullptr)
      : plant(test::ModelFile("hector_humanoid.xml"), Config()) {
    plant.Reset(keyframe);
    const std::string dir = std::string(HECTOR_SOURCE_DIR) + "/config/";
    ControllerConfig cc;
    mpc::MpcConfig mc;
    GainsConfig gains;
    gait::GaitLibrary gaits;
    io::ReadOptions partial;
    partial.check_required = false;
    io::LoadYamlFile(dir + "controller.yaml", &cc, partial);
    io::LoadYamlFile(dir + "mpc.yaml", &mc, partial);
    io::LoadYamlFile(dir + "gains.yaml", &gains, partial);
    io::LoadYamlFile(dir + "gaits.yaml", &gaits, partial);
    if (edit) edit(&cc);
    controller.Setup(test::Humanoid(), cc, mc, gains, gaits, plant.control_period());
  }
  static sim::SimConfig Config() {
    sim::SimConfig c;
    c.imu.enabled = false;
    c.encoder.enabled = false;
    c.vio.enabled = false;
    return c;
  }
  // Runs for `seconds`; a sensor hook may corrupt the readings.
  void Run(double seconds, bool poison = false) {
    const int ticks = static_cast<int>(std::lround(seconds / plant.control_period()));
    for (int i = 0; i < ticks; ++i) {
      plant.ReadSensors(&sensors);
      if (poison) sensors.joints.q(3) = std::numeric_limits<double>::quiet_NaN();
      ASSERT_TRUE(truth_source.Update(sensors, controller.contact_hint(), &base));
      controller.Compute(sensors, base, &command);
      plant.WriteCommand(command);
      ASSERT_TRUE(plant.Advance());
    }
  }
};

TEST(HectorControllerTest, StandsUpFromACrouchIntoBalance) {
  Loop loop("crouch");
  const double z0 = loop.plant.ground_truth().p_WB.z();
  loop.Run(0.01);
  EXPECT_EQ(loop.controller.state(), FsmState::kStandUp);
  loop.Run(3.0);
  EXPECT_EQ(loop.controller.state(), FsmState::kBalance);
  const double z1 = loop.plant.ground_truth().p_WB.z();
  EXPECT_GT(z1, z0 + 0.1) << "the trunk rose from the crouch";
  EXPECT_NEAR(z1, test::Humanoid().nominal_trunk_height, 0.03);
  EXPECT_FALSE(loop.plant.ground_truth().body_touches_ground);
}

TEST(HectorControllerTest, WalksOnCommandAndReturnsToBalance) {
  Loop loop("stand");
  loop.Run(1.5);
  ASSERT_EQ(loop.controller.state(), FsmState::kBalance);
  OperatorCommand walk;
  walk.vx = 0.4;
  walk.gait = gait::GaitId::kWalk;
  loop.controller.SetCommand(walk);
  loop.Run(3.0);
  EXPECT_EQ(loop.controller.state(), FsmState::kWalk);
  EXPECT_GT(loop.plant.ground_truth().p_WC.x(), 0.6) << "it walked forward";
  loop.controller.SetCommand(OperatorCommand{});
  loop.Run(2.0);
  EXPECT_EQ(loop.controller.state(), FsmState::kBalance);
  EXPECT_GT(loop.plant.ground_truth().p_WB.z(), 0.45);
}

TEST(HectorControllerTest, FallEntersLatchedDamping) {
  Loop loop("stand");
  loop.Run(1.5);
  ASSERT_EQ(loop.controller.state(), FsmState::kBalance);
  // a shove no stance can resist: 200 N sideways for 0.4 s
  sim::Disturbance shove;
  shove.t = loop.plant.time();
  shove.duration = 0.4;
  shove.force_W = Vec3(0, 200, 0);
  loop.plant.SetDisturbances({shove});
  loop.Run(1.5);
  EXPECT_EQ(loop.controller.state(), FsmState::kDamping);
  // damping: no feed-forward torque, only joint damping
  EXPECT_EQ(loop.command.tau_ff.norm(), 0.0);
  EXPECT_GT(loop.command.kd(3), 0.0);
  loop.Run(0.5);
  EXPECT_EQ(loop.controller.state(), FsmState::kDamping) << "latched";
}

// A sustained push at the trunk in balance: the observer's estimate converges to the applied
// force (ground truth from the plant) in every horizontal direction, the MPC uses it, and the
// robot keeps balance with the CoM leaning into the push; after the push it comes back.
TEST(HectorControllerTest, ObserverEstimatesASustainedPushAndTheRobotLeansIntoIt) {
  for (const Vec3& push : {Vec3(0.0, 18.0, 0.0), Vec3(0.0, -18.0, 0.0), Vec3(15.0, 0.0, 0.0),
                           Vec3(-8.0, 0.0, 0.0)}) {
    Loop loop("stand");
    sim::Disturbance d;
    d.t = 1.5;
    d.duration = 1.2;
    d.force_W = push;
    loop.plant.SetDisturbances({d});
    loop.Run(1.5);
    ASSERT_EQ(loop.controller.state(), FsmState::kBalance);
    const Vec3 p_before = loop.controller.telemetry().p_WC;
    loop.Run(1.0);  // 1 s into the push: 10 time constants of the 10 rad/s observer
    const ControllerTelemetry& tm = loop.controller.telemetry();
    EXPECT_TRUE(tm.f_ext_used);
    EXPECT_NEAR((tm.f_ext_W.head<2>() - push.head<2>()).norm(), 0.0, 0.1 * push.norm())
        << "push " << push.transpose() << " estimate " << tm.f_ext_W.transpose();
    // leaning into the push: the CoM moved against the push direction
    const Vec2 moved = (tm.p_WC - p_before).head<2>();
    EXPECT_LT(moved.dot(push.head<2>().normalized()), -0.005) << push.transpose();
    loop.Run(2.5);  // push over, 2.3 s to recover
    EXPECT_EQ(loop.controller.state(), FsmState::kBalance);
    EXPECT_LT((loop.controller.telemetry().p_WC - p_before).head<2>().norm(), 0.01);
    EXPECT_LT(loop.controller.telemetry().f_ext_W.norm(), 0.1 * push.norm());
  }
}

// SPEC section 14, issue #12: the MPC's compute latency. A plan solved at tick k is applied
// from tick k + d; the MPC then starts from the state predicted over the delay. With a 10 ms
// delay the prediction balances as without delay (the trunk's pitch stays still); starting
// from the stale state instead, the stance rocks in a limit cycle (measured: pitch sd 0.008
// rad in quiet stance, and a lateral push later topples it; scenarios/push.yaml falls at
// 16.2 s without the prediction and passes with it).
TEST(HectorControllerTest, LatencyPredictionHandlesA10msDelay) {
  double pitch_sd[2] = {0.0, 0.0};
  bool damped[2] = {false, false};
  for (int predict = 0; predict < 2; ++predict) {
    Loop loop("stand", [&](ControllerConfig* cc) {
      cc->mpc_latency_s = 0.01;
      cc->mpc_latency_prediction = predict == 1;
    });
    loop.Run(2.0);
    ASSERT_EQ(loop.controller.state(), FsmState::kBalance) << "predict " << predict;
    // pitch of the trunk over 3 s of quiet stance (ground truth)
    double sum = 0.0, sum2 = 0.0;
    const int n = 300;
    for (int i = 0; i < n; ++i) {
      loop.Run(0.01);
      const Vec4& q = loop.plant.ground_truth().quat_WB;
      const double pitch = EulerZyxFromRotation(RotationFromQuat(q(0), q(1), q(2), q(3))).y();
      sum += pitch;
      sum2 += pitch * pitch;
      damped[predict] |= loop.controller.state() == FsmState::kDamping;
    }
    const double mean = sum / n;
    pitch_sd[predict] = std::sqrt(std::max(0.0, sum2 / n - mean * mean));
  }
  EXPECT_FALSE(damped[1]);
  EXPECT_LT(pitch_sd[1], 0.001) << "with the prediction";
  EXPECT_TRUE(damped[0] || pitch_sd[0] > std::max(0.003, 5.0 * pitch_sd[1]))
      << "without the prediction: pitch sd " << pitch_sd[0] << " rad, with it " << pitch_sd[1];
}

TEST(HectorControllerTest, NonFiniteSensorsEnterDamping) {
  Loop loop("stand");
  loop.Run(1.2);
  ASSERT_EQ(loop.controller.state(), FsmState::kBalance);
  loop.Run(0.002, /*poison=*/true);
  EXPECT_EQ(loop.controller.state(), FsmState::kDamping);
  EXPECT_TRUE(loop.command.tau_ff.allFinite());
  EXPECT_TRUE(loop.command.kd.allFinite());
}

// A link that stopped delivering: the controller gets the same (old) sensors every tick while
// the plant goes on. Within the allowed state age (5 ms) nothing happens; past it the state
// machine is in damping within 2 ticks.
TEST(HectorControllerTest, StaleStateEntersDampingWithinTwoTicks) {
  Loop loop("stand");
  loop.Run(1.2);
  ASSERT_EQ(loop.controller.state(), FsmState::kBalance);
  const double max_age = 0.005;  // config/controller.yaml
  const int allowed = static_cast<int>(std::lround(max_age / loop.plant.control_period()));
  const robot::Sensors held = loop.sensors;
  int damped_at = -1;
  for (int i = 1; i <= allowed + 2; ++i) {
    loop.controller.Compute(held, loop.base, &loop.command);
    loop.plant.WriteCommand(loop.command);
    ASSERT_TRUE(loop.plant.Advance());
    if (i <= allowed) {
      EXPECT_EQ(loop.controller.state(), FsmState::kBalance) << "state " << i << " ms old";
    }
    if (damped_at < 0 && loop.controller.state() == FsmState::kDamping) damped_at = i;
  }
  ASSERT_GT(damped_at, allowed);
  EXPECT_LE(damped_at, allowed + 2);
  EXPECT_EQ(loop.command.tau_ff.norm(), 0.0);
  // fresh state again: still latched without a reset
  loop.Run(0.05);
  EXPECT_EQ(loop.controller.state(), FsmState::kDamping);
}

// The way back: e-stop -> damping (50 ms: the knees give way, the robot still on its feet, as
// a robot put back on its feet); a reset request (one tick) -> passive -> stand up -> balance,
// and the robot stands at its nominal height again.
TEST(HectorControllerTest, ResetLeadsFromDampingBackToBalance) {
  Loop loop("stand");
  loop.Run(1.2);
  ASSERT_EQ(loop.controller.state(), FsmState::kBalance);
  OperatorCommand cmd;
  cmd.damp = true;
  loop.controller.SetCommand(cmd);
  loop.Run(0.03);
  ASSERT_EQ(loop.controller.state(), FsmState::kDamping);
  cmd = OperatorCommand{};
  loop.controller.SetCommand(cmd);
  loop.Run(0.02);
  const double z_damped = loop.plant.ground_truth().p_WB.z();
  EXPECT_LT(z_damped, test::Humanoid().nominal_trunk_height - 0.003) << "the knees gave way";
  EXPECT_EQ(loop.controller.state(), FsmState::kDamping) << "latched until a reset";
  cmd.reset = true;
  loop.controller.SetCommand(cmd);
  loop.Run(0.001);
  EXPECT_EQ(loop.controller.state(), FsmState::kPassive);
  cmd.reset = false;
  loop.controller.SetCommand(cmd);
  loop.Run(0.001);
  EXPECT_EQ(loop.controller.state(), FsmState::kStandUp);
  loop.Run(1.5);
  EXPECT_EQ(loop.controller.state(), FsmState::kBalance);
  loop.Run(1.0);
  EXPECT_EQ(loop.controller.state(), FsmState::kBalance);
  const double z = loop.plant.ground_truth().p_WB.z();
  EXPECT_NEAR(z, test::Humanoid().nominal_trunk_height, 0.03) << "sagged to " << z_damped;
}

// Issue #15 item 3: the payload the controller uses comes from the load schedule (held,
// m_o, every entry) and the hands' forward kinematics (r_o from the robot CoM, in B), and the
// MPC's horizon sees a pick and a drop coming.
TEST(HectorControllerTest, PayloadFromTheScheduleAndTheHandsIsAnticipatedByTheMpc) {
  Loop loop("stand");
  gait::LoadSchedule schedule;
  gait::LoadEntry box;
  box.pick_time = 1.6;
  box.drop_time = 2.0;
  box.mass = 3.0;
  box.offset_B = Vec3(0.02, 0.0, -0.01);
  schedule.Add(box);
  gait::LoadEntry can = box;
  can.pick_time = 2.2;
  can.drop_time = 9.0;
  can.num_breakpoints = 2;
  can.mass_profile[0] = Vec2(2.2, 0.5);
  can.mass_profile[1] = Vec2(3.2, 1.5);
  schedule.Add(can);
  loop.controller.SetLoadSchedule(schedule);
  loop.Run(1.45);
  ASSERT_EQ(loop.controller.state(), FsmState::kBalance);
  EXPECT_FALSE(loop.controller.payload().held);
  // the horizon from about 1.45 s: the 3 kg box weighs from the step at or after 1.6 s on
  const mpc::MpcHorizon& hz = loop.controller.mpc().horizon();
  const double m = loop.controller.mpc().params().mass;
  // (the observer's force estimate, constant over the horizon, is in every step's term)
  int first_held = -1;
  const double az0 = hz.steps[0].accel_affine.z();
  for (int k = 0; k < hz.horizon; ++k) {
    const double az = hz.steps[k].accel_affine.z();
    const bool held = std::abs(az - az0 + 3.0 * kGravity / m) < 1e-9;
    if (held && first_held < 0) first_held = k;
    if (!held) {
      EXPECT_NEAR(az, az0, 1e-9) << k;
    }
  }
  // the last update was at most one MPC period (5 ms) before 1.45 s
  const int expected = static_cast<int>(std::ceil((1.6 - 1.45) / hz.dt - 1e-9));
  EXPECT_GE(first_held, expected);
  EXPECT_LE(first_held, expected + 1);
  ASSERT_LT(expected + 1, hz.horizon) << "the pick is inside the horizon";
  loop.Run(0.2);
  const PayloadState& held = loop.controller.payload();
  EXPECT_TRUE(held.held);
  EXPECT_EQ(held.mass, 3.0);
  EXPECT_EQ(held.entry, 0);
  // r_o = hands' midpoint (FK of the measured arm joints) + offset - robot CoM, in B
  const model::RobotModel& robot = test::Humanoid();
  const JointVector& q = loop.sensors.joints.q;
  Vec3 mid = Vec3::Zero();
  for (int arm = 0; arm < kNumArms; ++arm) {
    model::ArmKinematics kin;
    model::ComputeArmKinematics(robot, arm, model::ArmJointsOf(q, arm), &kin);
    mid += 0.5 * kin.p_BE;
  }
  const Vec3 p_BC = model::ComputeMassProperties(robot, q).p_BC;
  EXPECT_LT((held.r_o_B - (mid + box.offset_B - p_BC)).norm(), 1e-9);
  EXPECT_GT(held.r_o_B.x(), 0.05) << "held in front of the CoM";
  // the second entry's mass profile, after the drop of the first
  loop.Run(1.0);
  EXPECT_EQ(loop.controller.payload().entry, 1);
  EXPECT_NEAR(loop.controller.payload().mass, 0.5 + (loop.sensors.time - 2.2), 0.002);
}

TEST(HectorControllerTest, ControlTickDoesNotAllocate) {
  Loop loop("stand");
  // a held payload with a varying mass on the MPC path (the controller's model only)
  gait::LoadSchedule schedule;
  gait::LoadEntry can;
  can.pick_time = 0.5;
  can.drop_time = 100.0;
  can.num_breakpoints = 2;
  can.mass_profile[0] = Vec2(0.5, 0.1);
  can.mass_profile[1] = Vec2(5.0, 0.3);
  schedule.Add(can);
  loop.controller.SetLoadSchedule(schedule);
  OperatorCommand walk;
  walk.vx = 0.3;
  walk.yaw_rate = 0.3;
  walk.gait = gait::GaitId::kWalk;
  loop.Run(1.2);
  loop.controller.SetCommand(walk);
  loop.Run(2.0);  // warm-up: every QP shape of the gait has been met (MPC shape cache)
  ASSERT_EQ(loop.controller.state(), FsmState::kWalk);
  std::int64_t allocations = 0;
  for (int i = 0; i < 2000; ++i) {
    loop.plant.ReadSensors(&loop.sensors);
    {
      hector::test::AllocCounter counter;
      ASSERT_TRUE(loop.truth_source.Update(loop.sensors, loop.controller.contact_hint(),
                                           &loop.base));
      loop.controller.Compute(loop.sensors, loop.base, &loop.command);
      allocations += counter.count();
    }
    loop.plant.WriteCommand(loop.command);
    ASSERT_TRUE(loop.plant.Advance());
  }
  EXPECT_EQ(allocations, 0) << "heap allocations in 2000 control ticks while walking";
}

}  // namespace
}  // namespace hector::control

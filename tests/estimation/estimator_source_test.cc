// The estimator as the controller's state source (src/hector/estimation/estimator_source.h), in
// closed loop with the MuJoCo plant seen through robot::RobotInterface alone: the controller
// and the estimator get what a robot has (IMU, encoders, torques, VIO) and never the ground
// truth, which only the test reads, to judge them.
#include "hector/estimation/estimator_source.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "common/alloc_counter.h"
#include "hector/common/rotation.h"
#include "hector/control/hector_controller.h"
#include "hector/robot/ground_truth.h"
#include "hector/scenario/runner.h"
#include "hector/sim/model_loader.h"
#include "hector/sim/mujoco_plant.h"

namespace hector::estimation {
namespace {

// The plant behind the robot interface only (what the hardware link also implements); the
// ground truth stays inside, for the test's judgement.
class InterfaceOnly final : public robot::RobotInterface {
 public:
  explicit InterfaceOnly(const scenario::RunConfig& config)
      : plant_(std::string(HECTOR_SOURCE_DIR) + "/models/hector_humanoid.xml", config.sim) {
    plant_.Reset("stand");
  }
  int num_joints() const override { return plant_.num_joints(); }
  double control_period() const override { return plant_.control_period(); }
  void ReadSensors(robot::Sensors* sensors) override { plant_.ReadSensors(sensors); }
  void WriteCommand(const robot::JointCommand& command) override { plant_.WriteCommand(command); }
  bool Advance() override { return plant_.Advance(); }
  // for the test's judgement and the known start pose only
  const robot::GroundTruth& truth() const { return plant_.ground_truth(); }
  const model::RobotModel& model() const { return plant_.robot_model(); }
  JointVector true_q() const { return plant_.true_q(); }

 private:
  sim::MujocoPlant plant_;
};

struct Errors {
  double max_position_m = 0.0;  // |p_WB estimate - truth|
  double velocity_rmse_mps = 0.0;
  double max_tilt_rad = 0.0;    // roll/pitch error
  double max_yaw_rad = 0.0;
  double walked_m = 0.0;
  bool fell = false;
  std::int64_t allocations = 0;  // in the estimator's updates after the warm-up
};

// Stands 2 s, walks at vx for walk_s, with the plant's default sensor noise and VIO.
Errors RunOnTheEstimate(double vx, double walk_s, bool vio,
                        const std::vector<sim::VioDropout>& dropouts = {},
                        std::vector<double>* error_m = nullptr) {
  scenario::RunConfig config = scenario::LoadDefaultConfig("");
  config.sim.vio.enabled = vio;
  config.sim.vio.dropouts = dropouts;
  config.estimator.vio.enabled = vio;
  InterfaceOnly robot(config);
  robot::RobotInterface& iface = robot;
  control::HectorController controller;
  controller.Setup(robot.model(), config.controller, config.mpc, config.gains, config.gaits,
                   iface.control_period());
  EstimatorSource source(robot.model(), config.estimator, iface.control_period());
  const robot::GroundTruth& t0 = robot.truth();
  source.Reset(0.0, t0.p_WB,
               RotationFromQuat(t0.quat_WB(0), t0.quat_WB(1), t0.quat_WB(2), t0.quat_WB(3)),
               robot.true_q());
  robot::Sensors sensors;
  robot::JointCommand command;
  BaseState base;
  Errors e;
  double v_sq = 0.0;
  int n = 0;
  const int ticks = static_cast<int>(std::lround((2.0 + walk_s) / iface.control_period()));
  const double x0 = t0.p_WB.x();
  for (int k = 0; k < ticks; ++k) {
    iface.ReadSensors(&sensors);
    if (k == 2000) {
      control::OperatorCommand walk;
      walk.vx = vx;
      walk.gait = gait::GaitId::kWalk;
      controller.SetCommand(walk);
    }
    {
      const hector::test::AllocCounter counter;
      EXPECT_TRUE(source.Update(sensors, controller.contact_hint(), &base));
      if (k > 100) e.allocations += counter.count();
    }
    controller.Compute(sensors, base, &command);
    iface.WriteCommand(command);
    if (!iface.Advance()) break;
    // judge the estimate of this tick against the truth it was read at
    const robot::GroundTruth& truth = robot.truth();
    if (truth.p_WB.z() < 0.3) e.fell = true;
    const Mat3 R_true = RotationFromQuat(truth.quat_WB(0), truth.quat_WB(1), truth.quat_WB(2),
                                         truth.quat_WB(3));
    const Vec3 rpy_err = EulerZyxFromRotation(R_true.transpose() * base.R_WB);
    e.max_tilt_rad = std::max({e.max_tilt_rad, std::abs(rpy_err.x()), std::abs(rpy_err.y())});
    e.max_yaw_rad = std::max(e.max_yaw_rad, std::abs(rpy_err.z()));
    e.max_position_m = std::max(e.max_position_m, (base.p_WB - truth.p_WB).norm());
    if (error_m != nullptr) error_m->push_back((base.p_WB - truth.p_WB).norm());
    v_sq += (base.v_WB - truth.v_WB).squaredNorm();
    ++n;
  }
  e.velocity_rmse_mps = std::sqrt(v_sq / std::max(1, n));
  e.walked_m = robot.truth().p_WB.x() - x0;
  return e;
}

TEST(EstimatorSourceTest, TheControllerWalksOnTheEstimateThroughTheRobotInterfaceAlone) {
  const Errors e = RunOnTheEstimate(0.5, 5.0, /*vio=*/true);
  EXPECT_FALSE(e.fell);
  EXPECT_GT(e.walked_m, 1.5);  // it walked, on the estimate
  EXPECT_LT(e.max_position_m, 0.05) << "walked " << e.walked_m << " m";
  EXPECT_LT(e.velocity_rmse_mps, 0.05);
  EXPECT_LT(e.max_tilt_rad, 0.02);
  EXPECT_LT(e.max_yaw_rad, 0.03);
  EXPECT_EQ(e.allocations, 0);
}

TEST(EstimatorSourceTest, WithoutVioThePositionFollowsLegOdometryAndVioImprovesTheVelocity) {
  const Errors legs = RunOnTheEstimate(0.5, 5.0, /*vio=*/false);
  EXPECT_FALSE(legs.fell);
  EXPECT_GT(legs.walked_m, 1.5);
  EXPECT_LT(legs.max_position_m, 0.02 * legs.walked_m + 0.02) << "walked " << legs.walked_m;
  EXPECT_LT(legs.velocity_rmse_mps, 0.05);
  // with VIO (0.02 m/s white velocity noise, 1 % drift): the fused velocity is better than the
  // legs' and IMU's alone (and than VIO's own 0.02), the position within VIO's drift + 3 cm
  const Errors fused = RunOnTheEstimate(0.5, 5.0, /*vio=*/true);
  EXPECT_LT(fused.velocity_rmse_mps, legs.velocity_rmse_mps);
  EXPECT_LT(fused.velocity_rmse_mps, 0.02);
  EXPECT_LT(fused.max_position_m, 0.01 * fused.walked_m + 0.03);
}

TEST(EstimatorSourceTest, ATwoSecondVioDropoutIsSurvivedWithoutAJump) {
  // VIO lost from 4 s to 6 s of a walk at 0.5 m/s (the walk starts at 2 s)
  std::vector<double> with_dropout, without_vio;
  const Errors e = RunOnTheEstimate(0.5, 6.0, true, {{4.0, 2.0}}, &with_dropout);
  RunOnTheEstimate(0.5, 6.0, false, {}, &without_vio);
  EXPECT_FALSE(e.fell);
  ASSERT_GT(with_dropout.size(), 7000u);
  ASSERT_GT(without_vio.size(), 7000u);
  // during the dropout the error grows no faster than with legs and IMU alone (+5 mm for the
  // VIO's noise at the start)
  const double growth = with_dropout[6000] - with_dropout[4000];
  const double growth_no_vio = without_vio[6000] - without_vio[4000];
  EXPECT_LT(growth, std::abs(growth_no_vio) + 0.005) << growth << " vs " << growth_no_vio;
  // when VIO returns, no jump: the error moves by less than 2 cm in any 0.1 s
  double max_move = 0.0;
  for (std::size_t k = 6000; k + 100 < with_dropout.size(); ++k) {
    max_move = std::max(max_move, std::abs(with_dropout[k + 100] - with_dropout[k]));
  }
  EXPECT_LT(max_move, 0.02);
}

TEST(EstimatorSourceTest, NonFiniteReadingsKeepTheLastEstimate) {
  const scenario::RunConfig config = scenario::LoadDefaultConfig("");
  const model::RobotModel robot =
      sim::LoadRobotModel(std::string(HECTOR_SOURCE_DIR) + "/models/hector_humanoid.xml");
  EstimatorSource source(robot, config.estimator, 1e-3);
  source.Reset(0.0, Vec3(0.0, 0.0, 0.59), Mat3::Identity(), robot.q_nominal);
  robot::Sensors sensors;
  sensors.num_joints = robot.num_joints();
  sensors.joints.q = robot.q_nominal;
  sensors.imu.accel_B = Vec3(0.0, 0.0, kGravity);  // at rest
  BaseState base;
  for (int k = 0; k < 100; ++k) {
    sensors.time = 1e-3 * (k + 1);
    ASSERT_TRUE(source.Update(sensors, {}, &base));
  }
  const BaseState before = base;
  EXPECT_LT((before.p_WB - Vec3(0.0, 0.0, 0.59)).norm(), 1e-3);
  // a NaN gyro, then a NaN encoder: not fused, the estimate stands (the controller sees the
  // readings themselves and goes to damping)
  sensors.imu.gyro_B.x() = std::numeric_limits<double>::quiet_NaN();
  ASSERT_TRUE(source.Update(sensors, {}, &base));
  sensors.imu.gyro_B.setZero();
  sensors.joints.q(3) = std::numeric_limits<double>::quiet_NaN();
  ASSERT_TRUE(source.Update(sensors, {}, &base));
  EXPECT_TRUE(base.p_WB.allFinite() && base.v_WB.allFinite() && base.R_WB.allFinite() &&
              base.w_W.allFinite());
  EXPECT_EQ(base.p_WB, before.p_WB);
  EXPECT_EQ(base.v_WB, before.v_WB);
  // and the filter goes on from there once the readings are finite again
  sensors.joints.q = robot.q_nominal;
  ASSERT_TRUE(source.Update(sensors, {}, &base));
  EXPECT_LT((base.p_WB - before.p_WB).norm(), 1e-3);
}

}  // namespace
}  // namespace hector::estimation

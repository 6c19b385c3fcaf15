// The controller's only door to a robot (SPEC section 2, STYLE.md section 1): sensors in,
// joint commands out. Implemented by the MuJoCo plant (sim/) and the hardware link (hw/).
// No MuJoCo types here.
//
// Joint order (both forms): left leg [hip yaw, hip roll, thigh, knee, ankle], right leg [same],
// then (humanoid only) left arm [shoulder yaw, shoulder pitch, elbow], right arm [same].
#pragma once

#include <array>
#include <cstdint>

#include "hector/common/types.h"

namespace hector::robot {

/// Index of joint j (0..4) of leg `leg` in the joint vectors.
constexpr int LegJointIndex(int leg, int j) { return leg * kLegJoints + j; }
/// Index of joint j (0..2) of arm `arm` (0 left, 1 right) in the joint vectors.
constexpr int ArmJointIndex(int arm, int j) { return kLegJointsTotal + arm * kArmJoints + j; }

/// 6-axis IMU on the trunk (site "imu"), 1 kHz. Body frame B = trunk frame. No orientation:
/// the state estimator (src/hector/estimation) computes it.
struct ImuReading {
  Vec3 gyro_B = Vec3::Zero();   // rad/s, angular velocity of B in W, expressed in B (+ noise, bias)
  Vec3 accel_B = Vec3::Zero();  // m/s^2, specific force (a - g) expressed in B (+ noise, bias)
};

/// An orientation sensor (an IMU with its own attitude filter). Opt-in plant option
/// (sim.imu.orientation_sensor), off in every test and scenario: `valid` false otherwise.
struct OrientationReading {
  bool valid = false;
  Vec4 quat_WB = Vec4(1, 0, 0, 0);  // orientation of B in W, (w, x, y, z) (+ noise)
};

/// Joint encoders and torque sensing.
struct JointReading {
  JointVector q = JointVector::Zero();    // rad
  JointVector qd = JointVector::Zero();   // rad/s
  JointVector tau = JointVector::Zero();  // N m, torque applied by the actuator last tick
};

/// Visual-inertial odometry pose (T265-like), 200 Hz, with latency. `fresh` is true only on
/// the tick a new measurement arrives; `stamp` is the time the measurement refers to.
struct VioReading {
  bool fresh = false;
  double stamp = 0.0;             // s
  Vec3 p_WB = Vec3::Zero();       // m, trunk origin in W
  Vec4 quat_WB = Vec4(1, 0, 0, 0);
  Vec3 v_WB = Vec3::Zero();       // m/s, trunk origin velocity in W
};

/// Everything the controller may read in one tick: what the hardware has, nothing else (the
/// simulator's ground truth is not here: sim::MujocoPlant::ground_truth(), robot/ground_truth.h).
struct Sensors {
  double time = 0.0;  // s since start
  int num_joints = 0; // 10 (biped) or 16 (humanoid)
  ImuReading imu;
  JointReading joints;
  VioReading vio;
  OrientationReading orientation;  // opt-in plant option; invalid by default
};

/// One tick of joint commands, as motor boards take them:
/// tau = tau_ff + kp (q_des - q) + kd (qd_des - qd), evaluated at the motor side each tick.
struct JointCommand {
  JointVector tau_ff = JointVector::Zero();  // N m
  JointVector q_des = JointVector::Zero();   // rad
  JointVector qd_des = JointVector::Zero();  // rad/s
  JointVector kp = JointVector::Zero();      // N m / rad
  JointVector kd = JointVector::Zero();      // N m s / rad
};

/// The robot as the controller sees it.
class RobotInterface {
 public:
  virtual ~RobotInterface() = default;
  /// 10 for the biped form, 16 for the humanoid form.
  virtual int num_joints() const = 0;
  /// Control period in seconds (1e-3).
  virtual double control_period() const = 0;
  /// Reads the latest sensors (no allocation).
  virtual void ReadSensors(Sensors* sensors) = 0;
  /// Sends the command for the next tick (no allocation).
  virtual void WriteCommand(const JointCommand& command) = 0;
  /// Advances one control period: the simulator steps physics, the hardware link waits for the
  /// next state packet. Returns false if the robot is gone (link lost, simulator error).
  virtual bool Advance() = 0;
};

}  // namespace hector::robot

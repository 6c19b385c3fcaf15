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

/// IMU on the trunk (site "imu"), 1 kHz. Body frame B = trunk frame.
struct ImuReading {
  Vec3 gyro_B = Vec3::Zero();   // rad/s, angular velocity of B in W, expressed in B (+ noise, bias)
  Vec3 accel_B = Vec3::Zero();  // m/s^2, specific force (a - g) expressed in B (+ noise, bias)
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

/// Simulator ground truth, for tests, metrics and the "cheater" state source. Hardware leaves
/// `valid` false.
struct GroundTruth {
  bool valid = false;
  Vec3 p_WB = Vec3::Zero();       // m, trunk origin
  Vec4 quat_WB = Vec4(1, 0, 0, 0);
  Vec3 v_WB = Vec3::Zero();       // m/s, trunk origin velocity in W
  Vec3 w_B = Vec3::Zero();        // rad/s, trunk angular velocity in B
  Vec3 p_WC = Vec3::Zero();       // m, whole-robot CoM
  Vec3 v_WC = Vec3::Zero();       // m/s, whole-robot CoM velocity
  std::array<Vec3, kNumLegs> p_WF{Vec3::Zero(), Vec3::Zero()};  // foot contact sites
  std::array<bool, kNumLegs> foot_contact{false, false};
  std::array<Vec3, kNumLegs> contact_force_W{Vec3::Zero(), Vec3::Zero()};   // N, ground on foot
  std::array<Vec3, kNumLegs> contact_moment_W{Vec3::Zero(), Vec3::Zero()};  // N m, about p_WF
  bool body_touches_ground = false;  // trunk/hip/thigh/arm geom in contact with floor/terrain
  double terrain_height_below = 0.0; // m, height of the terrain under the trunk origin
};

/// Everything the controller may read in one tick.
struct Sensors {
  double time = 0.0;  // s since start
  int num_joints = 0; // 10 (biped) or 16 (humanoid)
  ImuReading imu;
  JointReading joints;
  VioReading vio;
  GroundTruth truth;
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

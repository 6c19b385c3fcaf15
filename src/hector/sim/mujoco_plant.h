// The MuJoCo plant: robot::RobotInterface on top of MuJoCo 2.2.2 (SPEC sections 2, 10, 14).
//
// One Advance() is one control period: the command written one tick earlier (configurable
// latency) is evaluated per physics substep as a motor board would,
//   tau = tau_ff + kp (q_des - q) + kd (qd_des - qd),
// then limited by the torque-speed envelope and the actuator ctrlrange. After the substeps
// the data is brought to a consistent state (mj_forward at the new state) and the sensors
// (IMU, encoders, torques, VIO) and the ground truth are computed once, so ReadSensors() is a
// copy. Frames: trunk = B; MuJoCo's free-joint qvel[3:6] is already w_B (STYLE.md section 3).
//
// The plant builds the robot's model::RobotModel from the MJCF (sim/model_loader.h), the one
// owner of the joint facts: joints are found by the model's names (model::JointOf order =
// robot_interface.h order), actuators by the joint they drive, so the MJCF actuator order does
// not matter, and the torque-speed envelope uses the model's peak torque (ctrlrange x gear) and
// peak speed (hector_*_velocity_limit) per joint. Form: 10 driven joints (biped) or 16
// (humanoid).
//
// Nothing allocates in Advance() or ReadSensors() (tested). A MuJoCo error (mju_error) or a
// diverging simulation (MuJoCo's bad qpos/qvel/qacc reset) during Advance() throws
// MujocoError after resetting the mjData; later Advance() calls return false until Reset().
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "hector/model/robot_model.h"
#include "hector/robot/ground_truth.h"
#include "hector/robot/robot_interface.h"
#include "hector/sim/disturbance.h"
#include "hector/sim/mujoco_util.h"
#include "hector/sim/sensor_noise.h"
#include "hector/sim/sim_config.h"
#include "hector/sim/payload.h"
#include "hector/sim/terrain.h"

namespace hector::sim {

/// Torque-speed envelope (SPEC section 14): |tau| <= peak_torque (1 - |qd| / peak_speed),
/// never below 0; with `full_braking`, a torque opposing the velocity qd is limited by
/// peak_torque only. Returns the limited torque [N m].
double LimitTorqueSpeed(double tau, double qd, double peak_torque, double peak_speed,
                        bool full_braking);

/// Torques of the last control tick, for the "torques within limits" check (SPEC section 10).
struct TorqueRecord {
  JointVector commanded = JointVector::Zero();  // N m, before envelope and clamp, last substep
  JointVector applied = JointVector::Zero();    // N m, after envelope and clamp, last substep
  JointVector commanded_max_abs = JointVector::Zero();  // N m, max |commanded| over substeps
  std::array<bool, kMaxJoints> saturated{};     // envelope or clamp active in any substep
  /// Number of joints that saturated this tick.
  int num_saturated() const;
};

class MujocoPlant : public robot::RobotInterface {
 public:
  /// Loads the MJCF file (a full scene: robot plus floor), builds its RobotModel and resets
  /// to its "stand" keyframe (else its first keyframe, else qpos0). Throws ConfigError on a
  /// bad file, a model BuildRobotModel rejects, or a bad config.
  MujocoPlant(const std::string& model_path, const SimConfig& config);
  /// Takes ownership of a loaded model (robot plus floor) and builds its RobotModel.
  MujocoPlant(ModelPtr model, const SimConfig& config);
  /// Takes a terrain scene (model, the robot's RobotModel, robot keyframes, seesaw motion).
  MujocoPlant(Scene scene, const SimConfig& config);
  ~MujocoPlant() override = default;
  MujocoPlant(const MujocoPlant&) = delete;
  MujocoPlant& operator=(const MujocoPlant&) = delete;

  // robot::RobotInterface
  int num_joints() const override { return num_joints_; }
  double control_period() const override { return config_.control_period; }
  void ReadSensors(robot::Sensors* sensors) override;
  void WriteCommand(const robot::JointCommand& command) override;
  bool Advance() override;

  /// Resets to a keyframe by name (scene keyframes first, then the model's); the time, the
  /// noise models (reseeded from config.seed), the command history and the disturbance
  /// clock restart at 0. Throws ConfigError if the keyframe does not exist.
  void Reset(const std::string& keyframe);
  /// Resets to joint angles `q` [rad] (first num_joints() entries), zero velocity, trunk
  /// origin at p_WB [m] with orientation quat_WB (w, x, y, z).
  void Reset(const JointVector& q, const Vec3& p_WB, const Vec4& quat_WB);
  /// Sets the timed pushes (setup-time, allocates). Times are simulated time since Reset.
  void SetDisturbances(const std::vector<Disturbance>& disturbances);

  /// true for the 16-joint humanoid form.
  bool is_humanoid() const { return num_joints_ == kMaxJoints; }
  /// Simulated time [s] and control ticks since Reset.
  double time() const { return data_->time; }
  /// Total external push force [N] in W active at time() (scenario disturbances; ground truth
  /// for logs, never a sensor).
  Vec3 disturbance_force_W() const { return disturbances_.TotalForceAt(data_->time); }
  std::int64_t tick() const { return tick_; }
  /// Physics substeps per control tick.
  int substeps() const { return substeps_; }
  /// Mass [kg] of the robot (the trunk's subtree).
  double robot_mass() const { return robot_mass_; }
  /// The robot's model, built from the MJCF: joint names, limits, peak torques and speeds,
  /// chains and mass properties (what the controller is set up with).
  const model::RobotModel& robot_model() const { return robot_; }
  /// Ground truth of the current state, updated with the sensors (not part of the robot
  /// interface: for the scenario runner, the metrics and the ground-truth state source).
  const robot::GroundTruth& ground_truth() const { return truth_; }
  /// Torques of the last tick.
  const TorqueRecord& torque_record() const { return torque_record_; }
  /// The scene's payload bodies (payload.h): which one is held, picks that failed.
  const PayloadSet& payloads() const { return payloads_; }
  /// True joint positions [rad] and velocities [rad/s] (no encoder model).
  JointVector true_q() const;
  JointVector true_qd() const;
  /// IMU bias currently added by the noise model (for estimator tests).
  const ImuNoise& imu_noise() const { return imu_noise_; }
  const SimConfig& config() const { return config_; }
  /// Names of the keyframes Reset() accepts.
  std::vector<std::string> keyframe_names() const;
  /// For the viewer and video: the model and data (read-only; the viewer's perturbations use
  /// mutable_data()).
  const mjModel* model() const { return model_.get(); }
  const mjData* data() const { return data_.get(); }
  mjData* mutable_data() { return data_.get(); }
  /// Body id of the trunk and the MJCF ids of the driven joints / actuators.
  int trunk_body() const { return trunk_body_; }
  int actuator_id(int j) const { return actuator_id_[j]; }

 private:
  void Setup();
  // scales the trunk and the motors of the plant by config_.model_error (plant-side only)
  void ApplyModelError();
  void ClassifyGeoms();
  void ResetCommon();
  void ApplyMotorBoards(const robot::JointCommand& command, bool first_substep);
  void DriveSeesaw(double t);
  void CheckDivergence() const;
  void UpdateSensors();
  void ComputeGroundTruth(robot::GroundTruth* truth);
  double TerrainHeightBelow(const mjtNum* p_W) const;
  void RecoverFromError();

  SimConfig config_;
  ModelPtr model_;
  model::RobotModel robot_;
  DataPtr data_;
  std::vector<Keyframe> keyframes_;
  std::optional<SeesawMotion> seesaw_;
  std::vector<PayloadSpec> payload_specs_;  // from the scene
  PayloadSet payloads_;
  int seesaw_mocap_ = -1;
  double start_height_offset_ = 0.0;

  int num_joints_ = 0;
  int substeps_ = 1;
  int trunk_body_ = -1;
  int trunk_qpos_ = 0;  // qpos address of the trunk free joint
  int trunk_dof_ = 0;   // qvel address of the trunk free joint
  int imu_site_ = -1;
  Vec3 imu_v_prev_W_ = Vec3::Zero();  // m/s, IMU point velocity of the last tick
  bool imu_have_prev_ = false;
  double robot_mass_ = 0.0;
  std::array<int, kMaxJoints> qpos_adr_{};
  std::array<int, kMaxJoints> dof_adr_{};
  std::array<int, kMaxJoints> actuator_id_{};
  std::array<double, kMaxJoints> gear_{};
  std::array<double, kMaxJoints> peak_torque_{};
  std::array<double, kMaxJoints> peak_speed_{};
  std::array<int, kNumLegs> foot_site_{};

  // geom classes, by geom id
  // kGround: static terrain (world, welded and mocap bodies); kLooseGround: loose terrain
  // bodies (slats): feet stand on both, but a fall body touching a loose slat (one kicked up
  // against a thigh) is not a fall, only touching static terrain is
  enum GeomClass : unsigned char {
    kOther = 0, kGround, kLooseGround, kFootLeft, kFootRight, kFallBody, kRobot };
  std::vector<unsigned char> geom_class_;
  std::vector<int> ground_geoms_;  // static terrain geoms, for TerrainHeightBelow

  // command history for the latency: slot tick % size
  std::vector<robot::JointCommand> command_history_;
  robot::JointCommand latest_command_;
  std::int64_t tick_ = 0;
  bool failed_ = false;
  std::array<int, 3> warning_count_{};  // bad qpos, qvel, qacc at the start of a tick

  DisturbanceSet disturbances_;
  ImuNoise imu_noise_;
  EncoderModel encoders_;
  VioModel vio_;
  TorqueRecord torque_record_;
  robot::Sensors sensors_;
  robot::GroundTruth truth_;
};

}  // namespace hector::sim

// The trunk state estimator (SPEC section 9, issue #13 items 2 and 3): what a real robot knows
// (6-axis IMU, leg kinematics from the encoders, a contact estimate per foot, VIO samples with
// their stamps) turned into the trunk pose and velocity the controller runs on.
//
// Two parts:
//  - attitude: AttitudeFilter (attitude_filter.h), a complementary filter with gyro bias;
//    roll/pitch from gravity, yaw from VIO, a zero-rate bias update while standing still;
//  - a linear Kalman filter at 1 kHz in the style of the MIT Cheetah estimator (Bledt 2018),
//    state (StateIndex) x = [p_WB, v_WB, p_WF left, p_WF right, accel bias b_B] (15):
//      process  p += v dt + a dt^2 / 2, v += a dt, a_W = R_WB (accel_B - b_B) + g_W;
//               feet constant with noise scaled by (1 + (1 - trust) swing_inflation);
//      legs     p_WF - p_WB = R_WB p_BF (3 per foot), and the leg odometry
//               v_WB = -R_WB (v_BF + w_B x p_BF) (3 per foot), noise scaled like the feet; a
//               foot with trust 0 is free: its state is re-initialized from the kinematics
//               each tick and tells nothing about the trunk;
//      slip     a stance foot whose leg-odometry velocity innovation fails a chi-square gate
//               (3 dof, against the prior of this tick) is flagged, its measurement noise is
//               inflated by slip_inflation and its foot state is released like a swing foot;
//               it stays flagged until its innovation passes the lower slip_release gate;
//      VIO      pose and velocity at their stamp: the filter keeps, per tick, its posterior and
//               the inputs of that tick (ring buffer sized at Setup); a sample rewinds to the
//               tick of its stamp, is fused there and the ticks since are re-propagated (exact
//               for the linear filter). Position noise adds the VIO drift expected over
//               vio.drift_horizon_s at the current speed; each sample may move the position by
//               at most vio.max_position_step (so a return after a dropout re-anchors over
//               several samples, with no jump).
// The accelerometer bias is a state in B: z is observable from the legs whenever the trunk is
// upright; x and y are not separable from a tilt error while the trunk keeps its orientation
// (the tilt correction absorbs them), so their estimate is the bias the position filter sees.
#pragma once

#include <array>
#include <limits>
#include <vector>

#include "hector/common/types.h"
#include "hector/common/visit.h"
#include "hector/estimation/attitude_filter.h"
#include "hector/estimation/imu_gate.h"
#include "hector/robot/robot_interface.h"

namespace hector::estimation {

/// One leg this tick, from the encoders (the caller does the kinematics).
struct LegInput {
  Vec3 p_BF = Vec3::Zero();  // m, foot contact point relative to the trunk origin, in B
  Vec3 v_BF = Vec3::Zero();  // m/s, its velocity relative to the trunk, in B (J_B qd)
  double trust = 0.0;        // 0 swing/unknown .. 1 firm contact (the contact estimate)
};

/// What the estimator reads each 1 kHz tick.
struct EstimatorInput {
  double time = 0.0;                    // s
  Vec3 gyro_B = Vec3::Zero();           // rad/s, raw IMU (bias not removed)
  Vec3 accel_B = Vec3::Zero();          // m/s^2, raw specific force
  std::array<LegInput, kNumLegs> legs;
  robot::VioReading vio;                // fresh only on the tick a sample arrives
};

/// The estimator's output (frames W world z up, B trunk; F foot contact point).
struct Estimate {
  double time = 0.0;                    // s
  Vec3 p_WB = Vec3::Zero();             // m, trunk origin in W
  Mat3 R_WB = Mat3::Identity();         // trunk orientation
  Vec3 v_WB = Vec3::Zero();             // m/s, trunk origin velocity in W
  Vec3 w_B = Vec3::Zero();              // rad/s, bias-corrected body rate
  Vec3 gyro_bias_B = Vec3::Zero();      // rad/s
  Vec3 accel_bias_B = Vec3::Zero();     // m/s^2
  std::array<Vec3, kNumLegs> p_WF{Vec3::Zero(), Vec3::Zero()};  // the filter's foot positions
  std::array<bool, kNumLegs> slipping{false, false};  // stance foot rejected as slipping
  double vio_age_s = std::numeric_limits<double>::infinity();  // since the last fused stamp
  int vio_fused = 0;                    // VIO samples fused since Reset
  int vio_rejected = 0;                 // VIO samples older than the history (not fused)
  Vec3 position_std = Vec3::Zero();     // m, 1-sigma of p_WB from the covariance
  Vec3 velocity_std = Vec3::Zero();     // m/s, 1-sigma of v_WB
};

/// Noise and gains of the position/velocity filter (config/estimator.yaml).
struct KalmanConfig {
  double accel_noise = 0.1;          // m/s^1.5, process noise density on v (IMU + tilt error)
  double position_noise = 1e-3;      // m/s^0.5, process noise density on p
  double accel_bias_walk = 1e-3;     // m/s^2/s^0.5, bias random walk
  double accel_bias_init = 0.2;      // m/s^2, 1-sigma of the initial bias
  double foot_noise = 0.005;         // m/s^0.5, stance foot position random walk
  double swing_inflation = 1e3;      // noise factor (1 + (1 - trust) swing_inflation)
  double min_trust = 0.01;           // below: the foot is free (swing)
  double leg_position_noise = 0.003; // m, kinematic foot position 1-sigma per axis
  double leg_velocity_noise = 0.05;  // m/s, leg-odometry velocity 1-sigma per axis
  double slip_gate = 16.27;          // chi-square (3 dof) gate on the velocity innovation
  double slip_release = 6.25;        // a flagged foot is released below this (95 %, 3 dof)
  double slip_inflation = 1e4;       // noise factor on a slipping foot
  double initial_position_std = 0.02;  // m
  double initial_velocity_std = 0.05;  // m/s

  template <typename Archive>
  void Visit(Archive* a) {
    a->Visit("accel_noise", &accel_noise, "process noise density on velocity [m/s^1.5]",
             Range{1e-6, 100});
    a->Visit("position_noise", &position_noise, "process noise density on position [m/s^0.5]",
             Range{0, 10});
    a->Visit("accel_bias_walk", &accel_bias_walk, "accelerometer bias walk [m/s^2/s^0.5]",
             Range{0, 10});
    a->Visit("accel_bias_init", &accel_bias_init, "initial accelerometer bias 1-sigma [m/s^2]",
             Range{0, 10});
    a->Visit("foot_noise", &foot_noise, "stance foot random walk [m/s^0.5]", Range{1e-6, 10});
    a->Visit("swing_inflation", &swing_inflation, "noise factor 1 + (1 - trust) * this",
             Range{0, 1e9});
    a->Visit("min_trust", &min_trust, "trust below which a foot is free (swing)", Range{0, 1});
    a->Visit("leg_position_noise", &leg_position_noise, "kinematic foot position 1-sigma [m]",
             Range{1e-6, 1});
    a->Visit("leg_velocity_noise", &leg_velocity_noise, "leg odometry velocity 1-sigma [m/s]",
             Range{1e-6, 10});
    a->Visit("slip_gate", &slip_gate, "chi-square gate (3 dof) of the slip test",
             Range{0, 1e12});
    a->Visit("slip_release", &slip_release,
             "chi-square value below which a flagged foot is trusted again", Range{0, 1e12});
    a->Visit("slip_inflation", &slip_inflation, "noise factor on a slipping foot",
             Range{1, 1e12});
    a->Visit("initial_position_std", &initial_position_std, "initial position 1-sigma [m]",
             Range{1e-6, 100});
    a->Visit("initial_velocity_std", &initial_velocity_std, "initial velocity 1-sigma [m/s]",
             Range{1e-6, 100});
  }
};

/// How VIO samples are fused (config/estimator.yaml, key `estimator.vio`).
struct VioFusionConfig {
  bool enabled = true;               // fuse VIO samples (false: legs and IMU only)
  // 1-sigma per axis as the filter takes them: 4x and 5x the plant's white noise (5 mm,
  // 0.02 m/s), measured in closed loop (walk): with the plant's values VIO pulled the velocity
  // RMSE from 0.006 (legs and IMU alone) to 0.013 m/s; with these 0.0056
  double position_noise = 0.02;      // m
  double velocity_noise = 0.1;       // m/s
  double drift_per_distance = 0.01;  // m/m, VIO drift rate (adds to the position noise)
  double drift_horizon_s = 1.0;      // s, drift counted over this much travel at current speed
  double max_position_step = 0.002;  // m, largest position correction of one sample
  double history_s = 0.1;            // s, longest latency fused (older samples are rejected)
  bool fuse_yaw = true;              // correct the attitude's yaw from the VIO orientation

  template <typename Archive>
  void Visit(Archive* a) {
    a->Visit("enabled", &enabled, "fuse VIO samples");
    a->Visit("position_noise", &position_noise, "VIO position 1-sigma [m]", Range{1e-6, 10});
    a->Visit("velocity_noise", &velocity_noise, "VIO velocity 1-sigma [m/s]", Range{1e-6, 10});
    a->Visit("drift_per_distance", &drift_per_distance, "VIO drift per distance [m/m]",
             Range{0, 1});
    a->Visit("drift_horizon_s", &drift_horizon_s, "travel time the drift noise covers [s]",
             Range{0, 100});
    a->Visit("max_position_step", &max_position_step,
             "largest position correction per VIO sample [m]", Range{1e-6, 10});
    a->Visit("history_s", &history_s, "longest VIO latency fused [s]", Range{1e-3, 2});
    a->Visit("fuse_yaw", &fuse_yaw, "correct yaw from the VIO orientation");
  }
};

/// Everything the estimator is configured with (config/estimator.yaml).
struct EstimatorConfig {
  AttitudeConfig attitude;
  KalmanConfig kalman;
  VioFusionConfig vio;
  ImuGateConfig imu_gate;
  double still_speed = 0.02;     // m/s, leg speed below which (both feet trusted) the robot
                                 // stands still (zero-rate gyro bias update)
  double still_rate = 0.02;      // rad/s, bias-corrected rate below which it stands still
  double still_time = 0.2;       // s, how long both must hold
  bool compensate_linear_acceleration = true;  // tilt reference: accel minus R^T a_W (filter)
  double linear_acceleration_tau = 0.01;       // s, low-pass of the filter's acceleration

  template <typename Archive>
  void Visit(Archive* a) {
    a->Visit("attitude", &attitude, "attitude filter");
    a->Visit("kalman", &kalman, "position and velocity Kalman filter");
    a->Visit("vio", &vio, "VIO fusion");
    a->Visit("imu_gate", &imu_gate, "IMU spike rejection");
    a->Visit("still_speed", &still_speed, "standing-still leg speed threshold [m/s]",
             Range{0, 10});
    a->Visit("still_rate", &still_rate, "standing-still rate threshold [rad/s]", Range{0, 10});
    a->Visit("still_time", &still_time, "standing-still hold time [s]", Range{0, 100});
    a->Visit("compensate_linear_acceleration", &compensate_linear_acceleration,
             "remove the estimated trunk acceleration from the tilt reference");
    a->Visit("linear_acceleration_tau", &linear_acceleration_tau,
             "low-pass time constant of that acceleration [s]", Range{1e-4, 10});
  }
};

/// Indices of the Kalman state (15).
enum StateIndex : int {
  kPos = 0,         // p_WB, m
  kVel = 3,         // v_WB, m/s
  kFootLeft = 6,    // p_WF left, m
  kFootRight = 9,   // p_WF right, m
  kAccelBias = 12,  // b_B, m/s^2
  kNumStates = 15,
};

/// The state estimator (see the file comment). Setup() allocates the history; Reset() and
/// Update() do not allocate.
class StateEstimator {
 public:
  using StateVector = Eigen::Matrix<double, kNumStates, 1>;
  using StateMatrix = Eigen::Matrix<double, kNumStates, kNumStates>;

  /// Sizes the VIO history for the control period `dt` [s] (allocates).
  void Setup(const EstimatorConfig& config, double dt);
  /// Starts at a known pose, at rest: trunk origin p_WB, orientation R_WB, feet p_BF in B
  /// (the robot placed at the world origin frame on hardware; the scenario's initial pose in
  /// simulation). Biases start at zero.
  void Reset(double time, const Vec3& p_WB, const Mat3& R_WB,
             const std::array<Vec3, kNumLegs>& p_BF);
  /// One 1 kHz tick (no heap allocation).
  void Update(const EstimatorInput& in, Estimate* out);
  /// The last estimate.
  const Estimate& estimate() const { return estimate_; }
  /// The configuration in use.
  const EstimatorConfig& config() const { return config_; }
  /// The attitude filter (its gains and state, for tests and logs).
  const AttitudeFilter& attitude() const { return attitude_; }
  /// Covariance of the Kalman state.
  const StateMatrix& covariance() const;

 private:
  // one foot's measurement of one tick, as fused (replayed unchanged after a VIO rewind)
  struct LegMeasurement {
    Vec3 z_p_W = Vec3::Zero();  // R_WB p_BF
    Vec3 z_v_W = Vec3::Zero();  // leg-odometry trunk velocity
    double noise_scale = 1.0;   // factor on the measurement and foot process noise
    bool free = true;           // swing: foot re-initialized from the kinematics
  };
  // one tick of the filter: the inputs of its prediction and update, and its posterior
  struct Tick {
    double time = 0.0;
    Mat3 R_WB = Mat3::Identity();
    Vec3 accel_B = Vec3::Zero();
    std::array<LegMeasurement, kNumLegs> legs;
    StateVector x = StateVector::Zero();
    StateMatrix P = StateMatrix::Zero();
  };

  void Predict(const Tick& tick, StateVector* x, StateMatrix* P) const;
  void UpdateLegs(const Tick& tick, StateVector* x, StateMatrix* P) const;
  void FuseVio(const robot::VioReading& vio, double now);
  void WriteEstimate(const EstimatorInput& in, Estimate* out);

  EstimatorConfig config_;
  double dt_ = 1e-3;
  AttitudeFilter attitude_;
  ImuGate imu_gate_;
  std::vector<Tick> history_;  // ring, sized in Setup()
  int head_ = -1;              // newest tick
  int count_ = 0;              // valid ticks
  Estimate estimate_;
  double still_since_ = -1.0;  // s, time the standing-still condition began (-1: not still)
  bool still_ = false;
  std::array<Vec3, kNumLegs> v_BF_lp_{Vec3::Zero(), Vec3::Zero()};  // low-passed leg speeds
  Vec3 w_B_lp_ = Vec3::Zero();
  std::array<bool, kNumLegs> slip_latched_{false, false};  // slip flag of the last tick  // low-passed bias-corrected rate [rad/s]
  Vec3 v_prev_W_ = Vec3::Zero();
  Vec3 a_lin_W_ = Vec3::Zero();  // low-passed trunk acceleration from the filter [m/s^2]
  double last_vio_stamp_ = -std::numeric_limits<double>::infinity();
};

}  // namespace hector::estimation

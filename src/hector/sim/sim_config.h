// Configuration of the MuJoCo plant (SPEC section 14, STYLE.md section 8): physics and control
// timing, command latency, actuator envelope, sensor noise, VIO, friction. Defaults are the
// SPEC values; config/sim.yaml lists the same values.
#pragma once

#include <string>
#include <vector>

#include "hector/common/types.h"
#include "hector/common/visit.h"

namespace hector::sim {

/// How the plant limits the motor torque (SPEC sections 3 and 14). The limits themselves are
/// robot facts and live in the MJCF, read through the RobotModel: peak torque = motor
/// ctrlrange x gear (33.5 N m; knee 51.9 N m), peak speed = <numeric
/// hector_leg_velocity_limit / hector_arm_velocity_limit> (21.0 rad/s; knee 13.6 rad/s).
struct ActuatorConfig {
  bool torque_speed_envelope = true;  // limit torque by the torque-speed line
  bool full_braking_torque = true;    // torque opposing the velocity may reach peak (back-EMF helps)
  bool ctrlrange_clamp = true;        // clamp to the model's actuator ctrlrange afterwards

  template <typename Archive>
  void Visit(Archive* a) {
    a->Visit("torque_speed_envelope", &torque_speed_envelope,
             "peak torque (MJCF ctrlrange) falls linearly to 0 at peak speed (MJCF "
             "hector_*_velocity_limit)");
    a->Visit("full_braking_torque", &full_braking_torque,
             "torque opposing the joint velocity is limited by peak torque only");
    a->Visit("ctrlrange_clamp", &ctrlrange_clamp, "clamp to the MJCF actuator ctrlrange");
  }
};

/// IMU noise (SPEC section 14). White-noise values are per-sample standard deviations at the
/// control rate; random walks are in units per sqrt(s).
struct ImuNoiseConfig {
  bool enabled = true;
  double gyro_noise = 0.005;         // rad/s, white, per sample
  double gyro_bias_init = 0.002;     // rad/s, std of the initial bias per axis
  double gyro_bias_walk = 1e-4;      // rad/s/sqrt(s), bias random walk
  double accel_noise = 0.05;         // m/s^2, white, per sample
  double accel_bias_init = 0.05;     // m/s^2, std of the initial bias per axis
  double accel_bias_walk = 1e-3;     // m/s^2/sqrt(s)
  // an orientation sensor (an IMU with its own attitude filter): opt-in, off in every test
  // and scenario (the controller's orientation is the state estimator's)
  bool orientation_sensor = false;
  double orientation_noise_deg = 0.5;  // deg, std per axis of the orientation sensor

  template <typename Archive>
  void Visit(Archive* a) {
    a->Visit("enabled", &enabled, "add IMU noise and bias");
    a->Visit("gyro_noise", &gyro_noise, "gyro white noise std per sample [rad/s]", Range{0, 10});
    a->Visit("gyro_bias_init", &gyro_bias_init, "gyro initial bias std [rad/s]", Range{0, 10});
    a->Visit("gyro_bias_walk", &gyro_bias_walk, "gyro bias random walk [rad/s/sqrt(s)]",
             Range{0, 10});
    a->Visit("accel_noise", &accel_noise, "accelerometer white noise std [m/s^2]",
             Range{0, 100});
    a->Visit("accel_bias_init", &accel_bias_init, "accelerometer initial bias std [m/s^2]",
             Range{0, 100});
    a->Visit("accel_bias_walk", &accel_bias_walk,
             "accelerometer bias random walk [m/s^2/sqrt(s)]", Range{0, 100});
    a->Visit("orientation_sensor", &orientation_sensor,
             "deliver an orientation reading (opt-in; off in every test and scenario)");
    a->Visit("orientation_noise_deg", &orientation_noise_deg,
             "orientation sensor noise std per axis [deg]", Range{0, 90});
  }
};

/// Joint encoders: a motor-side encoder seen through the gear; velocity by finite differences
/// of the quantized position over one control period (SPEC section 14).
struct EncoderConfig {
  bool enabled = true;          // false: exact q and qd
  int bits = 14;                // motor encoder resolution
  double gear = 9.1;            // motor turns per joint turn, all joints but the knee
  double knee_gear = 14.105;    // 9.1 x 1.55 belt
  double velocity_noise = 0.0;  // rad/s, extra white noise on the finite-difference velocity

  template <typename Archive>
  void Visit(Archive* a) {
    a->Visit("enabled", &enabled, "quantize positions, finite-difference velocities");
    a->Visit("bits", &bits, "motor encoder bits", Range{4, 32});
    a->Visit("gear", &gear, "gear ratio of the non-knee joints", Range{1, 1000});
    a->Visit("knee_gear", &knee_gear, "gear ratio of the knee (motor to joint)", Range{1, 1000});
    a->Visit("velocity_noise", &velocity_noise, "extra velocity white noise std [rad/s]",
             Range{0, 100});
  }
};

/// A VIO outage: no sample measured in [t, t + duration) (tracking lost).
struct VioDropout {
  double t = 0.0;         // s, start
  double duration = 2.0;  // s

  template <typename Archive>
  void Visit(Archive* a) {
    a->VisitRequired("t", &t, "start of the outage [s]", Range{0, 1e6});
    a->Visit("duration", &duration, "length of the outage [s]", Range{0, 1e6});
  }
};

/// Visual-inertial odometry (T265-like) of the trunk pose (SPEC section 14).
struct VioConfig {
  bool enabled = true;
  double rate_hz = 200.0;                // measurement rate
  double latency = 0.010;                // s, delay from the measured instant to delivery
  double position_noise = 0.005;         // m, white, per axis
  double velocity_noise = 0.02;          // m/s, white, per axis
  double orientation_noise_deg = 0.2;    // deg, white, per axis
  double drift_per_distance = 0.01;      // position drift per metre travelled (1 %)
  double dropout_probability = 0.01;     // probability that a measurement is lost
  // outages of seconds (tracking lost): scheduled windows, and random ones starting at any
  // sample with probability outage_rate_hz / rate_hz, each outage_duration long
  std::vector<VioDropout> dropouts;
  double outage_rate_hz = 0.0;           // 1/s, mean rate of random outages (0: none)
  double outage_duration = 2.0;          // s, length of a random outage

  template <typename Archive>
  void Visit(Archive* a) {
    a->Visit("enabled", &enabled, "deliver VIO measurements");
    a->Visit("rate_hz", &rate_hz, "measurement rate [Hz]", Range{1, 1000});
    a->Visit("latency", &latency, "delivery latency [s]", Range{0, 1});
    a->Visit("position_noise", &position_noise, "position noise std [m]", Range{0, 1});
    a->Visit("velocity_noise", &velocity_noise, "velocity noise std [m/s]", Range{0, 10});
    a->Visit("orientation_noise_deg", &orientation_noise_deg, "orientation noise std [deg]",
             Range{0, 90});
    a->Visit("drift_per_distance", &drift_per_distance, "drift per distance travelled [m/m]",
             Range{0, 1});
    a->Visit("dropout_probability", &dropout_probability, "probability of a lost measurement",
             Range{0, 1});
    a->Visit("dropouts", &dropouts, "scheduled outages (no samples) [{t, duration}]");
    a->Visit("outage_rate_hz", &outage_rate_hz, "mean rate of random outages [1/s]",
             Range{0, 100});
    a->Visit("outage_duration", &outage_duration, "length of a random outage [s]",
             Range{0, 1e6});
  }
};

/// Model errors of the plant (issue #18 sweeps): the simulated robot differs from the MJCF that
/// the controller's RobotModel is built from, which stays nominal. Defaults leave the plant as
/// the model file says. Applied once at plant setup (MujocoPlant).
struct ModelErrorConfig {
  double trunk_mass_scale = 1.0;          // trunk body mass x this (its inertia scales with it)
  Vec3 trunk_com_offset_B = Vec3::Zero(); // m, added to the trunk CoM position, trunk frame B
  double trunk_inertia_scale = 1.0;       // trunk rotational inertia x this (on top of the mass)
  double motor_strength = 1.0;            // peak torque of every joint (envelope, ctrlrange) x this

  template <typename Archive>
  void Visit(Archive* a) {
    a->Visit("trunk_mass_scale", &trunk_mass_scale,
             "plant trunk mass / model trunk mass (inertia scales with it)", Range{0.1, 10.0});
    a->Visit("trunk_com_offset", &trunk_com_offset_B,
             "offset of the plant trunk CoM from the model's, trunk frame B [m]",
             Range{-0.5, 0.5});
    a->Visit("trunk_inertia_scale", &trunk_inertia_scale,
             "extra factor on the plant trunk's rotational inertia", Range{0.1, 10.0});
    a->Visit("motor_strength", &motor_strength,
             "plant peak torque / model peak torque, every joint", Range{0.1, 10.0});
  }
};

/// The whole plant configuration.
struct SimConfig {
  double timestep = 0.0005;       // s, physics step; 0 keeps the model's <option timestep>
  double control_period = 0.001;  // s, one Advance(); a multiple of the timestep
  int command_latency_ticks = 1;  // control ticks between WriteCommand and the actuators
  int seed = 1;                   // RNG seed of all noise (runs are deterministic per seed)
  double foot_friction = 0.0;     // sliding friction of the foot geoms; 0 keeps the model's
  ActuatorConfig actuator;
  ImuNoiseConfig imu;
  EncoderConfig encoder;
  VioConfig vio;
  ModelErrorConfig model_error;

  template <typename Archive>
  void Visit(Archive* a) {
    a->Visit("timestep", &timestep, "physics timestep [s], 0 = model's", Range{0, 1e-3});
    a->Visit("control_period", &control_period, "control period [s]", Range{1e-4, 0.1});
    a->Visit("command_latency_ticks", &command_latency_ticks,
             "ticks between a command and the actuators", Range{0, 100});
    a->Visit("seed", &seed, "noise RNG seed", Range{0, 2147483647.0});
    a->Visit("foot_friction", &foot_friction, "foot sliding friction, 0 = model's",
             Range{0, 10});
    a->Visit("actuator", &actuator, "actuator limits");
    a->Visit("imu", &imu, "IMU noise");
    a->Visit("encoder", &encoder, "joint encoders");
    a->Visit("vio", &vio, "visual-inertial odometry");
    a->Visit("model_error", &model_error,
             "plant differs from the controller's model: trunk mass, CoM, inertia, motor strength");
  }
};

/// Checks what the per-field ranges cannot: the control period is a whole multiple of the
/// physics timestep (`model_timestep` is used when config.timestep is 0). Throws ConfigError.
void ValidateSimConfig(const SimConfig& config, double model_timestep);

/// Number of physics substeps per control period.
int SubstepsPerTick(const SimConfig& config, double model_timestep);

}  // namespace hector::sim

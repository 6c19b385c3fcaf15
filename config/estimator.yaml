# State estimator settings (SPEC section 9, issue #13). Keys are the fields of
# estimation::EstimatorConfig (src/hector/estimation/state_estimator.h), values its defaults.
# The estimator is part of the controller: no scenario sets these (tests/scenario/
# scenario_files_test.cc). Design and measured accuracy: docs/estimation.md.
attitude:                     # complementary (Mahony-type) filter with gyro bias
  tilt_gain: 1.0              # rad/s per unit error: roll/pitch toward gravity, ~1 s
  tilt_bias_gain: 0.05        # rad/s^2 per unit error: roll/pitch gyro bias
  accel_gate: 2.0             # m/s^2: gravity weight falls to 0 at ||f| - g| = gate
  vio_yaw_gain: 0.02          # fraction of the VIO yaw error applied per sample
  vio_yaw_bias_gain: 0.002    # rad/s of yaw gyro bias per rad of error per sample
  zaru_gain: 2.0              # 1/s, gyro bias convergence while standing still
  history_s: 0.1              # s, yaw history (longest VIO latency it can fuse)
kalman:                       # linear KF: trunk position, velocity, feet, accel bias (15)
  accel_noise: 0.1            # m/s^1.5, process noise density on the velocity
  position_noise: 0.001       # m/s^0.5, process noise density on the position
  accel_bias_walk: 0.001      # m/s^2/s^0.5
  accel_bias_init: 0.2        # m/s^2, initial bias 1-sigma
  foot_noise: 0.005           # m/s^0.5, stance foot random walk
  swing_inflation: 1000.0     # noise factor 1 + (1 - trust) * this
  min_trust: 0.01             # below: the foot is free (swing)
  leg_position_noise: 0.003   # m, kinematic foot position 1-sigma
  leg_velocity_noise: 0.05    # m/s, leg odometry velocity 1-sigma
  slip_gate: 16.27            # chi-square (3 dof, 99.9 %) gate of the slip test
  slip_release: 6.25          # a flagged foot is trusted again below this (95 %)
  slip_inflation: 10000.0     # noise factor on a slipping foot
  initial_position_std: 0.02  # m
  initial_velocity_std: 0.05  # m/s
vio:                          # VIO fusion at the sample's stamp (rewind and re-propagation)
  enabled: true
  position_noise: 0.02        # m, 4x the plant's white noise: see state_estimator.h
  velocity_noise: 0.1         # m/s, 5x (closed-loop walk: velocity RMSE 0.013 -> 0.0056)
  drift_per_distance: 0.01    # m/m, VIO drift rate (adds to the position noise)
  drift_horizon_s: 1.0        # s, drift counted over this much travel at the current speed
  max_position_step: 0.002    # m, largest position correction of one sample (no jumps)
  history_s: 0.1              # s, longest latency fused
  fuse_yaw: true              # correct the yaw from the VIO orientation
still_speed: 0.02             # m/s, leg speed below which the robot stands still
still_rate: 0.02              # rad/s, rate below which it stands still
still_time: 0.2               # s, how long both must hold (zero-rate gyro bias update)
compensate_linear_acceleration: true  # tilt reference: accel minus the filter's acceleration
linear_acceleration_tau: 0.01 # s, low-pass of that acceleration
imu_gate:                     # IMU spike rejection (estimation/imu_gate.h)
  enabled: true
  gyro_jump: 5.0              # rad/s per sample, any axis
  accel_jump: 80.0            # m/s^2 per sample, any axis
  max_hold_s: 0.008           # s, a jump held longer is accepted as real

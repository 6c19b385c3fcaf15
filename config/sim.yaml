# MuJoCo plant defaults (SPEC section 14; src/hector/sim/sim_config.h documents every key).
timestep: 0.0005            # s, physics step (<= 1 ms); 0 keeps the model's
control_period: 0.001       # s, one control tick (a multiple of timestep)
command_latency_ticks: 1    # ticks between WriteCommand and the actuators
seed: 1                     # noise RNG seed
foot_friction: 0.0          # foot sliding friction; 0 keeps the model's (contact uses the max)
actuator:                    # peak torques and speeds are robot facts: models/*.xml
  torque_speed_envelope: true
  full_braking_torque: true  # torque opposing the velocity may reach peak torque
  ctrlrange_clamp: true
imu:
  enabled: true
  gyro_noise: 0.005          # rad/s per sample
  gyro_bias_init: 0.002      # rad/s
  gyro_bias_walk: 0.0001     # rad/s/sqrt(s)
  accel_noise: 0.05          # m/s^2 per sample
  accel_bias_init: 0.05      # m/s^2
  accel_bias_walk: 0.001     # m/s^2/sqrt(s)
  orientation_sensor: false  # opt-in orientation sensor (off in every test and scenario)
  orientation_noise_deg: 0.5
encoder:
  enabled: true
  bits: 14                   # motor-side encoder
  gear: 9.1
  knee_gear: 14.105          # 9.1 x 1.55
  velocity_noise: 0.0        # rad/s, on top of the finite-difference velocity
vio:
  enabled: true
  rate_hz: 200.0
  latency: 0.010             # s
  position_noise: 0.005      # m
  velocity_noise: 0.02       # m/s
  orientation_noise_deg: 0.2
  drift_per_distance: 0.01   # 1 % of the distance travelled
  dropout_probability: 0.01
  dropouts: []               # scheduled outages, e.g. [{t: 6.0, duration: 2.0}]
  outage_rate_hz: 0.0        # 1/s, mean rate of random outages (0: none)
  outage_duration: 2.0       # s, length of a random outage
model_error:                 # the plant differs from the controller's model (sweeps); 1/0: none
  trunk_mass_scale: 1.0
  trunk_com_offset: [0.0, 0.0, 0.0]   # m, trunk frame
  trunk_inertia_scale: 1.0
  motor_strength: 1.0

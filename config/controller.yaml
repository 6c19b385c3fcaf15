# Product controller settings (SPEC sections 2, 7, 8, 10). Keys are the fields of
# control::ControllerConfig (src/hector/control/hector_controller.h), values its defaults.
mpc_rate_hz: 200.0            # MPC solves per second; also re-solved at every touchdown/liftoff
# MPC compute latency (SPEC section 14): a plan is applied from the first tick at or after
# solve + mpc_latency_s (whole ticks, rounded up), and the MPC starts from the state predicted
# over that delay. 0.001 s = one tick: the measured solve time of this config (dense h = 20:
# median 0.15-0.4 ms; riccati h = 50 at 1 kHz: 0.33-0.72 ms, docs/benchmarks.md) rounded up
mpc_latency_s: 0.001          # s
mpc_latency_prediction: true  # predict the state over the latency (false: start from now)
mpc_latency_predict_yaw_rate: false  # false: the yaw rate is held over the delay (measured,
                              # docs/mpc_model.md section 5)
start_time: 0.0               # s, passive until then, then stand up
stand_up_time: 1.0            # s, joint blend to the nominal stance
stand_up_kp: 500.0            # N m/rad, stand-up joint PD (legs)
stand_up_kd: 8.0              # N m s/rad
damping_kd: 3.0               # N m s/rad, damping state
max_mpc_failures: 25          # consecutive failed MPC solves before damping
max_state_age_s: 0.005        # s, damping when no new robot state arrived for this long (0: off)
fall_tilt: 0.6                # rad, |roll| or |pitch| of the estimate
fall_height: 0.30             # m, trunk height above the stance feet
walk_speed_deadband: 0.02     # m/s, |v| below which no walking is requested
max_vx: 0.8                   # m/s, command limits
max_vy: 0.3                   # m/s
max_yaw_rate: 2.5             # rad/s
com_height: 0.0               # m, CoM height above the feet; 0 = the model's nominal
# contact handling: stance starts at the detected touchdown (foot within contact_height of
# the stance foot's height), a scheduled liftoff waits until the other foot is down
touchdown_detection: true
contact_height: 0.01          # m
max_touchdown_delay: 0.08     # s, a late foot counts as down after this long
# walking speed integral (yaw frame): removes the MPC's ~8 % steady speed deficit
speed_integral_gain: 1.0      # 1/s
speed_integral_limit: 0.2     # m/s
# yaw-rate integral: the MPC's yaw reference restarts at the measured yaw each update, so a
# steady yaw-rate deficit (8 % turning at 2 rad/s on the model's inertia) needs it
yaw_rate_integral_gain: 1.0   # 1/s
yaw_rate_integral_limit: 0.4  # rad/s
stance_com_offset_x: 0.0      # m, balance CoM set point ahead of the feet's midpoint
# external-wrench observer (control/wrench_observer.h): a momentum observer estimates the
# external force on the robot from the commanded stance wrenches; the MPC predicts with it and
# the balance set point leans into sustained horizontal pushes (static CoP-centring shift)
external_wrench:
  use: balance                # off | balance (double-stance balance) | always (also walking)
  force_bandwidth: 10.0       # rad/s
  moment_bandwidth: 0.0       # rad/s, 0 = moment not estimated
  max_force: 60.0             # N per axis
  max_moment: 10.0            # N m per axis
  lean_gain: 1.0              # fraction of the static lean -h f_xy / (m g)
  lean_max: 0.06              # m
  lean_margin: 0.03           # m, the leaned CoM stays this far inside the support
# ground plane under the feet (control/ground_plane.h), estimated blind from the stance feet:
# the slope along the heading from the soles in firm contact, the lateral slope from the feet
# side by side; the walking height reference follows it (and rises along the path on a slope),
# the trunk pitches with part of it, swing feet land on it, tilted with it
ground_plane:
  use: true
  settle_time: 0.03           # s in contact before a sole counts as lying on the ground
  time_constant: 0.05         # s, low pass of the slope along the heading
  lateral_time_constant: 0.5  # s, low pass of the lateral slope
  lateral_min_dy: 0.1         # m, feet this far apart sideways tell the lateral slope
  lateral_max_dx: 0.05        # m, ... when at most this far apart along the heading
  max_slope_deg: 30.0         # deg, largest slope believed
  pitch_gain: 0.0             # fraction of the ground pitch the trunk pitch reference follows
                              # (0: level trunk; measured best on the 18 deg slope at 0.6 m/s:
                              # 0 crossed 2/2 robots, 0.25 1/2, 0.5 and 1 0/2; docs/terrain.md)
  foot_gain: 1.0              # fraction of the ground tilt the swing foot lands with
  drop_height: 0.015          # m, a sole settling this far below the plane (its stance began
                              # in the air: over the top of a ramp, off a stack) tells the slope
                              # at once, not after the median of three stances (0: never);
                              # biped_slope over sensor seeds 1-20: 12/20 without, see docs/terrain.md
# friction estimate (control/friction_estimator.h): the MPC plans with mpc.mu until a stance
# foot slides; each slip lowers its mu (x decrease, down to mu_min), then it recovers
# On since the contact constraints are written in the sole's contact frame (mpc/
# contact_constraints.h SoleContactFrame), the estimated ground slope bounds it from below,
# and a slip must slide slip_distance: wet grass 10 layouts biped 9/10 and humanoid 9/10
# (3/10 and 4/10 with it off before those changes), both 18 deg slopes pass (docs/terrain.md)
friction:
  use: true
  slip_speed: 0.2             # m/s, stance foot horizontal speed counted as slip
  slip_ticks: 5               # consecutive ticks above slip_speed
  slip_distance: 0.02         # m slid in those ticks (ramp touchdown skids stop within 1.5 cm)
  settle_time: 0.03           # s in contact before a foot can slip (touchdown impact)
  decrease: 0.8               # factor on the estimate at each slip
  mu_min: 0.4                 # lowest estimate
  recovery_time: 5.0          # s, time constant back towards mpc.mu
  slope_margin: 1.15          # the estimate stays >= sqrt(2) x this x the ground slope (a robot
                              # standing on a slope proves that much friction)
  # off: both measured over seeds and layouts move falls between terrains (docs/terrain.md)
  anisotropic: false          # floors along and across the sole apart (MPC mu and mu_lateral)
  slip_force_fraction: 0.0    # of m g / 2, normal force a sliding foot must carry (0: any)
  sole_slopes: false          # stance soles steeper than the plane raise the floor too (off:
                              # a sole on a tilted loose board is no slope; docs/terrain.md)
# stepping recovery (control/step_recovery.h): standing, a capture point (p + v / omega) more
# than `margin` outside the stance feet's support polygon starts stepping in place, first with
# the leg on the capture point's side; stepping ends once the CoM is slower than settle_speed
# with its capture point within settle_radius of the feet's midpoint for settle_time.
# Recovery steps reach wider than walking's 0.40 m (gains.swing.max_step_width): laterally to
# max_step_width from the stance foot, which the hip-roll range (+-30 deg) truncates at about
# 0.6 m (both hip rolls at their limits at touchdown), and at most max_step_length from it in
# total (a diagonal step backward of 0.64 m folded the stance leg: trunk height fall)
step_recovery:
  enabled: true
  margin: 0.01                # m
  settle_speed: 0.12          # m/s
  settle_radius: 0.06         # m
  settle_time: 0.4            # s
  min_duration: 0.6           # s
  max_step_width: 0.7         # m
  max_step_length: 0.65       # m
# online payload estimate (control/payload_estimator.h): the held mass and its CoM from the
# arm joint torques (each arm's static balance, least squares over both hands with
# exponential forgetting); used by the controller with the scenario's
# control.payload_source: estimated, logged always
payload_estimator:
  time_constant: 0.1          # s, memory of the least squares (forgetting factor exp(-dt/T))
  filter_time_constant: 0.02  # s, low pass of torques, rates and specific force (filtered
                              # derivatives give the hands' acceleration)
  pick_mass: 0.25             # kg, a load counts as held above this estimate
  drop_mass: 0.12             # kg, ... and as dropped below this one (hysteresis)
  use_imu_acceleration: true  # the load's specific force from the IMU (false: gravity alone)
  use_trunk_rotation: true    # the trunk's rate and angular acceleration (gyro) in the load's
                              # and the arm links' acceleration
  offset_prior_weight: 1.0    # weight of the prior "CoM at the hands' centre" along gravity
  jacobian_damping: 0.001     # m, damped least squares of the hand forces
  max_mass: 30.0              # kg, largest estimate

# Low-level control gains (SPEC section 7). Keys are the fields of the config structs in
# src/hector/control/: swing -> SwingConfig (swing_leg.h), stance -> StanceConfig
# (stance_leg.h), arm -> ArmConfig (arm_control.h), limits -> LimitsConfig (joint_limits.h).
swing:
  # kp, kd, apex: the released 300 / 10 / 0.15 m let the foot lag its 0.2 s swing by 5-7 cm
  # at the scheduled touchdown (late touchdown under a full-weight stance command)
  kp: [1500.0, 1500.0, 1500.0]  # N/m, foot position gain per yaw-frame axis (x, y, z)
  kd: [40.0, 40.0, 40.0]        # N s/m
  # foot pitch and yaw (roll is not controllable). Turning at 2 rad/s the swing foot yaws
  # about 1 rad in a 0.2 s swing; the MPC predicts the legs' momentum from that plan
  # (control/leg_momentum_plan.h), so the foot must follow it: 20 / 0.5 lagged it by 30-40 ms
  # and the predicted reaction then excited the yaw rate. With the inertia feed-forward below,
  # 300 / 4 follows it; 500 / 10 made the hip yaw torque ring at ~140 Hz (the leg's yaw
  # inertia about its hip axis is ~0.007 kg m^2: kd dt / I must stay well below 1 at 1 kHz)
  kp_orientation: 300.0         # N m/rad
  kd_orientation: 4.0           # N m s/rad
  apex_height: 0.08             # m, above the higher of liftoff and touchdown
  k_c: 0.05                     # s, Raibert feedback k_c (v_c - v_cmd)
  hip_extra_width: 0.0          # m, outward, added to the hip's lateral offset
  hip_offset_x: 0.0             # m, forward, added to the hip's offset
  max_step_x: 0.25              # m, Raibert offset clamp (forward/backward)
  max_step_y: 0.15              # m, Raibert offset clamp (lateral)
  min_foot_width: 0.04          # m, foothold distance from the trunk's centre line
  gravity_compensation: true    # hold the swing leg's links against gravity
  # capture-point foothold (swing_leg.h CaptureFoothold): a line foot has no roll moment, so
  # lateral balance comes from where the foot lands (LIP orbit of step_width, deadbeat gain)
  lip_foothold: true
  step_width: 0.18              # m, nominal lateral distance between the feet
  min_step_width: 0.12          # m, foothold's lateral distance from the stance foot
  max_step_width: 0.40          # m
  lip_velocity_gain: 0.0        # s, lateral velocity gain; 0 = deadbeat coth(omega T) / omega
  late_descent_speed: 0.3       # m/s, swing target descent after a missed touchdown
  inertia_feedforward: true     # tau += M_leg(q) qdd_des of the planned swing
stance:
  joint_damping: 0.0            # N m s/rad, tau -= d qd
  gravity_compensation: true    # hold the stance leg's links against gravity
arm:
  kp: [500.0, 500.0, 500.0]     # N/m, hand position gain per trunk-frame axis
  kd: [20.0, 20.0, 20.0]        # N s/m
  joint_kp: [40.0, 40.0, 30.0]  # N m/rad, joint-space fallback
  joint_kd: [1.0, 1.0, 0.8]     # N m s/rad
  gravity_compensation: true    # hold the arm links and a held load
  min_singular_value: 0.02      # m/rad, hand Jacobian singular value for the fallback
  max_force: 80.0               # N, Cartesian PD force clamp
limits:
  range_guard: true             # soft spring near the joint range ends
  range_margin: 0.05            # rad, guarded zone inside each end of the range
  range_stiffness: 100.0        # N m/rad
  range_damping: 1.0            # N m s/rad
  velocity_guard: true          # remove torque accelerating a joint beyond the guard speed
  velocity_fraction: 0.95       # guard speed / peak speed
  torque_fraction: 1.0          # clamp / peak torque (33.5 N m; knee 51.9 N m)

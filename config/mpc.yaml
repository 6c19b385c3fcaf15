# Force-and-moment MPC (SPEC sections 4-6). Every key is listed in src/hector/mpc/mpc_config.h.
horizon: 10                 # prediction steps h (up to 100; h = 50 at dt = 0.03 is 1.5 s)
dt: 0.04                    # MPC step [s]
solver: dense               # dense (condensed QP, dual active set) | riccati (stage-wise, IPM)
# Q over [p (3); Theta (3); v (3); omega (3); 1], R over [F1; F2; M1; M2].
# Q is the paper's. R: the paper's R = 1e-3 (forces), 5e-3 (moments) (the code default in
# mpc_config.h) makes lateral balance on line feet too weak: with no M_x, moving the CoM
# sideways needs unequal F_z, which that R prices above the y error, and the closed loop
# drifts sideways and falls after ~18 s of standing (scenarios/stand.yaml). 10x smaller R
# restores it (tests/mpc/force_mpc_test.cc: LateralOffsetIsRestored).
# Q departs from the paper on yaw (150 -> 300) and yaw rate (1 -> 5): turning in place at
# 2 rad/s tracked the rate with a per-step oscillation of +-1 rad/s (scenarios/turn.yaml).
q_weights: [500, 500, 500, 150, 150, 300, 1, 1, 3, 1, 1, 5, 0]
r_weights: [1.0e-4, 1.0e-4, 1.0e-4, 1.0e-4, 1.0e-4, 1.0e-4, 5.0e-4, 5.0e-4, 5.0e-4, 5.0e-4, 5.0e-4, 5.0e-4]
input_reference: gravity    # gravity: R weighs u - static weight split; zero: the paper's ||u||_R
mu: 0.6                     # friction coefficient; the QP uses mu / sqrt(2). Slopes: >= 0.7
f_min: 5.0                  # minimum stance normal force [N]; 1 N let an unloaded stance foot
                            # slide and pivot 0.5-1 cm under 40 N lateral pushes (scenarios/push)
f_max: 250.0                # maximum stance normal force [N]
toe_length: 0.0             # l_t override [m] (0 = robot model, 0.09)
heel_length: 0.0            # l_h override [m] (0 = robot model, 0.05)
mass_override: 0.0          # SRBD mass override [kg] (0 = robot model total mass)
# Izz: the composite model value (0.078 humanoid, 0.070 biped) makes the yaw loop too
# aggressive: the real trunk turns against the stance leg's hip yaw and the swing leg's yaw
# reaction, which the SRBD does not see, and the yaw rate oscillates by +-1 rad/s per step
# when turning at 2 rad/s. A larger model Izz (0.4) softens the yaw control: RMSE 0.70 ->
# 0.22 rad/s (with the Q change above and the 0.5 s step_in_place gait). The override takes
# all three entries: Ixx, Iyy are the humanoid's model values (biped: 0.479, 0.457, 8 % less).
inertia_override: [0.52, 0.49, 0.4]  # SRBD I_B diagonal override [kg m^2] (zeros = model)
qp_tolerance: 1.0e-9        # QP solver tolerance
# riccati (interior point) at 1e-5: the first wrench then stays within 0.06 N (3.6e-4 of
# the largest entry; 1e-6: 0.02 N, 1.2e-4) of the dense solver's at 1e-9 on the pushed
# h = 50 sequences, far below what the force MPC needs (joint torque tracking alone is worse
# than 1 % of the weight), and 1e-5 saves one IPM iteration in six on pushed states
# (tests/mpc/sparse_qp_test.cc); the status stays honest (kSolved only when the scaled primal,
# dual and complementarity residuals, the relative duality gap (<= 1e-4) and every side's
# complementarity (<= 1e-4) meet it). At 1e-9 the IPM needs 1-2 more iterations per tick,
# and on pushed states near mu ~ 1e-12 the Newton steps' rounding stalls the dual residual
# (kNumericalError on 3 (old warm start) to 8 (new) of 120 standing pushed h = 50 ticks,
# docs/benchmarks.md). tests/mpc/sparse_qp_test.cc checks both at this tolerance.
riccati_tolerance: 1.0e-5   # riccati solver tolerance (0 = qp_tolerance)
qp_max_iterations: 0        # 0 = solver default; reaching the limit counts as a failed solve
warm_start: true
dense_shape_cache: 4        # condensed QP shapes kept allocated
sparse_shape_cache: 32      # stage-wise QP shapes kept allocated
hold_yaw_when_walking: true

# Force-and-moment MPC (SPEC sections 4-6). Every key is listed in src/hector/mpc/mpc_config.h.
# h = 20 at 0.02 s: the same 0.4 s (one gait period) as SPEC's h = 10 at 0.04 s, at half
# the step. On the model's own inertia the MPC's moments are cheap against the yaw error
# (deadbeat-like plans), so its yaw-rate feedback is about as fast as one MPC step allows:
# stepping in place, the trunk's yaw rate varies by sd 0.21 rad/s at dt 0.04 and 0.14 at
# dt 0.02 (turn RMSE 0.25 -> 0.19 rad/s, biped 0.28 -> 0.21; docs/mpc_model.md)
horizon: 20                 # prediction steps h (up to 100; h = 50 at dt = 0.03 is 1.5 s)
dt: 0.02                    # MPC step [s]
solver: dense               # dense (condensed QP, dual active set) | riccati (stage-wise, IPM)
# Q over [p (3); Theta (3); v (3); omega (3); 1], R over [F1; F2; M1; M2].
# Q is the paper's. R: the paper's R = 1e-3 (forces), 5e-3 (moments) (the code default in
# mpc_config.h) makes lateral balance on line feet too weak: with no M_x, moving the CoM
# sideways needs unequal F_z, which that R prices above the y error, and the closed loop
# drifts sideways and falls after ~18 s of standing (scenarios/stand.yaml). 10x smaller R
# restores it (tests/mpc/force_mpc_test.cc: LateralOffsetIsRestored).
# Q is the paper's.
q_weights: [500, 500, 500, 150, 150, 150, 1, 1, 3, 1, 1, 1, 0]
r_weights: [1.0e-4, 1.0e-4, 1.0e-4, 1.0e-4, 1.0e-4, 1.0e-4, 5.0e-4, 5.0e-4, 5.0e-4, 5.0e-4, 5.0e-4, 5.0e-4]
input_reference: gravity    # gravity: R weighs u - static weight split; zero: the paper's ||u||_R
mu: 0.6                     # friction coefficient; the QP uses mu / sqrt(2). Slopes: >= 0.7
f_min: 5.0                  # minimum stance normal force [N]; 1 N let an unloaded stance foot
                            # slide and pivot 0.5-1 cm under 40 N lateral pushes (scenarios/push)
f_max: 250.0                # maximum stance normal force [N]
toe_length: 0.0             # l_t override [m] (0 = robot model, 0.09)
heel_length: 0.0            # l_h override [m] (0 = robot model, 0.05)
mass_override: 0.0          # SRBD mass override [kg] (0 = robot model total mass)
# The inertia is the model's: the whole robot's composite inertia about the CoM at the
# current pose (humanoid at the stand pose 0.519 / 0.486 / 0.082 kg m^2), with the legs'
# joint motion as a known moment (leg_momentum). The override is for experiments only.
inertia_override: [0.0, 0.0, 0.0]  # SRBD I_B diagonal override [kg m^2] (zeros = model)
# the legs' joint motion (control/leg_momentum_plan.h): about 4.1 kg below each hip yaw
# joint; turning in place at 2 rad/s the stance leg counter-rotates under the trunk and the
# swing leg yaws ~1 rad in 0.2 s, whose reaction the welded-legs SRBD does not see
leg_momentum: full          # off | yaw | full (full: measured best, docs/mpc_model.md)
# a held payload (docs/payloads.md): its weight at r_o as an external force (the paper's
# model), robot and payload as one combined rigid body, or ignored (the wrench observer
# then sees it)
payload_model: external_force  # external_force | combined_body | off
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

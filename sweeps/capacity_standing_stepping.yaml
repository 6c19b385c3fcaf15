# Push capacity standing, survival = no fall (issue #18 item 4, docs/sweeps.md "Stepping
# recovery"): per direction (every 15 deg) the largest 0.1 s impulse at the trunk CoM that the
# robot survives without falling, stepping allowed (the robot may end elsewhere: push.yaml's
# CoM-return and foot-slip limits are lifted). Run it as it is (stepping recovery on, the
# controller's default) and with the stance-only balance for the comparison:
#   hector sweep --capacity sweeps/capacity_standing_stepping.yaml --out out/cap_step --jobs 2
#   hector sweep --capacity sweeps/capacity_standing_stepping.yaml --out out/cap_stance --jobs 2 \
#     --ablate controller.step_recovery.enabled=false
#   hector sweep overlay out/cap_stance out/cap_step --out out/cap_both   # both in one plot
name: capacity_standing_stepping
base: ../scenarios/push.yaml
set: [duration_s=5.0, pass.max_recovery_error=100, pass.max_foot_slip=100]
timeout_s: 600
direction_step_deg: 15
duration: 0.1
start: 2.0
impulse_max: 24
tolerance: 0.5
marks: [3, 4]

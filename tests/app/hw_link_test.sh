#!/usr/bin/env bash
# The hardware link end to end (docs/hw_link.md): `hector robot-sim --lockstep` and
# `hector control --lockstep` on loopback run the walk and push scenarios and pass, with the
# same ground truth as the in-process `hector run` (the protocol carries f64: the log's
# plant columns and metrics.json's metrics and criteria are identical); then the 60 s
# fault-injection soak (`hector soak`) passes: no bad command sent or at the plant, every
# long outage damped in time.
# Usage: hw_link_test.sh HECTOR_BINARY REPO_DIR
set -u
hector="$1"; repo="$2"
tmp=$(mktemp -d)
sim_pid=""
trap '[ -n "$sim_pid" ] && kill "$sim_pid" 2>/dev/null; rm -rf "$tmp"' EXIT
fails=0; passes=0
check() {  # check NAME EXPECTED_EXIT ACTUAL_EXIT
  if [ "$2" = "$3" ]; then passes=$((passes + 1)); else echo "FAIL: $1: exit $3, expected $2"; fails=$((fails + 1)); fi
}
same() {  # same NAME FILE_A FILE_B
  if [ -s "$2" ] && cmp -s "$2" "$3"; then passes=$((passes + 1)); else
    echo "FAIL: $1: $2 and $3 differ:"; diff "$2" "$3" | head -20; fails=$((fails + 1)); fi
}
contains() {  # contains NAME FILE TEXT
  if grep -q -- "$3" "$2"; then passes=$((passes + 1)); else echo "FAIL: $1: '$3' not in output:"; cat "$2"; fails=$((fails + 1)); fi
}

# the plant's columns of a log (everything but the controller's: those are NaN in robot-sim)
plant_columns() {  # plant_columns LOG
  awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) keep[i] = ($i !~ /^(mpc_|com_ref|yaw_ref|fsm_|ext_|legs_|ground_|left_foot_pitch|right_foot_pitch|left_foothold_|right_foothold_|left_stance|right_stance|est_|vio_|step_recovery|cp_outside|payload_kg|payload_r[xyz]_B_m|payload_mass_est|payload_held_est|payload_[xyz]_B_est|hand_left_target_|hand_right_target_)/) }
           { line = ""; for (i = 1; i <= NF; ++i) if (keep[i]) line = line $i ","; print line }' "$1"
}
# metrics.json's ground-truth metrics and criteria (not the estimator's errors)
truth_metrics() {  # truth_metrics METRICS_JSON
  sed -n '/"metrics": {/,/"estimator"/p; /"criteria"/,/"mpc"/p' "$1" | grep -v '"estimator"'
}

# the named columns of a CSV log, in the order given
columns() {  # columns LOG NAME...
  local log=$1; shift
  awk -F, -v names="$*" 'NR == 1 { n = split(names, want, " "); for (k = 1; k <= n; ++k) for (i = 1; i <= NF; ++i) if ($i == want[k]) col[k] = i; next }
           { line = ""; for (k = 1; k <= n; ++k) line = line (k in col ? $col[k] : "missing") ","; print line }' "$log"
}
# what the controller knows, logged by both `hector control` and `hector run`
controller_columns="fsm_state cmd_vx_mps cmd_yaw_rate_radps est_trunk_x_m est_trunk_y_m est_trunk_z_m \
  est_trunk_vx_W_mps est_roll_rad est_pitch_rad est_yaw_rad mpc_left_Fz_N mpc_right_Fz_N \
  mpc_left_My_Nm mpc_right_Mx_Nm left_stance right_stance ext_fx_W_N"

link_run() {  # link_run NAME SCENARIO
  local name=$1 scenario=$2 port="" rc run_pid
  # the in-process run alongside (the two link processes take turns on one core)
  "$hector" run "$scenario" --no-plots --quiet --out "$tmp/$name/run" > "$tmp/$name.run.txt" 2>&1 &
  run_pid=$!
  # long timeouts: on a loaded machine a process may sleep for a while, and a command that
  # misses the robot's tick would (rightly) change the run
  "$hector" robot-sim "$scenario" --host 127.0.0.1 --port 0 --lockstep --quiet --command-timeout-s 10 \
    --out "$tmp/$name/sim" > "$tmp/$name.sim.txt" 2>&1 &
  sim_pid=$!
  for _ in $(seq 300); do
    port=$(sed -n 's/.*listening on udp:\/\/127\.0\.0\.1:\([0-9]*\).*/\1/p' "$tmp/$name.sim.txt")
    [ -n "$port" ] && break
    sleep 0.1
  done
  [ -n "$port" ] || { echo "FAIL: $name: robot-sim did not start"; cat "$tmp/$name.sim.txt"; fails=$((fails + 1)); return; }
  "$hector" control --robot "udp://127.0.0.1:$port" "$scenario" --lockstep --state-timeout-s 10 \
    --out "$tmp/$name/control" > "$tmp/$name.control.txt" 2>&1
  check "$name control" 0 $?
  wait "$sim_pid"; rc=$?; sim_pid=""
  check "$name robot-sim (scenario passes)" 0 $rc
  wait "$run_pid"; check "$name in-process" 0 $?
  contains "$name control done" "$tmp/$name.control.txt" "DONE after"
  contains "$name control lockstep: no lost state" "$tmp/$name/control/control_metrics.json" '"lost": 0,'
  contains "$name robot-sim: nothing unsafe" "$tmp/$name/sim/link.json" '"unsafe_reaching_plant": 0,'
  contains "$name robot-sim: a command every tick" "$tmp/$name/sim/link.json" '"ticks_without_command": 0,'
  contains "$name robot-sim: no guard clamp" "$tmp/$name/sim/link.json" '"clamped_commands": 0,'
  plant_columns "$tmp/$name/run/log.csv" > "$tmp/$name.run.cols"
  plant_columns "$tmp/$name/sim/log.csv" > "$tmp/$name.sim.cols"
  same "$name ground truth log (in-process vs link)" "$tmp/$name.run.cols" "$tmp/$name.sim.cols"
  truth_metrics "$tmp/$name/run/metrics.json" > "$tmp/$name.run.metrics"
  truth_metrics "$tmp/$name/sim/metrics.json" > "$tmp/$name.sim.metrics"
  same "$name metrics (in-process vs link)" "$tmp/$name.run.metrics" "$tmp/$name.sim.metrics"
  # the controller's own log: its estimate, state machine and MPC, as in the in-process run
  contains "$name control log written" "$tmp/$name.control.txt" "log:     "
  columns "$tmp/$name/run/log.csv" $controller_columns > "$tmp/$name.run.ctl"
  columns "$tmp/$name/control/log.csv" $controller_columns > "$tmp/$name.control.ctl"
  if grep -q missing "$tmp/$name.control.ctl"; then
    echo "FAIL: $name control log lacks a column of: $controller_columns"; fails=$((fails + 1))
  else
    same "$name controller log (in-process vs link)" "$tmp/$name.run.ctl" "$tmp/$name.control.ctl"
  fi
}

# --help, and bad input exits 2 naming the option
for sub in robot-sim control soak; do
  "$hector" $sub --help > "$tmp/help.txt" 2>&1; check "help $sub" 0 $?
done
"$hector" control --robot "udp://127.0.0.1:notaport" > "$tmp/bad.txt" 2>&1
check "control bad address" 2 $?
contains "control bad address names the option" "$tmp/bad.txt" "robot"
"$hector" soak --duration -1 > "$tmp/bad.txt" 2>&1
check "soak bad duration" 2 $?

link_run walk "$repo/scenarios/walk.yaml"
link_run push "$repo/scenarios/push.yaml"

# the 60 s soak: one fault per second of every kind; exit 0 = nothing bad got through
"$hector" soak "$repo/scenarios/stand.yaml" --duration 60 --quiet --out "$tmp/soak" \
  > "$tmp/soak.txt" 2>&1
check "soak 60 s" 0 $?
contains "soak counts" "$tmp/soak/soak.json" '"unsafe_reaching_plant": 0,'
contains "soak controller" "$tmp/soak/soak.json" '"controller_bad_commands": 0,'
contains "soak outages" "$tmp/soak/soak.json" '"long_outages_undamped": 0,'
# every damping or fall is recorded with its cause and the last fault before it
events=$(sed -n 's/.*"dampings": \([0-9]*\),.*/\1/p' "$tmp/soak/soak.json")
falls=$(sed -n 's/.*"falls": \([0-9]*\),.*/\1/p' "$tmp/soak/soak.json")
records=$(grep -c '"controller_cause"' "$tmp/soak/soak.json")
check "soak event records (dampings $events + falls $falls)" $((events + falls)) "$records"
cat "$tmp/soak.txt"

echo "hw_link_test: $passes passed, $fails failed"
[ "$fails" -eq 0 ]

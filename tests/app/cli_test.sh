#!/usr/bin/env bash
# End-to-end checks of the `hector` CLI (SPEC section 12): exit codes 0 pass / 1 fail / 2 bad
# input, messages that name the file, line and key, logs written on every exit path, --help on
# every subcommand, and `hector qp solve --json`; bad input as a new user meets it (typos,
# unknown names, config folders, subcommands, the README example, a MuJoCo error mid-run).
# Usage: cli_test.sh HECTOR_BINARY REPO_DIR QP_DATA_DIR
set -u
hector="$1"; repo="$2"; qpdata="$3"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fails=0; passes=0
check() {  # check NAME EXPECTED_EXIT ACTUAL_EXIT
  if [ "$2" = "$3" ]; then passes=$((passes + 1)); else echo "FAIL: $1: exit $3, expected $2"; fails=$((fails + 1)); fi
}
contains() {  # contains NAME FILE TEXT
  if grep -q -- "$3" "$2"; then passes=$((passes + 1)); else echo "FAIL: $1: '$3' not in output:"; cat "$2"; fails=$((fails + 1)); fi
}

# --help everywhere
for sub in "" run suite config drive render qp "qp solve"; do
  $hector $sub --help > "$tmp/help.txt" 2>&1; check "help $sub" 0 $?
done

# a passing run writes log, metrics and config; exit 0
$hector run "$repo/scenarios/fixtures/stand_pd.yaml" --set duration_s=1.0 --no-plots \
  --out "$tmp/ok" > "$tmp/ok.txt" 2>&1
check "run pass" 0 $?
for f in log.csv metrics.json config.yaml; do
  [ -s "$tmp/ok/$f" ] && passes=$((passes + 1)) || { echo "FAIL: run pass: $f missing"; fails=$((fails + 1)); }
done
contains "csv header" "$tmp/ok/log.csv" "t_s,com_x_m"
contains "metrics verdict" "$tmp/ok/metrics.json" '"passed": true'

# a run on the MPC reports its updates, failures and times (stdout and metrics.json)
$hector run "$repo/scenarios/stand.yaml" --set duration_s=2.5 --no-plots \
  --out "$tmp/mpc" > "$tmp/mpc.txt" 2>&1
check "run mpc" 0 $?
contains "mpc line" "$tmp/mpc.txt" "mpc:     dense h 20,"
contains "mpc failures" "$tmp/mpc/metrics.json" '"failures": 0,'
contains "ext wrench columns" "$tmp/mpc/log.csv" "ext_fx_W_N,ext_fy_W_N,ext_fz_W_N"

# a failing run (impossible criterion) exits 1 and still writes its log and metrics
$hector run "$repo/scenarios/fixtures/stand_pd.yaml" --set duration_s=0.5 --no-plots \
  --set pass.max_com_drift=0.0 --out "$tmp/fail" > "$tmp/fail.txt" 2>&1
check "run fail" 1 $?
[ -s "$tmp/fail/log.csv" ] && passes=$((passes + 1)) || { echo "FAIL: failed run lost its log"; fails=$((fails + 1)); }
contains "failed verdict" "$tmp/fail/metrics.json" '"passed": false'

# bad input: exit 2 with file, line, key and reason
cat > "$tmp/unknown.yaml" <<'YAML'
name: bad
duration_s: 1
robott: humanoid
YAML
$hector run "$tmp/unknown.yaml" --out "$tmp/x" > "$tmp/unknown.txt" 2>&1
check "unknown key" 2 $?
contains "unknown key message" "$tmp/unknown.txt" "unknown.yaml:3"
contains "unknown key name" "$tmp/unknown.txt" "robott"

printf 'name: bad\nduration_s: fast\n' > "$tmp/type.yaml"
$hector run "$tmp/type.yaml" > "$tmp/type.txt" 2>&1
check "wrong type" 2 $?
contains "wrong type message" "$tmp/type.txt" "duration_s"

printf 'name: bad\nduration_s: 1\nsim:\n  timestep: 0.5\n' > "$tmp/range.yaml"
$hector run "$tmp/range.yaml" > "$tmp/range.txt" 2>&1
check "out of range" 2 $?
contains "out of range message" "$tmp/range.txt" "sim.timestep"

printf 'name: [unclosed\n' > "$tmp/syntax.yaml"
$hector run "$tmp/syntax.yaml" > "$tmp/syntax.txt" 2>&1
check "yaml syntax" 2 $?

$hector run "$repo/scenarios/fixtures/stand_pd.yaml" --set mpc.horizn=3 > "$tmp/set.txt" 2>&1
check "bad --set" 2 $?
contains "bad --set message" "$tmp/set.txt" "horizn"

$hector run "$tmp/does_not_exist.yaml" > "$tmp/missing.txt" 2>&1
check "missing file" 2 $?

# ---- bad input as a new user meets it (issue 11: typed choices and input fixes) ----
# a typo of a required key names the typo and the key it resembles, not only the missing key
printf 'nmae: typo\nduration_s: 1\n' > "$tmp/typo.yaml"
$hector run "$tmp/typo.yaml" --out "$tmp/typo" > "$tmp/typo.txt" 2>&1
check "typo of a required key" 2 $?
contains "typo names itself" "$tmp/typo.txt" "typo.yaml:1: key 'nmae': unknown key (did you mean 'name'?)"

# an unknown gait in the command script is bad input: exit 2 before anything runs
printf 'name: trot\nduration_s: 1\ncontrol:\n  commands:\n    - {t: 0, gait: trot}\n' > "$tmp/gait.yaml"
$hector run "$tmp/gait.yaml" --out "$tmp/gait" > "$tmp/gait.txt" 2>&1
check "unknown gait" 2 $?
contains "unknown gait message" "$tmp/gait.txt" "key 'control.commands\[0\].gait': must be one of 'standing', 'walk', 'step_in_place', got 'trot'"
[ ! -e "$tmp/gait/log.csv" ] && passes=$((passes + 1)) || { echo "FAIL: unknown gait: a run started"; fails=$((fails + 1)); }
$hector run "$repo/scenarios/walk.yaml" --set control.commands[0].gait=wlak --out "$tmp/gait2" > "$tmp/gait2.txt" 2>&1
check "unknown gait by --set" 2 $?
contains "unknown gait --set hint" "$tmp/gait2.txt" "did you mean 'walk'"

# --config-dir: a folder that does not exist or misses a file is exit 2, never built-in defaults
$hector run "$repo/scenarios/fixtures/stand_pd.yaml" --config-dir "$tmp/no_such_dir" > "$tmp/cd1.txt" 2>&1
check "missing --config-dir" 2 $?
contains "missing --config-dir message" "$tmp/cd1.txt" "no_such_dir: key '--config-dir': no such folder"
mkdir -p "$tmp/partial_config" && cp "$repo"/config/*.yaml "$tmp/partial_config/" && rm "$tmp/partial_config/gains.yaml"
$hector run "$repo/scenarios/fixtures/stand_pd.yaml" --config-dir "$tmp/partial_config" > "$tmp/cd2.txt" 2>&1
check "--config-dir without gains.yaml" 2 $?
contains "missing file named" "$tmp/cd2.txt" "partial_config/gains.yaml: default config file missing"
# a complete copy with one value changed is read (config --list shows it)
mkdir -p "$tmp/my_config" && cp "$repo"/config/*.yaml "$tmp/my_config/"
sed -i 's/^f_min: 5.0 /f_min: 7.5 /' "$tmp/my_config/mpc.yaml"
$hector config --list --config-dir "$tmp/my_config" > "$tmp/cd3.txt" 2>&1
check "config --list --config-dir" 0 $?
contains "config dir value listed" "$tmp/cd3.txt" "^mpc.f_min  *number  *7.5 "

# config --list shows the effective defaults (config/*.yaml), the allowed names of choices and
# what seed seeds
$hector config --list > "$tmp/list.txt" 2>&1
check "config --list" 0 $?
contains "list: mpc.yaml's f_min, not the built-in 1" "$tmp/list.txt" "^mpc.f_min  *number  *5 "
contains "list: riccati tolerance from mpc.yaml" "$tmp/list.txt" "^mpc.riccati_tolerance  *number  *1.0e-05 "
contains "list: solver names" "$tmp/list.txt" "^mpc.solver  *choice  *dense  *{dense | riccati}"
contains "list: gait names" "$tmp/list.txt" "^control.commands\[\].gait  *choice or none  *none  *{standing | walk | step_in_place}"
contains "list: seed doc" "$tmp/list.txt" "^seed .*seed of the plant's sensor noise (IMU, encoders, VIO); 0 keeps sim.seed"
$hector config "$repo/scenarios/walk.yaml" --list --set mpc.solver=riccati > "$tmp/list2.txt" 2>&1
check "config SCENARIO --list --set" 0 $?
contains "list: --set value" "$tmp/list2.txt" "^mpc.solver  *choice  *riccati "
contains "list: scenario value" "$tmp/list2.txt" "^name  *string  *walk "

# --quiet prints the verdict line only
$hector run "$repo/scenarios/fixtures/stand_pd.yaml" --set duration_s=0.5 --no-plots --quiet \
  --out "$tmp/quiet" > "$tmp/quiet.txt" 2>&1
check "run --quiet" 0 $?
[ "$(cat "$tmp/quiet.txt")" = "scenario stand_pd: PASS" ] && passes=$((passes + 1)) || { echo "FAIL: --quiet printed:"; cat "$tmp/quiet.txt"; fails=$((fails + 1)); }
[ "$(wc -l < "$tmp/ok.txt")" -gt 1 ] && passes=$((passes + 1)) || { echo "FAIL: run without --quiet printed one line"; fails=$((fails + 1)); }

# `hector NAME --help` for a subcommand that does not exist is an error, not the main help
$hector bogus --help > "$tmp/bogus.txt" 2>&1
check "unknown subcommand --help" 2 $?
contains "unknown subcommand message" "$tmp/bogus.txt" "unknown subcommand 'bogus' of hector (one of: run, qp, suite, config, drive, robot-sim, control, soak, render)"
$hector qp bogus --help > "$tmp/bogus2.txt" 2>&1
check "unknown qp subcommand --help" 2 $?
$hector bogus > /dev/null 2>&1
check "unknown subcommand" 2 $?

# the example of scenarios/README.md runs as written (10 s simulated, a few seconds of wall time)
sed -n '/^## Example/,/^## Keys/p' "$repo/scenarios/README.md" | sed -n '/^```yaml/,/^```$/p' | sed '1d;$d' > "$tmp/my_push.yaml"
$hector run "$tmp/my_push.yaml" --no-plots --out "$tmp/readme" > "$tmp/readme.txt" 2>&1
check "README example runs" 0 $?
contains "README example verdict" "$tmp/readme.txt" "scenario my_push: PASS"

# a MuJoCo error inside a run (stack overflow when a 400-sphere brush lands at t ~ 0.2 s with
# <size nstack> too small for its contacts) ends the run cleanly: exit 1, the message, and
# the log and metrics written so far
mkdir -p "$tmp/models" && cp "$repo"/models/*.xml "$tmp/models/"
brush=$(awk 'BEGIN { for (i = 0; i < 400; i++) printf "<geom type=\"sphere\" size=\"0.01\" pos=\"%.2f %.2f 0\" condim=\"6\"/>", (i % 20) * 0.03 - 0.3, int(i / 20) * 0.03 - 0.3 }')
sed -e "s|<include file=\"hector_common.xml\"/>|&<size nstack=\"15000\" nconmax=\"500\" njmax=\"3000\"/>|" \
    -e "s|^  </worldbody>|<body name=\"brush\" pos=\"1 0 0.2\"><freejoint/><inertial pos=\"0 0 0\" mass=\"0.5\" diaginertia=\"0.01 0.01 0.01\"/>$brush</body>&|" \
    -e 's|\(qpos="[^"]*\)"|\1 1 0 0.2 1 0 0 0"|' "$repo/models/hector_biped.xml" > "$tmp/models/overflow.xml"
printf 'name: overflow\nduration_s: 2\nrobot: biped\nmodel_file: %s\n' "$tmp/models/overflow.xml" > "$tmp/overflow.yaml"
timeout 120 $hector run "$tmp/overflow.yaml" --no-plots --out "$tmp/overflow" > "$tmp/overflow.txt" 2>&1
check "MuJoCo error during a run" 1 $?
contains "MuJoCo error verdict" "$tmp/overflow.txt" "scenario overflow: ERROR"
contains "MuJoCo error message" "$tmp/overflow.txt" "error: MuJoCo error: Stack overflow"
[ "$(wc -l < "$tmp/overflow/log.csv")" -gt 10 ] && passes=$((passes + 1)) || { echo "FAIL: MuJoCo error: log lost its rows"; fails=$((fails + 1)); }
contains "MuJoCo error in metrics" "$tmp/overflow/metrics.json" '"error_message": "MuJoCo error: Stack overflow"'
# ---- end of the bad-input block ----

# ---- trial sets (issue 14): a scenario run once per value of one key ----
# three PD stands of 0.2, 0.4 and 0.6 s that must stay balanced 0.3 s: the 0.2 s trial fails
cat > "$tmp/trials.yaml" <<'YAML'
name: trials
robot: humanoid
use_fixture: true
duration_s: 0.5
log_decimation: 50
pass:
  min_duration: 0.3
trials:
  key: duration_s
  values: [0.2, 0.4, 0.6]
YAML
$hector run "$tmp/trials.yaml" --no-plots --quiet --out "$tmp/trials" > "$tmp/trials.txt" 2>&1
check "trials: 2 of 3 short of the default fraction 1" 1 $?
contains "trials: verdict per trial" "$tmp/trials.txt" "^scenario trials trial duration_s=0.2: FAIL$"
contains "trials: passing trial" "$tmp/trials.txt" "^scenario trials trial duration_s=0.6: PASS$"
contains "trials: summary" "$tmp/trials.txt" "^scenario trials: FAIL (2/3 trials passed (duration_s, need 100 %), failed: 0.2)$"
for v in 0.2 0.4 0.6; do
  for f in log.csv metrics.json config.yaml; do
    [ -s "$tmp/trials/trial_$v/$f" ] && passes=$((passes + 1)) || { echo "FAIL: trials: trial_$v/$f missing"; fails=$((fails + 1)); }
  done
done
contains "trials: set metrics" "$tmp/trials/metrics.json" '"pass_fraction": 0.6666666666666666'
contains "trials: failed values" "$tmp/trials/metrics.json" '"failed_values": \["0.2"\]'
$hector run "$tmp/trials.yaml" --no-plots --quiet --set trials.min_pass_fraction=0.6 \
  --out "$tmp/trials_06" > "$tmp/trials_06.txt" 2>&1
check "trials: 2 of 3 meet 0.6" 0 $?
# one trial again, alone
$hector run "$tmp/trials.yaml" --no-plots --quiet --set trials.values=[0.6] \
  --out "$tmp/trials_one" > "$tmp/trials_one.txt" 2>&1
check "trials: rerun one value" 0 $?
[ "$(ls "$tmp/trials_one" | grep -c '^trial_')" = 1 ] && [ -d "$tmp/trials_one/trial_0.6" ] && passes=$((passes + 1)) || { echo "FAIL: trials: one value ran other trials"; ls "$tmp/trials_one"; fails=$((fails + 1)); }
# bad trial blocks: exit 2, the file and the key named, nothing run
$hector run "$tmp/trials.yaml" --set trials.values=[] --out "$tmp/tx" > "$tmp/t_empty.txt" 2>&1
check "trials: empty values" 2 $?
contains "trials: empty values message" "$tmp/t_empty.txt" "trials.yaml: key 'trials.values': empty"
$hector run "$tmp/trials.yaml" --set trials.key=duration --out "$tmp/tx" > "$tmp/t_key.txt" 2>&1
check "trials: unknown key" 2 $?
contains "trials: unknown key message" "$tmp/t_key.txt" "trials.yaml: key 'trials.key': unknown key 'duration' (did you mean 'duration_s'?)"
$hector run "$tmp/trials.yaml" --set trials.min_pass_fraction=1.5 --out "$tmp/tx" > "$tmp/t_frac.txt" 2>&1
check "trials: fraction out of [0, 1]" 2 $?
contains "trials: fraction message" "$tmp/t_frac.txt" "key 'trials.min_pass_fraction': must be in \[0, 1\]"
$hector run "$tmp/trials.yaml" --set trials.key=mpc.horizon --out "$tmp/tx" > "$tmp/t_mpc.txt" 2>&1
check "trials: a tuning key" 2 $?
contains "trials: tuning key message" "$tmp/t_mpc.txt" "key 'trials.key': 'mpc.horizon' is in the controller's tuning"
[ ! -e "$tmp/tx" ] && passes=$((passes + 1)) || { echo "FAIL: trials: a bad block started a run"; fails=$((fails + 1)); }
# the suite: the set is one row, counted by its fraction; single runs keep their row
mkdir -p "$tmp/trial_suite"
sed 's/^  values: .*/  values: [0.2, 0.4, 0.6]\n  min_pass_fraction: 0.6/' "$tmp/trials.yaml" > "$tmp/trial_suite/trials.yaml"
cp "$repo/scenarios/fixtures/stand_pd.yaml" "$tmp/trial_suite/"
$hector suite --dir "$tmp/trial_suite" --set log_decimation=50 --set duration_s=0.5 --no-plots \
  --out "$tmp/trial_suite_out" > "$tmp/trial_suite.txt" 2>&1
check "trials: suite" 0 $?
contains "trials: suite row" "$tmp/trial_suite_out/suite.md" "^| trials | PASS | .* | 2/3 trials passed (duration_s, need 60 %); failed: 0.2 (min_duration 0.2 (FAIL)) |$"
contains "trials: suite single row" "$tmp/trial_suite_out/suite.md" "^| stand_pd | PASS | .* | max_com_drift "
contains "trials: suite json" "$tmp/trial_suite_out/suite.json" '"failed_values": \["0.2"\]'
# ---- end of the trial-set block ----

# keyboard driving without a terminal: keys from a pipe, then the time limit ends it
printf 'www' | $hector drive --max-time 1.5 --speed 100 > "$tmp/drive.txt" 2>&1
# keyboard driving without a terminal: keys from a pipe, then the time limit ends it; the
# session writes a log like run, and the speed stays within controller.max_vx
printf 'www' | $hector drive --max-time 1.5 --speed 100 --no-plots --out "$tmp/drive" \
  > "$tmp/drive.txt" 2>&1
check "drive from a pipe" 0 $?
contains "drive state line" "$tmp/drive.txt" "cmd vx +0.30"
for f in log.csv metrics.json config.yaml; do
  [ -s "$tmp/drive/$f" ] && passes=$((passes + 1)) || { echo "FAIL: drive: $f missing"; fails=$((fails + 1)); }
done
contains "drive log header" "$tmp/drive/log.csv" "t_s,com_x_m"
contains "drive verdict" "$tmp/drive/metrics.json" '"passed": true'
printf 'wwwwwwwwww' | $hector drive --max-time 0.5 --speed 100 --no-plots --out "$tmp/drive_v" \
  --set controller.max_vx=0.5 > "$tmp/drive_v.txt" 2>&1
check "drive within max_vx" 0 $?
contains "drive speed limit" "$tmp/drive_v.txt" "cmd vx +0.50"
printf 'q' | $hector drive --max-time 5 --speed 100 --no-plots --out "$tmp/drive_q" \
  > "$tmp/drive_q.txt" 2>&1
check "drive quit with Q" 0 $?
contains "drive ended by Q" "$tmp/drive_q/metrics.json" '"stopped": true'

# QP solve: JSON lines with the documented keys; the default solver is auto and says which
# solver answered; a failed solve exits non-zero
$hector qp solve "$qpdata/hector/h10_walking_amp1_0000.txt" --json --reps 3 > "$tmp/qp.json" 2>&1
check "qp solve" 0 $?
for key in name format solver status objective primal_residual dual_residual iterations solve_time_s; do
  contains "qp json $key" "$tmp/qp.json" "\"$key\""
done
contains "qp solved" "$tmp/qp.json" '"status": *"solved"'
contains "qp auto picks dense" "$tmp/qp.json" '"solver": *"dense"'
# auto on a linear program with a quadratic part (QSC205: 11 of 203 variables with curvature)
# runs the interior point; with --max-iterations 3 it fails and the dense solver does not
# finish either: exit 1, both attempts named
$hector qp solve "$qpdata/maros/qps/QSC205.QPS" --reps 1 > "$tmp/qsc205.txt" 2>&1
check "qp auto QSC205" 0 $?
contains "qp auto QSC205 by riccati" "$tmp/qsc205.txt" "solved *solver riccati"
$hector qp solve "$qpdata/maros/qps/QSC205.QPS" --reps 1 --max-iterations 3 > "$tmp/qsc205_3.txt" 2>&1
check "qp auto QSC205 at 3 iterations" 1 $?
contains "qp auto fallback named" "$tmp/qsc205_3.txt" "(after riccati max_iterations)"
printf '2 1\n1 0 0 1\n0 0\n1 1\n-1e20 -1e20\n1e20 1e20\n3\n1\n' > "$tmp/infeasible.txt"
$hector qp solve "$tmp/infeasible.txt" > "$tmp/inf.txt" 2>&1
check "qp infeasible exits 1" 1 $?
$hector qp solve "$tmp/infeasible.txt" --solver nosuch > "$tmp/nosolver.txt" 2>&1
check "qp unknown solver exits 2" 2 $?
contains "qp unknown solver lists the known" "$tmp/nosolver.txt" "known: dense, riccati, auto"

# --dump-qp with the riccati MPC: DIR/qp_<tick>.txt (condensed) and DIR/ocp/qp_<tick>.txt
# (stage-wise) once the MPC runs (after the 1 s stand-up); both read by qp solve with the same
# optimum
$hector run "$repo/scenarios/stand.yaml" --set duration_s=1.05 --set mpc.solver=riccati \
  --no-plots --out "$tmp/dump" --dump-qp "$tmp/qps" > "$tmp/dump.txt" 2>&1
check "run --dump-qp" 0 $?
first=$(ls "$tmp/qps/ocp" | head -1)
if [ -n "$first" ] && [ -s "$tmp/qps/$first" ]; then
  passes=$((passes + 1))
  $hector qp solve "$tmp/qps/$first" "$tmp/qps/ocp/$first" --json --reps 1 > "$tmp/dumps.json" 2>&1
  check "qp solve both dumps" 0 $?
  contains "qp ocp format" "$tmp/dumps.json" '"format": *"ocp"'
  objectives=$(sed -n 's/.*"objective": *\([^,]*\),.*/\1/p' "$tmp/dumps.json")
  if awk -v a="$(echo "$objectives" | sed -n 1p)" -v b="$(echo "$objectives" | sed -n 2p)" \
       'BEGIN { d = a - b; if (d < 0) d = -d; s = a < 0 ? -a : a; exit !(d <= 1e-6 * (s > 1 ? s : 1)) }'; then
    passes=$((passes + 1))
  else
    echo "FAIL: condensed and OCP dumps of one tick differ in their optimum: $objectives"
    fails=$((fails + 1))
  fi
else
  echo "FAIL: --dump-qp wrote no ocp/qp_<tick>.txt next to qp_<tick>.txt"; ls -R "$tmp/qps"
  fails=$((fails + 1))
fi

# hector render: a PNG of a scenario's scene with its terrain, on a virtual display
# (tools/with_xvfb.sh, as CI renders); without a display exit 2 and the hint to use xvfb-run
"$repo/tools/with_xvfb.sh" $hector render "$repo/scenarios/walk.yaml" \
  --set terrain.type=random_slats --width 320 --height 180 --out "$tmp/render.png" \
  > "$tmp/render.txt" 2>&1
check "render random slats" 0 $?
contains "render message" "$tmp/render.txt" "terrain random_slats, t = 0.000 s"
if [ "$(head -c 4 "$tmp/render.png" 2>/dev/null | tail -c 3)" = "PNG" ] &&
   [ "$(stat -c %s "$tmp/render.png")" -gt 5000 ]; then passes=$((passes + 1)); else
  echo "FAIL: render: $tmp/render.png is no PNG with a picture"; fails=$((fails + 1)); fi
# --time steps the closed loop before the frame
"$repo/tools/with_xvfb.sh" $hector render "$repo/scenarios/walk.yaml" --set terrain.type=slats \
  --time 0.5 --width 320 --height 180 --out "$tmp/render_t.png" > "$tmp/render_t.txt" 2>&1
check "render at a time" 0 $?
contains "render time" "$tmp/render_t.txt" "t = 0.500 s"
env -u DISPLAY $hector render "$repo/scenarios/walk.yaml" --out "$tmp/nodisp.png" \
  > "$tmp/render_nodisp.txt" 2>&1
check "render without display" 2 $?
contains "render without display hint" "$tmp/render_nodisp.txt" "xvfb-run"
$hector render "$repo/scenarios/walk.yaml" --set terrain.type=rocks > "$tmp/render_bad.txt" 2>&1
check "render bad terrain" 2 $?
contains "render bad terrain names the key" "$tmp/render_bad.txt" "terrain.type"
# the crossing criterion needs a terrain field: pass.cross on flat ground is bad input
$hector run "$repo/scenarios/walk.yaml" --set pass.cross=true --set duration_s=0.1 --no-plots \
  --out "$tmp/cross_flat" > "$tmp/cross_flat.txt" 2>&1
check "pass.cross on flat ground" 2 $?
contains "pass.cross message" "$tmp/cross_flat.txt" "pass.cross"

echo "$passes passed, $fails failed"
[ "$fails" = 0 ]

#!/usr/bin/env bash
# End-to-end checks of the `hector` CLI (SPEC section 12): exit codes 0 pass / 1 fail / 2 bad
# input, messages that name the file, line and key, logs written on every exit path, --help on
# every subcommand, and `hector qp solve --json`.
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
for sub in "" run suite config drive qp "qp solve"; do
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
contains "mpc line" "$tmp/mpc.txt" "mpc:     dense h 10,"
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

# keyboard driving without a terminal: keys from a pipe, then the time limit ends it
printf 'www' | $hector drive --max-time 1.5 --speed 100 > "$tmp/drive.txt" 2>&1
check "drive from a pipe" 0 $?
contains "drive state line" "$tmp/drive.txt" "cmd vx +0.30"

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

echo "$passes passed, $fails failed"
[ "$fails" = 0 ]

#!/usr/bin/env bash
# `hector sweep` end to end (issue #18): bad input exits 2 naming file, key and reason; a short
# real sweep runs its trials as workers and writes trials.jsonl and summary.json; --trial K
# reruns one trial as a normal run (log, metrics, plots) with the same draws. Usage:
#   sweep_cli_test.sh HECTOR SOURCE_DIR
set -uo pipefail
hector="$1"
src="$(realpath "$2")"
tmp="$(mktemp -d /tmp/hector_sweep_cli.XXXXXX)"
trap 'rm -rf "$tmp"' EXIT
failures=0
check() {  # check NAME EXPECTED ACTUAL
  if [ "$2" != "$3" ]; then
    echo "FAIL: $1: expected $2, got $3"
    failures=$((failures + 1))
  else
    echo "ok: $1"
  fi
}
contains() {  # contains NAME FILE TEXT
  if grep -qF -- "$3" "$2"; then
    echo "ok: $1"
  else
    echo "FAIL: $1: '$3' not in $2:"
    cat "$2"
    failures=$((failures + 1))
  fi
}

cat > "$tmp/bad.yaml" <<YAML
name: bad
base: $src/scenarios/push.yaml
trials: 3
draws:
  - {key: mpc.horizon, choice: [10, 20]}
YAML
"$hector" sweep "$tmp/bad.yaml" --out "$tmp/bad" >"$tmp/bad.txt" 2>&1
check "tuning key exits 2" 2 $?
contains "tuning key message" "$tmp/bad.txt" "$tmp/bad.yaml:5: key 'draws[0].key'"
"$hector" sweep "$tmp/missing.yaml" --out "$tmp/x" >"$tmp/missing.txt" 2>&1
check "missing sweep file exits 2" 2 $?
"$hector" sweep merge "$tmp/nowhere" --out "$tmp/m" >"$tmp/merge.txt" 2>&1
check "merge of a non-sweep folder exits 2" 2 $?
contains "merge message" "$tmp/merge.txt" "not the folder of a sweep run"

cat > "$tmp/small.yaml" <<YAML
name: small
base: $src/scenarios/push.yaml
trials: 3
seed: 2
set: [duration_s=0.3, pass.max_recovery_error=null, pass.recovery_time=null]
push:
  direction_deg: {uniform: [0, 360]}
  impulse: 1
  start: 0.1
draws:
  - {key: sim.seed, integer: [1, 100]}
YAML
"$hector" sweep "$tmp/small.yaml" --out "$tmp/small" --shard 4/2 >"$tmp/shard.txt" 2>&1
check "bad shard exits 2" 2 $?
"$hector" sweep "$tmp/small.yaml" --out "$tmp/small" --jobs 2 >"$tmp/small.txt" 2>&1
check "small sweep runs" 0 $?
check "one line per trial" 3 "$(wc -l <"$tmp/small/trials.jsonl")"
contains "summary on stdout" "$tmp/small.txt" "95 % Wilson interval"
contains "summary.json" "$tmp/small/summary.json" "\"wilson95\""
"$hector" sweep "$tmp/small.yaml" --out "$tmp/small" --trial 1 --quiet >"$tmp/trial.txt" 2>&1
check "--trial 1 runs" 0 $?
for f in log.csv metrics.json config.yaml; do
  [ -f "$tmp/small/trial_1/$f" ]
  check "--trial 1 wrote $f" 0 $?
done
ls "$tmp/small/trial_1/"*.png >/dev/null 2>&1
check "--trial 1 wrote its plots" 0 $?
# the rerun drew what the sweep's trial 1 drew
seed="$(grep '"trial":1,' "$tmp/small/trials.jsonl" | sed 's/.*"sim.seed":\([0-9]*\).*/\1/')"
contains "--trial 1 prints its draws" "$tmp/trial.txt" "sim.seed=$seed"
"$hector" sweep "$tmp/small.yaml" --out "$tmp/small" --min-passed 4 --quiet >"$tmp/min.txt" 2>&1
check "--min-passed above the trials exits 1" 1 $?

if [ "$failures" -ne 0 ]; then
  echo "$failures check(s) failed"
  exit 1
fi
echo "all sweep CLI checks passed"

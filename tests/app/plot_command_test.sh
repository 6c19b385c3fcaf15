#!/usr/bin/env bash
# `hector plot RUN_DIR [--window T0 T1]` (SPEC section 12): redraws a finished run's PNG
# figures from its log.csv, with the pushes (from the log), the payload pick and drop and the
# detail window (from the run's config.yaml; `hector run --plot-window` records it there), and
# exits 2 with a message for a folder that is not a run.
# Usage: plot_command_test.sh HECTOR_BINARY
set -u
hector="$1"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fails=0; passes=0
check() {  # check NAME EXPECTED_EXIT ACTUAL_EXIT
  if [ "$2" = "$3" ]; then passes=$((passes + 1)); else echo "FAIL: $1: exit $3, expected $2"; fails=$((fails + 1)); fi
}
contains() {  # contains NAME FILE TEXT
  if grep -q -- "$3" "$2"; then passes=$((passes + 1)); else echo "FAIL: $1: '$3' not in:"; cat "$2"; fails=$((fails + 1)); fi
}

# a short PD stand run with a push and a payload, no plots: what a finished run leaves
cat > "$tmp/scenario.yaml" <<'YAML'
name: plot_test
robot: humanoid
use_fixture: true
duration_s: 1.2
disturbances:
  - {t: 0.4, duration: 0.1, force: [15, 0, 0]}
payloads:
  - {t_pick: 0.6, t_drop: 1.0, mass: 1.5}
YAML
$hector run "$tmp/scenario.yaml" --no-plots --quiet --plot-window 0.3 0.9 --out "$tmp/run" \
  > "$tmp/run.txt" 2>&1
check "run" 0 $?
contains "--plot-window recorded" "$tmp/run/config.yaml" "plot_window"
[ ! -e "$tmp/run/forces.png" ] && passes=$((passes + 1)) || { echo "FAIL: --no-plots wrote a PNG"; fails=$((fails + 1)); }

$hector plot "$tmp/run" > "$tmp/plot.txt" 2>&1
check "plot" 0 $?
for f in com.png forces.png torques.png attitude.png external.png; do
  # a blank figure is a few kB; curves, labels and legends make it larger
  size=$(stat -c %s "$tmp/run/$f" 2>/dev/null || echo 0)
  [ "$size" -gt 20000 ] && passes=$((passes + 1)) || { echo "FAIL: plot: $f missing or $size bytes"; fails=$((fails + 1)); }
  contains "plot prints $f" "$tmp/plot.txt" "plot: .*$f"
done
contains "window from config.yaml" "$tmp/run/plots.gp" "set xrange \[0.3:0.9\]"
contains "push marked" "$tmp/run/plots.gp" '"push 15 N +x"'
contains "pick marked" "$tmp/run/plots.gp" '"pick 1.5 kg"'
contains "drop marked" "$tmp/run/plots.gp" '"drop 1.5 kg"'
contains "title from the scenario" "$tmp/run/plots.gp" '"plot_test: '

# --window overrides the run's window
$hector plot "$tmp/run" --window 0.1 0.5 > "$tmp/plot2.txt" 2>&1
check "plot --window" 0 $?
contains "--window" "$tmp/run/plots.gp" "set xrange \[0.1:0.5\]"

# not a run folder: exit 2 naming the cause
$hector plot "$tmp/nonexistent" > "$tmp/bad1.txt" 2>&1
check "no such folder" 2 $?
contains "no such folder message" "$tmp/bad1.txt" "nonexistent: key 'RUN_DIR': not a folder"
mkdir -p "$tmp/empty"
$hector plot "$tmp/empty" > "$tmp/bad2.txt" 2>&1
check "no log" 2 $?
contains "no log message" "$tmp/bad2.txt" "empty/log.csv: key 'RUN_DIR': no log.csv in the folder"
mkdir -p "$tmp/set/trial_1"
$hector plot "$tmp/set" > "$tmp/bad3.txt" 2>&1
check "trial set folder" 2 $?
contains "trial set hint" "$tmp/bad3.txt" "plot one trial, e.g. .*set/trial_1"
mkdir -p "$tmp/header" && echo "t_s,com_x_m" > "$tmp/header/log.csv"
$hector plot "$tmp/header" > "$tmp/bad4.txt" 2>&1
check "log without rows" 2 $?
contains "log without rows message" "$tmp/bad4.txt" "no t_s column with data"
$hector plot "$tmp/run" --window 0.9 0.3 > "$tmp/bad5.txt" 2>&1
check "window backwards" 2 $?
contains "window message" "$tmp/bad5.txt" "needs T0 < T1"
$hector run "$tmp/scenario.yaml" --no-plots --plot-window 2 1 --out "$tmp/x" > "$tmp/bad6.txt" 2>&1
check "run --plot-window backwards" 2 $?
contains "run window message" "$tmp/bad6.txt" "plot_window"
$hector plot --help > "$tmp/help.txt" 2>&1
check "plot --help" 0 $?
contains "help names --window" "$tmp/help.txt" "\-\-window"

echo "plot_command_test: $passes passed, $fails failed"
[ "$fails" -eq 0 ]

#!/usr/bin/env bash
# Stepping recovery in closed loop (control/step_recovery.h, issue #18 item 4): standing, 0.1 s
# pushes of 14 N s forward, 10 N s backward and 10 N s to the left and to the right, beyond
# what the stance alone holds (docs/sweeps.md: 6.4, 3.4, 6.4 and 6.4 N s), are survived by
# stepping (the log's step_recovery column shows the steps), and the same pushes with the
# stepping switched off end in a fall. Laterally the recovery steps reach wider than walking's
# foothold limit (controller.step_recovery.max_step_width; with walking's 0.40 m, 10 N s fell).
# Usage: step_recovery_test.sh HECTOR_BINARY REPO_DIR
set -u
hector="$1"; repo="$2"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0; passes=0
expect() {  # expect NAME CONDITION_TEXT RESULT(0 ok)
  if [ "$3" = 0 ]; then passes=$((passes + 1)); else echo "FAIL: $1: $2"; fails=$((fails + 1)); fi
}
fall_time() { sed -n 's/.*"fall_time_s": \([-0-9.e]*\),.*/\1/p' "$1/metrics.json" | head -1; }
stepped() {  # 0 when the log's step_recovery column is 1 somewhere
  awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == "step_recovery") c = i; next }
           c && $c == 1 { found = 1 } END { exit found ? 0 : 1 }' "$1/log.csv"
}
for push in "forward 140,0,0" "backward -100,0,0" "left 0,100,0" "right 0,-100,0"; do
  set -- $push
  name=$1; force=$2
  for mode in on off; do
    extra=()
    [ "$mode" = off ] && extra=(--set controller.step_recovery.enabled=false)
    "$hector" run "$repo/scenarios/push.yaml" --no-plots --quiet --out "$tmp/$name-$mode" \
      --set duration_s=5 --set "disturbances=[{t: 2.0, duration: 0.1, force: [$force]}]" \
      "${extra[@]}" > "$tmp/$name-$mode.txt" 2>&1
    ft=$(fall_time "$tmp/$name-$mode")
    if [ "$mode" = on ]; then
      [ "$ft" = "-1" ]; expect "$name push with stepping" "fell at t = $ft s" $?
      stepped "$tmp/$name-$mode"; expect "$name push with stepping" "no recovery step in the log" $?
    else
      [ -n "$ft" ] && [ "$ft" != "-1" ]; expect "$name push without stepping" "did not fall ($ft)" $?
    fi
  done
done
echo "step_recovery_test: $passes passed, $fails failed"
[ "$fails" -eq 0 ]

#!/usr/bin/env bash
# A randomized push set (issue #12 item 5): N trials standing and N walking, each one run of
# `hector run` with one push at the trunk CoM in a random horizontal direction, at SPEC
# section 10's magnitudes (impulse 0.1 s; 30 N along x, 40 N along y, and the ellipse in
# between for other directions), at a random time (standing) or a random gait phase
# (walking at 0.6 m/s: uniform over one 0.4 s gait period after the gait has settled).
# Success: no fall (ground truth) and, standing, the CoM back within 2 cm within 2 s.
# Trials are seeded and reproducible: trial K uses the K-th draw of an awk RNG seeded with
# SEED. Prints one line per trial and the success counts; writes DIR/trials.tsv.
#
# SCALE multiplies the magnitudes (1 = SPEC's; larger sets find where the controller breaks).
#
# Usage: tools/push_set.sh HECTOR_BINARY OUT_DIR [N_PER_SET=20] [SEED=1] [SCALE=1]
#                          [-- extra run args]
# Example (the long run of docs/mpc_model.md):
#   tools/push_set.sh build/hector out/push_set 20 1 1.75
#   tools/push_set.sh build/hector out/push_set_gt 20 1 1 -- --set control.state_source=ground_truth
set -euo pipefail
bin="$1"
out="$2"
n="${3:-20}"
seed="${4:-1}"
scale="${5:-1}"
shift $(( $# < 5 ? $# : 5 ))
[ "${1:-}" = "--" ] && shift
extra=("$@")
mkdir -p "$out"
tsv="$out/trials.tsv"
printf 'set\ttrial\tdir_deg\tforce_N\tt_push_s\tpassed\tfell\tmax_recovery_error_m\n' > "$tsv"

# trial parameters: direction, magnitude on the 30/40 N ellipse, push time
draws=$(awk -v n="$n" -v seed="$seed" -v scale="$scale" 'BEGIN {
  srand(seed);
  for (i = 0; i < 2 * n; i++) {
    th = 2 * 3.14159265358979 * rand();
    c = cos(th); s = sin(th);
    f = scale / sqrt(c * c / 900 + s * s / 1600);
    u = rand();
    printf "%d %.1f %.2f %.4f %.4f %.4f\n", i, th * 180 / 3.14159265358979, f, c * f, s * f, u;
  }
}')

passed_stand=0
passed_walk=0
# one trial's scenario: the state source is the scenario default (the estimator); pass
# `-- --set control.state_source=ground_truth` to run the set on ground truth
write_trial() {  # file set_name i duration commands_yaml pass_yaml
  cat > "$1" <<EOF
name: push_set_$2_$3
description: random push set, $2 trial $3
robot: humanoid
duration_s: $4
initial:
  keyframe: stand
control:
  commands:
$5
disturbances:
  - {t: $t_push, duration: 0.1, force: [$fx, $fy, 0]}
pass:
  must_not_fall: true
$6
EOF
}

while read -r i deg f fx fy u; do
  if (( i < n )); then
    set_name=stand
    # standing: any time in [2, 4) s, judged over the next 3 s
    t_push=$(awk -v u="$u" 'BEGIN { printf "%.4f", 2 + 2 * u }')
    dur=$(awk -v t="$t_push" 'BEGIN { printf "%.2f", t + 3.5 }')
    write_trial "$out/trial_$i.yaml" stand "$i" "$dur" "    - {t: 0.0}" \
      "  max_recovery_error: 0.02
  recovery_time: 2"
  else
    set_name=walk
    # walking at 0.6 m/s: a uniform phase of the 0.4 s gait period, 4 s after the start
    t_push=$(awk -v u="$u" 'BEGIN { printf "%.4f", 6.0 + 0.4 * u }')
    dur=$(awk -v t="$t_push" 'BEGIN { printf "%.2f", t + 3.0 }')
    write_trial "$out/trial_$i.yaml" walk "$i" "$dur" "    - {t: 0.0}
    - {t: 1.5, vx: 0.6, gait: walk, ramp_s: 1.0}" ""
  fi
  rc=0
  "$bin" run "$out/trial_$i.yaml" --out "$out/run_$i" --no-plots --quiet "${extra[@]}" \
    > "$out/run_$i.txt" 2>&1 || rc=$?
  if (( rc > 1 )); then
    echo "trial $i: hector run failed with exit $rc (see $out/run_$i.txt)" >&2
    exit "$rc"
  fi
  metrics="$out/run_$i/metrics.json"
  fell=$(grep -o '"fell": [a-z]*' "$metrics" | head -1 | awk '{print $2}')
  rec=$(grep -o '"max_recovery_error_m": [^,]*' "$metrics" | head -1 | awk '{print $2}')
  ok=$(( rc == 0 ? 1 : 0 ))
  if [ "$set_name" = stand ]; then passed_stand=$((passed_stand + ok)); else passed_walk=$((passed_walk + ok)); fi
  printf '%s\t%d\t%s\t%s\t%s\t%d\t%s\t%s\n' "$set_name" "$i" "$deg" "$f" "$t_push" "$ok" "$fell" "$rec" >> "$tsv"
  printf '%-5s trial %2d: dir %6s deg  %5s N  t %7s s  %s\n' "$set_name" "$i" "$deg" "$f" "$t_push" \
    "$([ $ok = 1 ] && echo pass || echo FAIL)"
done <<< "$draws"
echo "standing: $passed_stand of $n passed; walking: $passed_walk of $n passed ($tsv)"

#!/usr/bin/env bash
# Terrain margins beyond the paper (issue #14 item 4), measured with the one controller:
#  - slope: the scenario slope.yaml / biped_slope.yaml (0.4 m/s, mu 0.7, up and down) at
#    steeper angles, and at 0.6 m/s;
#  - slats: one loose stacked slat of height H across the path (slats.yaml with
#    slat_heights=[H]) at 0.6 m/s, H in 6..12 cm (board stacks of round(H / 2 cm));
#  - random slats: random_slats.yaml at 0.6 m/s over seeds 0..19.
# Each line: form, terrain, parameter, PASS/FAIL and the failing reason; all runs on the
# estimated state, judged on ground truth. Writes DIR/margins.tsv.
#
# Usage: tools/terrain_margins.sh HECTOR_BINARY OUT_DIR [-- extra run args]
# Example (docs/terrain.md): tools/terrain_margins.sh build/hector out/terrain_margins
set -euo pipefail
bin="$1"
out="$2"
shift 2
[ "${1:-}" = "--" ] && shift
extra=("$@")
repo="$(cd "$(dirname "$0")/.." && pwd)"
mkdir -p "$out"
tsv="$out/margins.tsv"
printf 'form\tterrain\tparameter\tpassed\tdetail\n' > "$tsv"

# one run: form terrain parameter scenario [args...]; appends a line
run() {
  local form="$1" terrain="$2" param="$3" scenario="$4"
  shift 4
  local dir="$out/${form}_${terrain}_${param}"
  local verdict
  if "$bin" run "$repo/scenarios/$scenario" --out "$dir" --no-plots --quiet "$@" "${extra[@]}" \
      > "$dir.txt" 2>&1; then
    verdict=PASS
  else
    verdict=FAIL
  fi
  local detail
  detail="$(tail -1 "$dir.txt")"
  printf '%s\t%s\t%s\t%s\t%s\n' "$form" "$terrain" "$param" "$verdict" "$detail" | tee -a "$tsv"
}

for form in humanoid biped; do
  pre=""
  [ "$form" = biped ] && pre="biped_"
  for deg in 18 20 22 24 26 28; do
    run "$form" slope "${deg}deg_0.4mps" "${pre}slope.yaml" --set terrain.slope_deg="$deg"
  done
  for deg in 14 16 18; do
    run "$form" slope "${deg}deg_0.6mps" "${pre}slope.yaml" --set terrain.slope_deg="$deg" \
      --set 'control.commands[1].vx=0.6'
  done
  for h in 0.06 0.07 0.08 0.09 0.10 0.12; do
    run "$form" slat "${h}m" "${pre}slats.yaml" --set "terrain.slat_heights=[$h]"
  done
  run "$form" random_slats "seeds_0-19" "${pre}random_slats.yaml" \
    --set 'trials.values=[0,1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16,17,18,19]'
done
echo "table: $tsv"

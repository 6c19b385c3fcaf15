#!/usr/bin/env bash
# `hector view` (src/hector/app/view_command.cc on src/hector/viewer/viewer_window.cc) in a
# real X server: opens the viewer on a scenario for 1.5 simulated seconds, takes a screenshot
# of the window and checks that the robot is drawn in the middle of it (the tracking camera
# keeps the trunk there; the robot's orange links, hector_common.xml material hector_link,
# appear nowhere in the blue sky and floor) and that the process closed cleanly with exit 0;
# that an overlay is drawn (the MPC force arrows' green, viewer/overlays.h mpc_force_rgba,
# which nothing else in the scene has); then the exit code 2 on bad input and without a
# display.
# Usage (ctest runs it under tools/with_xvfb.sh): viewer_window_test.sh HECTOR_BINARY REPO
set -u
hector="$1"; repo="$2"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fails=0; passes=0
ok() { passes=$((passes + 1)); }
bad() { echo "FAIL: $*"; fails=$((fails + 1)); }
if [ -z "${DISPLAY:-}" ]; then
  echo "FAIL: no X display: run under tools/with_xvfb.sh (ctest does)"
  exit 1
fi
width=480; height=360

# count_pixels PNG X Y W H AWK_CONDITION: pixels of the crop (r, g, b in 0..255) that match
count_pixels() {
  ffmpeg -v error -i "$1" -vf "crop=$4:$5:$2:$3" -f rawvideo -pix_fmt rgb24 - 2>/dev/null |
    od -An -v -tu1 -w3 | awk "{ r = \$1; g = \$2; b = \$3; if ($6) n++ } END { print n + 0 }"
}
orange='r > g + 40 && r > b + 80'
green='g > r + 80 && g > b + 80'

# the stand scenario, standing on the MPC after the 1 s stand-up
shot="$tmp/view.png"
"$hector" view "$repo/scenarios/stand.yaml" --width $width --height $height \
  --screenshot "$shot" --exit-after 1.5 > "$tmp/view.txt" 2>&1
code=$?
if [ "$code" = 0 ]; then ok; else bad "hector view: exit $code"; cat "$tmp/view.txt"; fi
if grep -q "wrote $shot" "$tmp/view.txt"; then ok; else bad "no 'wrote' line"; cat "$tmp/view.txt"; fi
size=$(ffprobe -v error -show_entries stream=width,height -of csv=p=0 "$shot" 2>/dev/null)
if [ "$size" = "$width,$height" ]; then ok; else bad "screenshot size '$size', expected $width,$height"; fi
# the robot: orange link pixels in the middle third of the window
robot=$(count_pixels "$shot" $((width / 3)) $((height / 3)) $((width / 3)) $((height / 3)) "$orange")
if [ "$robot" -gt 200 ]; then ok; else bad "robot: only $robot orange pixels in the centre"; fi
# the overlays: the MPC's force arrows at the feet (about 90 green pixels here; none without
# the overlays)
arrows=$(count_pixels "$shot" 0 0 $width $height "$green")
if [ "$arrows" -gt 20 ]; then ok; else bad "overlay: only $arrows green (MPC force) pixels"; fi
# and not a frame filled with one colour: the right edge (sky, floor) has no orange
edge=$(count_pixels "$shot" $((width * 7 / 8)) $((height / 3)) $((width / 8)) $((height / 3)) "$orange")
if [ "$edge" -lt 20 ]; then ok; else bad "background: $edge orange pixels at the right edge"; fi

# without a scenario: the stand scenario driven by the operator (exit 0, robot drawn)
shot2="$tmp/operator.png"
"$hector" view --width $width --height $height --screenshot "$shot2" --exit-after 0.3 \
  > "$tmp/operator.txt" 2>&1
code=$?
if [ "$code" = 0 ]; then ok; else bad "hector view (no scenario): exit $code"; cat "$tmp/operator.txt"; fi
robot=$(count_pixels "$shot2" $((width / 3)) $((height / 3)) $((width / 3)) $((height / 3)) "$orange")
if [ "$robot" -gt 200 ]; then ok; else bad "operator view: only $robot orange pixels"; fi

# bad input: exit 2, naming the key, before any window opens
"$hector" view --set gamepad.buttons.jump=a --exit-after 0.1 > "$tmp/pad.txt" 2>&1
code=$?
if [ "$code" = 2 ] && grep -q "gamepad.buttons.jump" "$tmp/pad.txt"; then ok; else
  bad "unknown gamepad key: exit $code"; cat "$tmp/pad.txt"; fi
"$hector" view --set gamepad.buttons.stand=triangle --exit-after 0.1 > "$tmp/button.txt" 2>&1
code=$?
if [ "$code" = 2 ] && grep -q "triangle" "$tmp/button.txt"; then ok; else
  bad "unknown button name: exit $code"; cat "$tmp/button.txt"; fi
"$hector" view --speed 3 > "$tmp/speed.txt" 2>&1
code=$?
if [ "$code" = 2 ] && grep -q -- "--speed" "$tmp/speed.txt"; then ok; else
  bad "bad --speed: exit $code"; cat "$tmp/speed.txt"; fi
# no display: exit 2 and the hint to use xvfb-run
env -u DISPLAY "$hector" view --exit-after 0.1 > "$tmp/nodisp.txt" 2>&1
code=$?
if [ "$code" = 2 ] && grep -q "xvfb-run" "$tmp/nodisp.txt"; then ok; else
  bad "no display: exit $code"; cat "$tmp/nodisp.txt"; fi

echo "viewer_window_test: $passes passed, $fails failed"
[ "$fails" = 0 ]

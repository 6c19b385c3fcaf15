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

# without a scenario: the stand scenario driven by the operator, with keys pressed at
# simulated times (--press): W drives, F pushes along the camera's view, backspace resets the
# simulation (a new plant and model in the same window), and the session goes on to 1.3 s
# after the reset with the robot and the overlays drawn
shot2="$tmp/operator.png"
"$hector" view --width $width --height $height --screenshot "$shot2" --exit-after 1.3 \
  --press W@0.2 --press F@0.6 --press BACKSPACE@0.8 > "$tmp/operator.txt" 2>&1
code=$?
if [ "$code" = 0 ]; then ok; else bad "hector view --press: exit $code"; cat "$tmp/operator.txt"; fi
for line in "t = 0.200 s: keyboard: vx +0.10  vy +0.00" "t = 0.600 s: push 40 N for 0.10 s along W" \
            "t = 0.800 s: reset" "wrote $shot2 (${width}x$height, t = 1.300 s)"; do
  if grep -q "$line" "$tmp/operator.txt"; then ok; else
    bad "--press: no '$line' in:"; cat "$tmp/operator.txt"; fi
done
robot=$(count_pixels "$shot2" $((width / 3)) $((height / 3)) $((width / 3)) $((height / 3)) "$orange")
if [ "$robot" -gt 200 ]; then ok; else bad "after the reset: only $robot orange pixels"; fi
arrows=$(count_pixels "$shot2" 0 0 $width $height "$green")
if [ "$arrows" -gt 20 ]; then ok; else bad "after the reset: only $arrows green pixels"; fi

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
"$hector" view --press F1@x > "$tmp/press.txt" 2>&1
code=$?
if [ "$code" = 2 ] && grep -q -- "--press F1@x" "$tmp/press.txt"; then ok; else
  bad "bad --press: exit $code"; cat "$tmp/press.txt"; fi
# no display: exit 2 and the hint to use xvfb-run
env -u DISPLAY "$hector" view --exit-after 0.1 > "$tmp/nodisp.txt" 2>&1
code=$?
if [ "$code" = 2 ] && grep -q "xvfb-run" "$tmp/nodisp.txt"; then ok; else
  bad "no display: exit $code"; cat "$tmp/nodisp.txt"; fi

echo "viewer_window_test: $passes passed, $fails failed"
[ "$fails" = 0 ]

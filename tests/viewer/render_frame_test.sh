#!/usr/bin/env bash
# hector_render_frame (src/hector/viewer/render_frame.cc): PNG snapshots of the repository's
# models on a virtual display, and its exit code 2 on bad input and without a display.
# Usage (ctest runs it under tools/with_xvfb.sh): render_frame_test.sh RENDER_FRAME_BINARY REPO
set -u
render="$1"; repo="$2"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fails=0; passes=0
ok() { passes=$((passes + 1)); }
bad() { echo "FAIL: $*"; fails=$((fails + 1)); }
if [ -z "${DISPLAY:-}" ]; then
  echo "FAIL: no X display: run under tools/with_xvfb.sh (ctest does)"
  exit 1
fi

# both robot forms at their stand keyframe: a PNG of the asked size with a picture in it
for model in hector_humanoid hector_biped; do
  png="$tmp/$model.png"
  if "$render" "$repo/models/$model.xml" "$png" --key stand --width 320 --height 240 \
       > "$tmp/$model.txt" 2>&1; then ok; else bad "$model: exit $?"; cat "$tmp/$model.txt"; fi
  if [ "$(head -c 8 "$png" 2>/dev/null | tail -c 7 | head -c 3)" = "PNG" ]; then ok; else
    bad "$model: $png is not a PNG"; fi
  size=$(ffprobe -v error -show_entries stream=width,height -of csv=p=0 "$png" 2>/dev/null)
  if [ "$size" = "320,240" ]; then ok; else bad "$model: size '$size', expected 320,240"; fi
  # a blank frame compresses to well under 2 kB; the robot, floor and sky make it larger
  bytes=$(stat -c %s "$png" 2>/dev/null || echo 0)
  if [ "$bytes" -gt 5000 ]; then ok; else bad "$model: $png has only $bytes bytes"; fi
done

# bad input: exit 2 with a message naming the problem
"$render" "$repo/models/hector_humanoid.xml" "$tmp/x.png" --key no_such_key > "$tmp/key.txt" 2>&1
code=$?
if [ "$code" = 2 ] && grep -q "no_such_key" "$tmp/key.txt"; then ok; else
  bad "unknown keyframe: exit $code"; cat "$tmp/key.txt"; fi
"$render" "$tmp/missing.xml" "$tmp/x.png" > "$tmp/missing.txt" 2>&1
code=$?
if [ "$code" = 2 ] && grep -q "missing.xml" "$tmp/missing.txt"; then ok; else
  bad "missing model: exit $code"; cat "$tmp/missing.txt"; fi
# no display: exit 2 and the hint to use xvfb-run, not a crash
env -u DISPLAY "$render" "$repo/models/hector_biped.xml" "$tmp/x.png" > "$tmp/nodisp.txt" 2>&1
code=$?
if [ "$code" = 2 ] && grep -q "xvfb-run" "$tmp/nodisp.txt"; then ok; else
  bad "no display: exit $code"; cat "$tmp/nodisp.txt"; fi

echo "render_frame_test: $passes passed, $fails failed"
[ "$fails" = 0 ]

#!/usr/bin/env bash
# `hector run --video` and `hector suite --video` end to end (src/hector/viewer/run_video.h,
# app/run_command.cc, app/suite_command.cc) on a virtual display: the MP4 has the frames and
# duration of the run at the asked frame rate (ffprobe); without a display, or with a frame
# rate other than 30 or 60 or an odd size, the command exits 2 before anything is simulated.
# Usage (ctest runs it under tools/with_xvfb.sh): video_cli_test.sh HECTOR_BINARY REPO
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
# frames,duration of an MP4's video stream, and its frame rate
probe() {
  ffprobe -v error -select_streams v:0 -count_frames \
    -show_entries stream=nb_read_frames,duration,r_frame_rate -of csv=p=0 "$1" 2>/dev/null
}

# run: 0.5 s of standing at 60 fps is 30 frames, 0.5 s
"$hector" run "$repo/scenarios/stand.yaml" --set duration_s=0.5 --video "$tmp/videos/stand.mp4" \
  --video-fps 60 --video-size 640x360 --out "$tmp/run" --no-plots > "$tmp/run.txt" 2>&1
code=$?
if [ "$code" -le 1 ] && ! grep -q "error" "$tmp/run.txt"; then ok; else
  bad "run --video: exit $code"; cat "$tmp/run.txt"; fi
if [ -f "$tmp/run/log.csv" ] && [ -f "$tmp/run/metrics.json" ]; then ok; else
  bad "run --video: no log or metrics in $tmp/run"; fi
info=$(probe "$tmp/videos/stand.mp4")
if [ "$info" = "60/1,0.500000,30" ]; then ok; else
  bad "run --video: ffprobe '$info', expected 60/1,0.500000,30"; fi
size=$(ffprobe -v error -select_streams v:0 -show_entries stream=width,height -of csv=p=0 \
  "$tmp/videos/stand.mp4" 2>/dev/null)
if [ "$size" = "640,360" ]; then ok; else bad "run --video-size 640x360: '$size'"; fi

# suite: one MP4 per scenario in the folder, at 30 fps by default (0.5 s: 15 frames)
"$hector" suite --only stand --set duration_s=0.5 --video "$tmp/suite_videos" \
  --video-size 640x360 --out "$tmp/suite" --no-plots > "$tmp/suite.txt" 2>&1
code=$?
if [ "$code" -le 1 ]; then ok; else bad "suite --video: exit $code"; cat "$tmp/suite.txt"; fi
info=$(probe "$tmp/suite_videos/stand.mp4")
if [ "$info" = "30/1,0.500000,15" ]; then ok; else
  bad "suite --video: ffprobe '$info', expected 30/1,0.500000,15"; ls -R "$tmp/suite_videos"; fi

# no display: exit 2 with the hint to use xvfb-run, nothing simulated (no run folder)
env -u DISPLAY "$hector" run "$repo/scenarios/stand.yaml" --video "$tmp/nodisp.mp4" \
  --out "$tmp/nodisp" > "$tmp/nodisp.txt" 2>&1
code=$?
if [ "$code" = 2 ] && grep -q "xvfb-run" "$tmp/nodisp.txt" && [ ! -e "$tmp/nodisp" ]; then ok; else
  bad "no display: exit $code"; cat "$tmp/nodisp.txt"; fi
env -u DISPLAY "$hector" suite --only stand --video "$tmp/nodisp_suite" --out "$tmp/nodisp_s" \
  > "$tmp/nodisp_s.txt" 2>&1
code=$?
if [ "$code" = 2 ] && grep -q "xvfb-run" "$tmp/nodisp_s.txt" && [ ! -e "$tmp/nodisp_s" ]; then ok
else bad "suite, no display: exit $code"; cat "$tmp/nodisp_s.txt"; fi

# a frame rate other than 30 or 60, a bad size: exit 2 naming the option
"$hector" run "$repo/scenarios/stand.yaml" --video "$tmp/x.mp4" --video-size 641x360 \
  --out "$tmp/size" > "$tmp/size.txt" 2>&1
code=$?
if [ "$code" = 2 ] && grep -q -- "--video-size" "$tmp/size.txt" && [ ! -e "$tmp/size" ]; then ok
else bad "--video-size 641x360: exit $code"; cat "$tmp/size.txt"; fi
"$hector" run "$repo/scenarios/stand.yaml" --video "$tmp/x.mp4" --video-fps 25 \
  --out "$tmp/fps" > "$tmp/fps.txt" 2>&1
code=$?
if [ "$code" = 2 ] && grep -q -- "--video-fps" "$tmp/fps.txt" && [ ! -e "$tmp/fps" ]; then ok; else
  bad "--video-fps 25: exit $code"; cat "$tmp/fps.txt"; fi

echo "video_cli_test: $passes passed, $fails failed"
[ "$fails" = 0 ]

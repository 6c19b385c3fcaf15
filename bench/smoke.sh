#!/usr/bin/env bash
# Smoke-runs every benchmark binary once (CI: built and run, never asserted; SPEC section 6).
# Usage: bench/smoke.sh BUILD_DIR
set -uo pipefail
build="${1:-build}"
status=0
for b in "$build"/bench/*_bench; do
  [ -x "$b" ] || continue
  name=$(basename "$b")
  if timeout 300 "$b" --benchmark_min_time=0.001 --benchmark_repetitions=1 \
       > "$build/bench/$name.smoke.txt" 2>&1; then
    echo "[bench smoke] $name ok"
  else
    echo "[bench smoke] $name FAILED (see $build/bench/$name.smoke.txt)"
    tail -20 "$build/bench/$name.smoke.txt"
    status=1
  fi
done
exit $status

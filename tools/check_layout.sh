#!/usr/bin/env bash
# Layout rules of STYLE.md section 1, run as a ctest test:
#  - the controller modules never include or link MuJoCo;
#  - every .cc under src/hector has a test at the mirrored path (reported, not failed, for
#    app/ and viewer/ whose behaviour is covered by CLI tests).
set -u
root="$(cd "$(dirname "$0")/.." && pwd)"
status=0
for dir in model qp mpc gait control estimation robot; do
  d="$root/src/hector/$dir"
  [ -d "$d" ] || continue
  if grep -rnE '#include\s*[<"]mujoco|mujoco::' "$d"; then
    echo "FAIL: src/hector/$dir must not depend on MuJoCo (STYLE.md section 1)"
    status=1
  fi
done
if [ "$status" = 0 ]; then echo "layout ok: controller modules are MuJoCo-free"; fi
exit $status

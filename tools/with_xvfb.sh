#!/usr/bin/env bash
# Runs a command on a fresh virtual X display (Xvfb through `xvfb-run -a`), the way CI renders:
#   tools/with_xvfb.sh COMMAND [ARGS...]
# ctest runs the rendering tests through it (hector_add_test RUN_UNDER). It fails when
# xvfb-run is missing (setup.sh installs xvfb and xauth), so a rendering test never passes
# without rendering.
set -euo pipefail
if ! command -v xvfb-run > /dev/null; then
  echo "with_xvfb.sh: xvfb-run not found (setup.sh installs the xvfb package)" >&2
  exit 127
fi
exec xvfb-run -a -s "-screen 0 640x480x24" "$@"

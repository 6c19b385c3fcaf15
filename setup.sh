#!/usr/bin/env bash
# HECTOR setup: installs the Debian packages the project needs (idempotent, quick when
# everything is there), configures and builds. Usage:
#   ./setup.sh              install + build (Release) into build/
#   ./setup.sh --deps-only  install packages only
#   ./setup.sh --demo       install + build + run the main demo headless
#   ./setup.sh --test       install + build + run all tests (what CI runs)
set -euo pipefail
cd "$(dirname "$0")"

PACKAGES=(
  cmake ninja-build g++ pkg-config
  libeigen3-dev
  libmujoco-dev libqhull-dev libmujoco-samples   # qhull: see SPEC section 13
  libyaml-cpp-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libglfw3-dev
  gnuplot-nox                                   # PNG plots of runs
  xvfb xauth ffmpeg                             # headless video
  parallel slurm-wlm munge                      # sweep shards: GNU parallel, one-node Slurm test
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if ((${#missing[@]})); then
  echo "[setup] installing: ${missing[*]}"
  SUDO=""
  if [ "$(id -u)" != 0 ]; then SUDO="sudo"; fi
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "[setup] all Debian packages present"
fi

[ "${1:-}" = "--deps-only" ] && exit 0

BUILD_DIR="${HECTOR_BUILD_DIR:-build}"
WERROR=OFF
if [ "${CI:-}" = "true" ]; then WERROR=ON; fi
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release -DHECTOR_WERROR="$WERROR" >/dev/null
cmake --build "$BUILD_DIR" -j"$(nproc)"

case "${1:-}" in
  --demo)
    "$BUILD_DIR/hector" run scenarios/demo.yaml --out out/demo
    ;;
  --test)
    ctest --test-dir "$BUILD_DIR" -j"$(nproc)" --output-on-failure
    # benchmarks are built and smoke-run, never asserted (SPEC section 6)
    bench/smoke.sh "$BUILD_DIR"
    ;;
esac

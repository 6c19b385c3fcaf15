#!/usr/bin/env bash
# Tests tools/check_layout.sh on small synthetic trees: a tree that keeps every rule passes,
# and each copy with one violation fails and names it.
# Usage: check_layout_test.sh REPO_DIR
set -u
repo="$1"
checker="$repo/tools/check_layout.sh"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fails=0; passes=0

# words the checker looks for, spelled in pieces so that this file does not trip it
skip_macro="GTEST""_SKIP"
allow_macro="GTEST""_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST"
has_include="__has""_include"
shared_dir=".."/"shared"

# a minimal tree that keeps every rule
make_good_tree() {
  local t="$1"
  mkdir -p "$t"/src/hector/{common,qp,mpc,control,sim,app,viewer} "$t"/tests/{common,qp,mpc,control,sim,app,viewer}
  printf 'add_subdirectory(src/hector)\nadd_subdirectory(tests)\n' > "$t/CMakeLists.txt"
  printf '#include "hector/common/types.h"\n' > "$t/src/hector/common/types.cc"
  printf '#include "hector/common/types.h"\n' > "$t/src/hector/qp/solver.cc"
  printf '#include "hector/qp/solver.h"\n' > "$t/src/hector/mpc/force_mpc.cc"
  printf '#include "hector/mpc/force_mpc.h"\n#include "hector/robot/robot_interface.h"\n' \
    > "$t/src/hector/control/stance_leg.cc"
  printf '#include <mujoco/mujoco.h>\n#include "hector/robot/robot_interface.h"\n' \
    > "$t/src/hector/sim/plant.cc"
  printf 'hector_add_library(sim SOURCES plant.cc DEPS mujoco::mujoco)\n' \
    > "$t/src/hector/sim/CMakeLists.txt"
  printf 'int main() { return 0; }\n' > "$t/src/hector/app/main.cc"
  printf 'int main() { return 0; }\n' > "$t/src/hector/viewer/render_frame.cc"
  for m in common/types qp/solver mpc/force_mpc control/stance_leg sim/plant; do
    printf 'TEST(A, B) {}\n' > "$t/tests/${m}_test.cc"
  done
  for m in common qp mpc control sim; do
    printf 'hector_add_test(%s_test SOURCES %s_test.cc)\n' "$m" \
      "$(basename "$(ls "$t/tests/$m/"*_test.cc)" _test.cc)" > "$t/tests/$m/CMakeLists.txt"
  done
  printf '#!/bin/sh\n' > "$t/tests/app/cli_test.sh"
  printf 'add_test(NAME cli_test COMMAND ${HECTOR_SOURCE_DIR}/tests/app/cli_test.sh)\n' \
    > "$t/tests/app/CMakeLists.txt"
  printf '#!/bin/sh\n' > "$t/tests/viewer/render_frame_test.sh"
  printf 'add_test(NAME r COMMAND render_frame_test.sh)\n' > "$t/tests/viewer/CMakeLists.txt"
  # a build folder is not part of the tree, whatever it holds
  mkdir -p "$t/build/tests"
  printf 'set(X %s/data)\n' "$shared_dir" > "$t/build/CMakeLists.txt"
  printf '%s() << "x";\n' "$skip_macro" > "$t/build/tests/generated_test.cc"
}

# expect NAME EXIT_CODE PATTERN: runs the checker on $tree
expect() {
  local name="$1" code="$2" pattern="$3" out actual
  out=$("$checker" "$tree" 2>&1)
  actual=$?
  if [ "$actual" != "$code" ]; then
    echo "FAIL: $name: exit $actual, expected $code"; echo "$out"; fails=$((fails + 1)); return
  fi
  if ! grep -qE -- "$pattern" <<< "$out"; then
    echo "FAIL: $name: no '$pattern' in:"; echo "$out"; fails=$((fails + 1)); return
  fi
  passes=$((passes + 1))
}

# case NAME: a fresh copy of the good tree in $tree
case_tree() {
  tree="$tmp/$1"
  cp -r "$tmp/good" "$tree"
}

make_good_tree "$tmp/good"
tree="$tmp/good"
expect "good tree" 0 "layout ok"

# 1. test mirror
case_tree missing_test
printf 'int x;\n' > "$tree/src/hector/qp/new_solver.cc"
expect "source without test" 1 "src/hector/qp/new_solver.cc has no test at tests/qp/new_solver_test.cc"
case_tree unbuilt_test
printf 'TEST(A, C) {}\n' > "$tree/tests/qp/orphan_test.cc"
expect "test never built" 1 "tests/qp/orphan_test.cc is not named in any CMakeLists.txt"
case_tree app_without_cli_test
rm "$tree/tests/app/cli_test.sh"
expect "app without cli_test.sh" 1 "src/hector/app/main.cc: the app/ exception needs tests/app/cli_test.sh"
case_tree main_without_script
rm "$tree/tests/viewer/render_frame_test.sh"
expect "program main without its script" 1 "src/hector/viewer/render_frame.cc has no test"

# 2. include rules
case_tree qp_includes_mpc
printf '#include "hector/mpc/force_mpc.h"\n' >> "$tree/src/hector/qp/solver.cc"
expect "qp includes mpc" 1 "src/hector/qp includes hector/mpc"
case_tree mpc_includes_control
printf '#include "hector/control/stance_leg.h"\n' > "$tree/src/hector/mpc/force_mpc.h"
expect "mpc includes control" 1 "src/hector/mpc includes hector/control"
case_tree sim_includes_control
printf '#include "hector/control/stance_leg.h"\n' >> "$tree/src/hector/sim/plant.cc"
expect "sim includes control" 1 "src/hector/sim includes hector/control"
for pair in "control io" "model sim" "gait scenario" "robot app" "estimation viewer" "qp hw"; do
  set -- $pair
  case_tree "$1_includes_$2"
  mkdir -p "$tree/src/hector/$1"
  printf '  #  include <hector/%s/x.h>\n' "$2" > "$tree/src/hector/$1/y.h"
  expect "$1 includes $2" 1 "src/hector/$1 includes hector/$2"
done
case_tree common_includes_qp
printf '#include "hector/qp/solver.h"\n' >> "$tree/src/hector/common/types.cc"
expect "common includes qp" 1 "src/hector/common includes hector/qp"
case_tree control_includes_mujoco
printf '#include <mujoco/mujoco.h>\n' >> "$tree/src/hector/control/stance_leg.cc"
expect "control includes mujoco" 1 "src/hector/control depends on MuJoCo"
case_tree mpc_links_mujoco
printf 'hector_add_library(mpc DEPS mujoco::mujoco)\n' > "$tree/src/hector/mpc/CMakeLists.txt"
expect "mpc links mujoco" 1 "src/hector/mpc depends on MuJoCo"

# 3. nothing beside the checkout
case_tree cmake_reaches_shared
printf 'set(DATA "${CMAKE_CURRENT_SOURCE_DIR}/%s/data/qp")\n' "$shared_dir" >> "$tree/CMakeLists.txt"
expect "CMakeLists.txt reaches the shared folder" 1 "FAIL: CMakeLists.txt: reaches beside the checkout"
case_tree test_reaches_shared
printf 'const char* kDir = "%s/data";\n' "$shared_dir" >> "$tree/tests/qp/solver_test.cc"
expect "test reaches the shared folder" 1 "FAIL: tests/qp/solver_test.cc: reaches beside the checkout"
case_tree script_reaches_shared
mkdir -p "$tree/bench"
printf 'ls /work/%s\n' "shared" > "$tree/bench/smoke.sh"
expect "script reaches the absolute shared folder" 1 "FAIL: bench/smoke.sh: reaches beside the checkout"
case_tree cmake_helper_reaches_shared
mkdir -p "$tree/cmake"
printf 'include(../../%s/x.cmake)\n' "shared" > "$tree/cmake/Helpers.cmake"
expect "cmake helper reaches the shared folder" 1 "FAIL: cmake/Helpers.cmake: reaches beside the checkout"

# 4. no skips, disabled tests or scaffolding
case_tree test_skips
printf 'TEST(A, D) { if (true) %s() << "no data"; }\n' "$skip_macro" >> "$tree/tests/mpc/force_mpc_test.cc"
expect "test skips" 1 "FAIL: tests/mpc/force_mpc_test.cc: a test that skips or is disabled"
case_tree test_disabled
printf 'TEST(A, DISABLED''_Slow) {}\n' >> "$tree/tests/sim/plant_test.cc"
expect "disabled test" 1 "FAIL: tests/sim/plant_test.cc: a test that skips or is disabled"
case_tree uninstantiated_allowed
printf '%s(Suite);\n' "$allow_macro" >> "$tree/tests/qp/solver_test.cc"
expect "uninstantiated suite allowed" 1 "FAIL: tests/qp/solver_test.cc: a test that skips"
case_tree cmake_if_exists
printf 'if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/x.cc)\nendif()\n' >> "$tree/src/hector/sim/CMakeLists.txt"
expect "if(EXISTS) in CMake" 1 "FAIL: src/hector/sim/CMakeLists.txt: CMake scaffolding"
case_tree cmake_if_target
printf 'if(TARGET hector_mpc)\nendif()\n' >> "$tree/tests/qp/CMakeLists.txt"
expect "if(TARGET) in CMake" 1 "FAIL: tests/qp/CMakeLists.txt: CMake scaffolding"
case_tree has_include
printf '#if %s("hector/qp/other.h")\n#endif\n' "$has_include" >> "$tree/src/hector/qp/solver.cc"
expect "__has_include in a source" 1 "FAIL: src/hector/qp/solver.cc: __has_include scaffolding"

# several violations at once: each is reported, and the count says how many
case_tree many
printf 'int x;\n' > "$tree/src/hector/qp/new_solver.cc"
printf '#include "hector/mpc/force_mpc.h"\n' >> "$tree/src/hector/qp/solver.cc"
expect "two violations" 1 "layout: 2 violation"

echo "check_layout_test: $passes passed, $fails failed"
[ "$fails" = 0 ]

#!/usr/bin/env bash
# Layout rules of STYLE.md section 1 and issue #11, checked on a source tree:
#   tools/check_layout.sh [ROOT]        (ROOT: default this repository; exit 0 ok, 1 violations)
# It runs in CI as the ctest test layout_check, and .ci/run runs it before the build;
# tests/tools/check_layout_test.sh feeds it trees with one violation each.
#
# 1. Test mirror: every src/hector/<path>.cc has tests/<path>_test.cc (or tests/<path>_test.sh
#    for a program's main), and every tests/**/*_test.{cc,sh} is named in a CMakeLists.txt, so
#    it is built and run. One exception, on purpose: src/hector/app/*.cc (main.cc and one file
#    per subcommand) are tested end to end through the built binary by tests/app/cli_test.sh
#    (exit codes, messages, files written), which must exist.
# 2. Include rules between modules (#include "hector/<module>/..."):
#    qp never includes mpc; mpc never control; sim never control; model, qp, mpc, gait,
#    control, estimation and robot never include sim, hw, io, scenario, app or viewer; common
#    includes no other module; and the controller modules (model qp mpc gait control
#    estimation robot) never include MuJoCo or name mujoco:: (sources and CMakeLists.txt).
# 3. Self-contained: no CMake file, nothing under tests/, bench/, tools/ or .ci/, and no shell
#    script reaches into the folder `shared` beside the checkout (by a relative path out of
#    the repository, or this machine's absolute one): a clone of the repository alone must
#    build and run every test.
# 4. Honest tests and build: no GTEST_SKIP, no DISABLED_ test and no
#    GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST in tests/ or bench/ (a missing model or data
#    file fails; a known solver failure is asserted as its expected status), no if(EXISTS ...)
#    or if(TARGET ...) in CMake files and no __has_include in sources (explicit source lists:
#    a rename is a build error, not a test that quietly disappears).
set -u
root="${1:-$(cd "$(dirname "$0")/.." && pwd)}"
root="$(cd "$root" && pwd)"
src="$root/src/hector"
failures=0
fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
}
if [ ! -d "$src" ]; then
  echo "check_layout: no src/hector under $root"
  exit 1
fi

# the files of the tree, without build folders and the other top-level outputs of .gitignore,
# sorted into the groups the rules look at
src_cc=() test_files=() cmake_files=() sources=() tests_and_bench=() outside_scope=()
while IFS= read -r file; do
  rel="${file#"$root/"}"
  case "$rel" in
    CMakeLists.txt | */CMakeLists.txt | *.cmake) cmake_files+=("$file") ;;
  esac
  case "$rel" in
    src/hector/*.cc) src_cc+=("$file") ;;
  esac
  case "$rel" in
    tests/*_test.cc | tests/*_test.sh) test_files+=("$file") ;;
  esac
  case "$rel" in
    src/*.h | src/*.cc | tests/*.h | tests/*.cc | bench/*.h | bench/*.cc) sources+=("$file") ;;
  esac
  case "$rel" in
    tests/*.h | tests/*.cc | bench/*.h | bench/*.cc) tests_and_bench+=("$file") ;;
  esac
  case "$rel" in
    CMakeLists.txt | */CMakeLists.txt | *.cmake | tests/* | bench/* | tools/* | .ci/* | *.sh)
      outside_scope+=("$file") ;;
  esac
done < <(find "$root" \( -path "$root/.git" -o -path "$root/build*" -o -path "$root/out" \
                         -o -path "$root/runs" \) -prune -o -type f -print | LC_ALL=C sort)

# report_matches PATTERN "why" FILES...: prints the matching lines, one failure per file
report_matches() {
  local pattern="$1" why="$2" hits f
  shift 2
  [ "$#" -gt 0 ] || return 0
  hits=$(grep -nHE -- "$pattern" "$@")
  [ -n "$hits" ] || return 0
  echo "${hits//"$root/"/}"
  while IFS= read -r f; do fail "${f#"$root/"}: $why"; done < <(grep -lE -- "$pattern" "$@")
}

# --- 1. test mirror ---------------------------------------------------------------------------
for file in "${src_cc[@]}"; do
  rel="${file#"$src/"}"
  base="${rel%.cc}"
  case "$rel" in
    app/*)
      [ -f "$root/tests/app/cli_test.sh" ] ||
        fail "src/hector/$rel: the app/ exception needs tests/app/cli_test.sh"
      continue
      ;;
  esac
  if [ ! -f "$root/tests/${base}_test.cc" ] && [ ! -f "$root/tests/${base}_test.sh" ]; then
    fail "src/hector/$rel has no test at tests/${base}_test.cc (test mirror rule)"
  fi
done

# every test file is built: its path relative to the nearest CMakeLists.txt above it is named
# there, or its path from the root (tests/...) is named in some CMake file
all_cmake=""
for f in "${cmake_files[@]}"; do
  IFS= read -r -d '' text < "$f"
  all_cmake+="$text"$'\n'
done
for file in "${test_files[@]}"; do
  rel_root="${file#"$root/"}"
  dir="${file%/*}"
  while [ "$dir" != "$root" ] && [ ! -f "$dir/CMakeLists.txt" ]; do dir="${dir%/*}"; done
  rel_dir="${file#"$dir/"}"
  text=""
  [ -f "$dir/CMakeLists.txt" ] && IFS= read -r -d '' text < "$dir/CMakeLists.txt"
  if [[ ! "$text" =~ (^|[^A-Za-z0-9_./])"$rel_dir"($|[^A-Za-z0-9_]) ]] &&
     [[ "$all_cmake" != *"$rel_root"* ]]; then
    fail "$rel_root is not named in any CMakeLists.txt (a test that is never built)"
  fi
done

# --- 2. include rules -------------------------------------------------------------------------
controller=" model qp mpc gait control estimation robot "
# why_forbidden FROM TO: sets `why` to the rule that forbids module FROM to include module TO
# (empty when allowed); no subshell, it runs once per include line
why_forbidden() {
  local from="$1" to="$2"
  why=""
  [ "$from" = "$to" ] && return
  case "$from:$to" in
    qp:mpc) why="the QP solvers know no MPC"; return ;;
    mpc:control) why="the MPC knows no low-level control"; return ;;
    sim:control) why="the plant knows no controller"; return ;;
  esac
  if [ "$from" = common ]; then why="common is the base of every module"; return; fi
  if [[ "$controller" == *" $from "* ]]; then
    case "$to" in
      sim | hw | io | scenario | app | viewer)
        why="the controller reads sensors and writes commands through robot/ only" ;;
    esac
  fi
}
declare -A reported=()
include_re='^([^:]+):([0-9]+):[[:space:]]*#[[:space:]]*include[[:space:]]*[<"]hector/([a-z_]+)/'
while IFS= read -r line; do
  [[ "$line" =~ $include_re ]] || continue
  file="${BASH_REMATCH[1]}"
  to="${BASH_REMATCH[3]}"
  from="${file#"$src/"}"
  from="${from%%/*}"
  why_forbidden "$from" "$to"
  [ -n "$why" ] || continue
  echo "${line#"$root/"}"
  if [ -z "${reported[$from:$to]:-}" ]; then
    reported[$from:$to]="$why"
  fi
done < <(grep -rnHE '^[[:space:]]*#[[:space:]]*include[[:space:]]*[<"]hector/' "$src" \
           --include='*.h' --include='*.cc')
for pair in "${!reported[@]}"; do
  fail "src/hector/${pair%%:*} includes hector/${pair#*:}: ${reported[$pair]}"
done
# the controller never sees ground truth (issue #13): robot/ground_truth.h and the
# ground-truth state source are for the plant, the scenario runner and estimation's own
# ground-truth source only
while IFS= read -r line; do
  file="${line%%:*}"
  rel="${file#"$src/"}"
  case "$rel" in
    estimation/ground_truth_source.h | sim/* | scenario/* | app/* | viewer/* | hw/*) ;;
    *) fail "${line#"$root/"}: only the plant, the runner and estimation/ground_truth_source.h see ground truth" ;;
  esac
done < <(grep -rnHE '^[[:space:]]*#[[:space:]]*include[[:space:]]*"hector/(robot/ground_truth|estimation/ground_truth_source)\.h"' \
           "$src" --include='*.h' --include='*.cc')
mujoco_dirs=()
for module in $controller; do
  [ -d "$src/$module" ] && mujoco_dirs+=("$src/$module")
done
if [ "${#mujoco_dirs[@]}" -gt 0 ]; then
  declare -A mujoco_modules=()
  while IFS= read -r line; do
    echo "${line#"$root/"}"
    module="${line#"$src/"}"
    mujoco_modules[${module%%/*}]=1
  done < <(grep -rnHE '#[[:space:]]*include[[:space:]]*[<"]mujoco|mujoco::' "${mujoco_dirs[@]}")
  for module in "${!mujoco_modules[@]}"; do
    fail "src/hector/$module depends on MuJoCo (only sim/ and viewer/ may)"
  done
fi

# --- 3. nothing reaches beside the checkout ----------------------------------------------------
# the patterns are spelled in pieces so that this file does not match itself
beside='\.\./+'"shar"'ed([/"'"'"'[:space:]]|$)|/work/'"shar"'ed'
report_matches "$beside" "reaches beside the checkout: a clone of the repository alone must be enough" \
  "${outside_scope[@]}"

# --- 4. no skips, no disabled tests, no build scaffolding --------------------------------------
skip='GTEST''_SKIP|(TEST|TEST_F|TEST_P)[[:space:]]*\([^)]*DISABLED''_|GTEST''_ALLOW_UNINSTANTIATED'
report_matches "$skip" "a test that skips or is disabled (a missing input must fail)" \
  "${tests_and_bench[@]}"
report_matches 'if[[:space:]]*\([[:space:]]*(NOT[[:space:]]+)?(EXISTS|TARGET)[[:space:]]' \
  "CMake scaffolding for files or targets that may not exist" "${cmake_files[@]}"
report_matches '__has''_include' "__has""_include scaffolding for files that may not exist" \
  "${sources[@]}"

if [ "$failures" -gt 0 ]; then
  echo "layout: $failures violation(s)"
  exit 1
fi
echo "layout ok: test mirror, include rules, MuJoCo-free controller, self-contained tree," \
  "no skipped or disabled tests, no build scaffolding"

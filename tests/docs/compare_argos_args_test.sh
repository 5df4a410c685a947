#!/usr/bin/env bash
# scripts/compare-argos.sh refuses bad input before building anything: a missing path or a folder that
# is not the checkout it should be is one line naming it, exit 2; a build that fails is exit 1 naming
# its log. No ARGoS is built: the checkouts here are stand-ins.
#   compare_argos_args_test.sh BATTSWARM ROOT
set -euo pipefail
export BATTSWARM=$1
S=$2/scripts/compare-argos.sh
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
expect() {  # RC WHAT PATTERN -- ARGS...: exit RC, one line on stderr holding PATTERN
  local want=$1 what=$2 pat=$3 rc
  shift 4
  set +e
  bash "$S" "$@" >"$T/out" 2>"$T/err"
  rc=$?
  set -e
  [ "$rc" = "$want" ] || { cat "$T/err" >&2; fail "$what: exit $rc, expected $want"; }
  [ "$(wc -l <"$T/err")" = 1 ] || { cat "$T/err" >&2; fail "$what: not one line"; }
  grep -qF -- "$pat" "$T/err" || { cat "$T/err" >&2; fail "$what: no '$pat' in the message"; }
  [ ! -s "$T/out" ] || fail "$what: wrote to stdout"
  echo "ok: $what"
}
# stand-in checkouts: what the script looks for, and nothing that builds
mkdir -p "$T/argos3/src/core/simulator" "$T/examples/controllers/footbot_foraging" \
  "$T/examples/controllers/footbot_diffusion" "$T/examples/loop_functions/foraging_loop_functions" "$T/plain"
printf 'cmake_minimum_required(VERSION 3.5)\nproject(argos3_simulator NONE)\nmessage(FATAL_ERROR "stand-in")\n' \
  >"$T/argos3/src/CMakeLists.txt"
touch "$T/argos3/src/core/simulator/simulator.h"
echo 'project(argos3_examples)' >"$T/examples/CMakeLists.txt"

expect 2 "no arguments" "usage: scripts/compare-argos.sh" --
expect 2 "one argument" "usage: scripts/compare-argos.sh" -- "$T/argos3"
expect 2 "a missing ARGoS path" "ARGOS_SRC '$T/nowhere': no such folder" -- "$T/nowhere" "$T/examples"
expect 2 "a file for ARGoS" "ARGOS_SRC '$T/argos3/src/CMakeLists.txt': not a folder" -- "$T/argos3/src/CMakeLists.txt" "$T/examples"
expect 2 "a folder that is not ARGoS" "ARGOS_SRC '$T/plain': not an ARGoS3 checkout" -- "$T/plain" "$T/examples"
expect 2 "the examples given for ARGoS" "ARGOS_SRC '$T/examples': not an ARGoS3 checkout" -- "$T/examples" "$T/argos3"
expect 2 "a missing examples path" "EXAMPLES_SRC '$T/gone': no such folder" -- "$T/argos3" "$T/gone"
expect 2 "a folder that is not the examples" "EXAMPLES_SRC '$T/plain': not an argos3-examples checkout" -- "$T/argos3" "$T/plain"
expect 2 "a bad --reps" "--reps: expected an integer in [1, 99] (got 'x')" -- --reps x "$T/argos3" "$T/examples"
expect 2 "a bad --work" "--work: expected a number in (0, 100] (got '0')" -- --work 0 "$T/argos3" "$T/examples"
expect 2 "an unknown option" "unknown option '--fast'" -- --fast "$T/argos3" "$T/examples"
BATTSWARM=$T/no-binary expect 2 "no battswarm binary" "no battswarm binary at '$T/no-binary'" -- "$T/argos3" "$T/examples"
[ ! -e "$2/build/compare-argos" ] || [ -n "$(ls -A "$2/build/compare-argos")" ] || fail "bad input left an empty build folder"

# the ARGoS root or its src/ folder: both pass the check, and a failing build is exit 1 naming its log
set +e
bash "$S" --out "$T/o" "$T/argos3/src" "$T/examples" >"$T/out" 2>"$T/err"
rc=$?
set -e
[ "$rc" = 1 ] || { cat "$T/err" >&2; fail "a failing build: exit $rc, expected 1"; }
grep -qF "compare-argos: building ARGoS from '$T/argos3/src' failed (log: $T/o/argos3-build.log)" "$T/err" || { cat "$T/err" >&2; fail "a failing build: wrong message"; }
grep -q "stand-in" "$T/o/argos3-build.log" || fail "a failing build: the log does not hold cmake's error"
echo "ok: a failing build"
echo "all compare-argos input checks behave"

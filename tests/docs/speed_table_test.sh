#!/usr/bin/env bash
# The speed tables of README.md ("Speed") and docs/method.md ("What we measured", "How fast") are what
# docs/bench/ gives: --check fails when a benchmark JSON or the ARGoS reference changes, and --lint
# when a number is typed by hand into their prose.
#   speed_table_test.sh DOCGEN ROOT
set -euo pipefail
DOCGEN=$1 ROOT=$2
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
. "$(dirname "$0")/docgen_copy.sh"  # copy(): a fresh copy of what docgen reads
fail() { echo "FAIL: $*" >&2; exit 1; }
expect_fail() {  # RC MODE WHAT PATTERN...
  local want=$1 mode=$2 what=$3 rc
  shift 3
  set +e
  "$DOCGEN" "$T/r" $mode 2>"$T/err"
  rc=$?
  set -e
  [ "$rc" = "$want" ] || { cat "$T/err" >&2; fail "$what: exit $rc, expected $want"; }
  for p in "$@"; do
    grep -q -- "$p" "$T/err" || { cat "$T/err" >&2; fail "$what: no '$p' in the message"; }
  done
  echo "ok: $what"
}
B=$T/r/docs/bench/debian12-2core

# a planar rate of the committed JSON changed: both docs' speed table differ
copy
perl -0pi -e 's/("name": "BM_ForagingPlanar\/16",.*?"robot_ticks_per_s": )[0-9.e+]+/${1}999999/s' "$B/arena_bench.json"
cmp -s "$ROOT/docs/bench/debian12-2core/arena_bench.json" "$B/arena_bench.json" && fail "the JSON edit changed nothing"
expect_fail 1 --check "a changed planar rate" "README.md:.*differs from what the committed results give" \
  "docs/method.md:.*differs from what the committed results give" "generated:.*| 1,000k |"

# the 3D s-bot's before/after JSON changed: the How fast table differs
copy
perl -0pi -e 's/("name": "BM_ForagingFull\/64\/min_time:2.000",.*?"robot_ticks_per_s": )[0-9.e+]+/${1}7000/s' "$B/arena_bench_full_before.json"
expect_fail 1 --check "a changed wave-1 rate" "docs/method.md:.*differs from what the committed results give" "7.0k"

# an ARGoS reference number changed: the ratios follow it
copy
perl -0pi -e 's/"foraging": 42600/"foraging": 21300/' "$B/argos_reference.json"
cmp -s "$ROOT/docs/bench/debian12-2core/argos_reference.json" "$B/argos_reference.json" && fail "the reference edit changed nothing"
expect_fail 1 --check "a changed ARGoS reference" "README.md:.*differs" "generated:.*| 21.3k |"

# a reference row without one of its numbers is refused, naming the file
copy
perl -0pi -e 's/, "diffusion": 59900//' "$B/argos_reference.json"
expect_fail 2 --check "an incomplete ARGoS reference row" "argos_reference.json: a row needs arena"

# numbers typed by hand: in the README's speed prose and in method.md's speed part, not after it
copy
perl -0pi -e 's/(## Speed\n)/$1\nThe planar fidelity runs at 1.05M robot-ticks\/s.\n/' "$T/r/README.md"
expect_fail 1 --lint "a hand-typed number in the README's speed section" "README.md:.*a number typed by hand.*1.05M"
copy
perl -0pi -e 's/(## What we measured\n)/$1\nARGoS runs 43,000 robot-ticks\/s.\n/' "$T/r/docs/method.md"
expect_fail 1 --lint "a hand-typed number in method.md's speed part" "docs/method.md:.*a number typed by hand.*43,000"
copy
perl -0pi -e 's/(\*\*The sensitivity study\*\*)/Measured 3 times. $1/' "$T/r/docs/method.md"
"$DOCGEN" "$T/r" --lint || fail "a number in method.md past its speed part was refused"
echo "ok: method.md past its speed part is not checked"
echo "all speed-table checks behave"

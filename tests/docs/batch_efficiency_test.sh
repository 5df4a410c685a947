#!/usr/bin/env bash
# scripts/batch-efficiency.sh: bad input is one line and exit 2 before any batch runs; a real
# measurement of a small batch writes one JSON record per (round, -j) with the seconds it measured.
#   batch_efficiency_test.sh BATTSWARM ROOT
set -euo pipefail
B=$1
S=$2/scripts/batch-efficiency.sh
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
expect2() {  # WHAT PATTERN -- ARGS...
  local what=$1 pat=$2 rc
  shift 3
  set +e
  bash "$S" "$@" >"$T/out" 2>"$T/err"
  rc=$?
  set -e
  [ "$rc" = 2 ] || { cat "$T/err" >&2; fail "$what: exit $rc, expected 2"; }
  [ "$(wc -l <"$T/err")" = 1 ] || { cat "$T/err" >&2; fail "$what: not one line"; }
  grep -qF -- "$pat" "$T/err" || { cat "$T/err" >&2; fail "$what: no '$pat' in the message"; }
  echo "ok: $what"
}
expect2 "no binary" "give at least one battswarm binary" --
expect2 "not executable" "$T/nothing: not an executable" -- "$T/nothing"
expect2 "labelled, not executable" "$T/nothing: not an executable" -- "old=$T/nothing"
expect2 "rounds not a number" "--rounds: a whole number >= 1 (got x)" -- --rounds x "$B"
expect2 "rounds zero" "--rounds: a whole number >= 1 (got 0)" -- --rounds 0 "$B"
expect2 "missing batch" "$T/none.yaml: no such batch file" -- --batch "$T/none.yaml" "$B"
expect2 "unknown option" "unknown option --fast" -- --fast "$B"

# a small batch, measured for real: 2 rounds x (-j 1, -j 2)
cat >"$T/small.yaml" <<YAML
name: small
base: $2/configs/paper.yaml
run:
  stop: {time_limit_s: 3000}
sweep:
  method: [baseline, null]
  swarm.size: [16]
seeds: 2
YAML
bash "$S" --rounds 2 --batch "$T/small.yaml" --out "$T/m.json" "now=$B" >"$T/table" 2>"$T/log" ||
  { cat "$T/log" >&2; fail "a real measurement failed"; }
python3 - "$T/m.json" "$T/table" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
r = d["records"]
assert d["batch"] == "small.yaml" and d["cpus"] >= 1, d
assert len(r) == 4, r
assert sorted((x["round"], x["jobs"]) for x in r) == [(1, 1), (1, 2), (2, 1), (2, 2)], r
assert all(x["binary"] == "now" for x in r), r  # the label, not the path
assert all(x["wall_s"] > 0 and x["run_seconds_sum"] > 0 for x in r), r
assert all(0 < x["longest_run_s"] <= x["run_seconds_sum"] for x in r), r
table = open(sys.argv[2]).read()
assert "| now |" in table, table
PY
echo "ok: a real measurement, 4 records"

#!/usr/bin/env bash
# scripts/compare-batches.py: Welch's t-test and Holm on cells it can be checked by hand, a real
# batch compared with itself, and bad input (one line, exit 2).
#   compare_batches_test.sh ROOT
set -euo pipefail
ROOT=$1
S=$ROOT/scripts/compare-batches.py
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
# cell x/1: 1..5 against 2..6: t = -1 on 8 degrees of freedom, two-sided p = 0.3466 (t tables);
# Holm over the two cells doubles it; cell x/2: identical samples, p = 1; a failed run never counts
{ echo "run_id,status,method,swarm.size,seed,eta_prime"
  for s in 0 1 2 3 4; do echo "a$s,ok,x,1,$s,$((s + 1))"; echo "b$s,ok,x,2,$s,$((s * 2))"; done
  echo "c0,failed,x,1,9,1000"; } > "$T/a.csv"
{ echo "run_id,status,method,swarm.size,seed,eta_prime"
  for s in 0 1 2 3 4; do echo "a$s,ok,x,1,$s,$((s + 2))"; echo "b$s,ok,x,2,$s,$((s * 2))"; done; } > "$T/b.csv"
out=$(python3 "$S" "$T/a.csv" "$T/b.csv")
echo "$out"
grep -qF "| x | 1 | 5 | 5 | 3 | 4 | 1.3333 | 0.347 | 0.693 |" <<< "$out" || fail "cell x/1 (Welch p 0.347, Holm over 2 cells 0.693 expected)"
grep -qF "| x | 2 | 5 | 5 | 4 | 4 | 1.0000 | 1.000 | 1.000 |" <<< "$out" || fail "cell x/2 (identical samples)"
grep -qF "eta_prime: 2 cells; 0 differ at p < 0.05" <<< "$out" || fail "summary line"
# a committed batch against itself: every cell the same, ratio 1
self=$(python3 "$S" "$ROOT/docs/results/paper_fig1_runs.csv" "$ROOT/docs/results/paper_fig1_runs.csv" | tail -1)
[ "$self" = "eta_prime: 32 cells; 0 differ at p < 0.05 (by chance alone about 1.6), 0 after Holm; B / A from 1.0000 to 1.0000" ] \
  || fail "self-comparison: $self"
# bad input: a missing file, a missing column; one line each, exit 2
set +e
msg=$(python3 "$S" "$T/nope.csv" "$T/b.csv" 2>&1); rc=$?
[ $rc -eq 2 ] && [ "$msg" = "compare-batches: $T/nope.csv: no such file" ] || fail "missing file: rc $rc, $msg"
msg=$(python3 "$S" "$T/a.csv" "$T/b.csv" --metric eta 2>&1); rc=$?
[ $rc -eq 2 ] && [ "$msg" = "compare-batches: $T/a.csv: no column 'eta'" ] || fail "missing column: rc $rc, $msg"
echo "compare-batches: ok"

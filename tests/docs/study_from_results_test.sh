#!/usr/bin/env bash
# The sensitivity study is auditable: its committed reports (study.md, every factor's report.md and
# figure table) are exactly what its committed raw runs (docs/results/sensitivity/*/batch.tar.xz)
# give, and a changed run gives a different report.
#   study_from_results_test.sh BATTSWARM ROOT
set -euo pipefail
BIN=$1 ROOT=$2
S=$ROOT/docs/results/sensitivity
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
BATTSWARM=$BIN "$ROOT/scripts/study-from-results.sh" "$T/s"
fail=0
same() {  # MADE COMMITTED
  if ! cmp -s "$1" "$2"; then
    echo "FAIL: ${2#"$ROOT"/} differs from what its batch.tar.xz gives (scripts/publish-results.sh --docs makes it again):" >&2
    diff "$2" "$1" | head -6 >&2 || true
    fail=1
  fi
}
same "$T/s/study.md" "$S/study.md"
n=0
for d in "$T"/s/*/; do
  f=$(basename "$d")
  same "$d/report.md" "$S/$f/report.md"
  same "$d/figures/sensitivity.csv" "$S/$f/figures/sensitivity.csv"
  n=$((n + 1))
done
[ "$n" -ge 2 ] || { echo "FAIL: only $n factors unpacked" >&2; exit 1; }
[ "$fail" -eq 0 ] || exit 1
echo "ok: study.md and $n factor reports are what their committed runs give"

# the check can fail: one run's eta_prime doubled in one factor gives another report
f=$(basename "$(ls -d "$T"/s/*/ | head -1)")
rm -rf "$T/e" && BATTSWARM=$BIN "$ROOT/scripts/study-from-results.sh" "$T/e" --only "$f"
awk -F, 'BEGIN { OFS = "," } NR == 1 { for (i = 1; i <= NF; i++) if ($i == "eta_prime") c = i }
         NR > 1 && !done && $2 == "ok" && $c != "" { $c = $c * 2; done = 1 } { print }' \
  "$T/e/$f/runs.csv" > "$T/e/runs.csv" && mv "$T/e/runs.csv" "$T/e/$f/runs.csv"
"$BIN" report "$T/e/$f" > /dev/null
if cmp -s "$T/e/$f/report.md" "$S/$f/report.md"; then
  echo "FAIL: a doubled eta_prime in $f/runs.csv left its report unchanged" >&2
  exit 1
fi
echo "ok: a changed run changes its factor's report"

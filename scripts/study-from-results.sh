#!/usr/bin/env bash
# The sensitivity study's reports made again from what the repository holds. Each factor's batch
# folder is committed as docs/results/sensitivity/FACTOR/batch.tar.xz (its runs.csv, manifest.csv,
# batch.yaml, version.yaml, resolved.sha256, the resolved config of every run in configs/, each
# run's provenance.json, and the batch's provenance.json and jobs.log; not the per-run outputs).
#   scripts/study-from-results.sh OUT [--only FACTOR]
# unpacks every factor into OUT/FACTOR and makes, as `scripts/sensitivity.sh report OUT` does, each
# factor's sensitivity figure and report.md and the study report OUT/study.md, headed as the
# repository names it. With --only, unpacks and reports that one factor (no study report).
# `scripts/publish-results.sh --docs` copies the results into docs/results/sensitivity/;
# tests/docs/study_from_results_test.sh checks that the committed reports are exactly these.
# BATTSWARM names the binary (default build/app/battswarm). Exit 2 on bad input.
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BIN=${BATTSWARM:-$ROOT/build/app/battswarm}
S=$ROOT/docs/results/sensitivity
[ $# -ge 1 ] || { echo "usage: scripts/study-from-results.sh OUT [--only FACTOR]" >&2; exit 2; }
out=$1
only=
if [ $# -ge 2 ]; then
  [ "$2" = --only ] && [ $# -eq 3 ] || { echo "usage: scripts/study-from-results.sh OUT [--only FACTOR]" >&2; exit 2; }
  only=$3
fi
[ -x "$BIN" ] || { echo "study-from-results: no battswarm binary at $BIN (build first, or set BATTSWARM)" >&2; exit 2; }
BIN=$(realpath "$BIN")
shopt -s nullglob
archives=("$S"/*/batch.tar.xz)
[ ${#archives[@]} -gt 0 ] || { echo "study-from-results: no docs/results/sensitivity/*/batch.tar.xz" >&2; exit 2; }
if [ -e "$out" ] && [ -n "$(ls -A "$out")" ]; then
  echo "study-from-results: '$out' exists and is not empty" >&2
  exit 2
fi
mkdir -p "$out"
factors=()
for a in "${archives[@]}"; do
  f=$(basename "$(dirname "$a")")
  [ -z "$only" ] || [ "$f" = "$only" ] || continue
  mkdir -p "$out/$f"
  tar -xJf "$a" -C "$out/$f"
  factors+=("$f")
done
[ ${#factors[@]} -gt 0 ] || { echo "study-from-results: no factor '$only' in docs/results/sensitivity" >&2; exit 2; }
# relative names, so that no report names the folder it was made in
cd "$out"
for f in "${factors[@]}"; do "$BIN" plot "$f" --figure sensitivity > /dev/null; done
if [ -n "$only" ]; then
  "$BIN" report "$only" > /dev/null
  exit 0
fi
# every factor's report.md and the study report (as scripts/sensitivity.sh report makes them)
"$BIN" report "${factors[@]}" > /dev/null
sed -i "1s|^# battswarm study: .*|# battswarm study: docs/results/sensitivity\n\nMade by \`scripts/sensitivity.sh run\` and \`scripts/sensitivity.sh report\`. Its raw runs are committed beside this file, one \`FACTOR/batch.tar.xz\` per factor (runs.csv, manifest, configs, provenance), and \`scripts/study-from-results.sh\` makes this report again from them.|" \
  study.md

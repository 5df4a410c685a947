#!/usr/bin/env bash
# Copies the committed results out of the batch folders that made them (README "Results",
# docs/reproduction.md): for each paper batch its runs.csv, its per-point table (the figure's CSV),
# its report and its figure (PNG and SVG, in media/); for the sensitivity study, each factor's
# report and sensitivity figure and the study report, in the same layout as the study folder so
# that their links hold. Folders that are absent are skipped with a note.
#   scripts/publish-results.sh [OUT [STUDY]]   OUT: where main.sh paper / paper-full wrote (default
#                                              out/main); STUDY: the study's folder (default
#                                              out/sensitivity, as scripts/sensitivity.sh writes it)
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
OUT=${1:-out/main}
S=${2:-out/sensitivity}
R=$ROOT/docs/results
M=$ROOT/media
mkdir -p "$R" "$M"
publish_batch() {  # BATCH FIGURE
  local b=$1 fig=$2 d=$OUT/$1
  if [ ! -f "$d/runs.csv" ] || [ ! -f "$d/report.md" ] || [ ! -f "$d/figures/$fig.csv" ]; then
    echo "publish: no finished batch with report and figures in $d; skipped" >&2
    return 0
  fi
  cp "$d/runs.csv" "$R/${b}_runs.csv"
  cp "$d/figures/$fig.csv" "$R/$b.csv"
  cp "$d/report.md" "$R/${b}_report.md"
  cp "$d/figures/$fig.png" "$M/$b.png"
  cp "$d/figures/$fig.svg" "$M/$b.svg"
  echo "publish: $b -> docs/results/${b}{,_runs,_report}.*, media/$b.{png,svg}"
}
publish_batch paper_fig1 fig1
publish_batch paper_fig2 fig2
publish_batch paper_fig1_full fig1
publish_batch paper_fig2_full fig2
publish_batch fidelity_fig1 fig1_fidelity
if [ -f "$S/study.md" ]; then
  mkdir -p "$R/sensitivity"
  cp "$S/study.md" "$R/sensitivity/study.md"
  for d in "$S"/*/; do
    f=$(basename "$d")
    [ -f "$d/report.md" ] || continue
    mkdir -p "$R/sensitivity/$f/figures"
    cp "$d/report.md" "$R/sensitivity/$f/report.md"
    for ext in png csv; do
      [ -f "$d/figures/sensitivity.$ext" ] && cp "$d/figures/sensitivity.$ext" "$R/sensitivity/$f/figures/"
    done
  done
  echo "publish: $S -> docs/results/sensitivity/"
else
  echo "publish: no study report in $S; skipped" >&2
fi

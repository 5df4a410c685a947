#!/usr/bin/env bash
# Copies the committed results out of the batch folders that made them (README "Results",
# docs/reproduction.md): for each paper batch its runs.csv, its per-point table (the figure's CSV),
# its report and its figure (PNG and SVG, in media/); for the sensitivity study, each factor's
# batch folder packed as docs/results/sensitivity/FACTOR/batch.tar.xz (runs.csv, manifest, configs,
# provenance; scripts/study-from-results.sh). Folders that are absent are skipped with a note.
# Then it regenerates the batch reports and the results docs from what docs/results/ now holds
# (below, "--docs").
#   scripts/publish-results.sh [OUT [STUDY]]   OUT: where main.sh paper / paper-full wrote (default
#                                              out/main); STUDY: the study's folder (default
#                                              out/sensitivity, as scripts/sensitivity.sh writes it)
#   scripts/publish-results.sh --docs          only regenerate, from the committed docs/results/:
#     each docs/results/NAME_report.md by `battswarm report` on a folder rebuilt from NAME_runs.csv
#     and configs/NAME.yaml; the study's reports, figures and study.md from its archives; then
#     the generated regions of README.md, docs/reproduction.md and docs/analysis.md (tools/docgen;
#     `ctest -R DocNumbers` checks them)
# BATTSWARM and DOCGEN name the binaries (default build/app/battswarm, build/tools/docgen).
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
R=$ROOT/docs/results
M=$ROOT/media
B=${BATTSWARM:-$ROOT/build/app/battswarm}
G=${DOCGEN:-$ROOT/build/tools/docgen}
regenerate() {
  local t name
  for x in "$B" "$G"; do
    [ -x "$x" ] || { echo "publish: no $x; build first (scripts/build.sh)" >&2; exit 1; }
  done
  t=$(mktemp -d)
  trap 'rm -rf "$t"' RETURN
  # the reports: the same `battswarm report` a batch folder gets, on the committed runs
  "$G" "$ROOT" --rebuild-batches "$t" > "$t/names"
  while read -r name; do
    (cd "$t" && "$B" report "$name" > /dev/null)
    cp "$t/$name/report.md" "$R/${name}_report.md"
    echo "publish: docs/results/${name}_report.md regenerated from docs/results/${name}_runs.csv"
  done < "$t/names"
  # the study: every factor's report and figure, and study.md, from the committed archives
  if compgen -G "$R/sensitivity/*/batch.tar.xz" > /dev/null; then
    BATTSWARM=$B "$ROOT/scripts/study-from-results.sh" "$t/sensitivity"
    cp "$t/sensitivity/study.md" "$R/sensitivity/study.md"
    for d in "$t"/sensitivity/*/; do
      f=$(basename "$d")
      mkdir -p "$R/sensitivity/$f/figures"
      cp "$d/report.md" "$R/sensitivity/$f/report.md"
      cp "$d/figures/sensitivity.png" "$d/figures/sensitivity.csv" "$R/sensitivity/$f/figures/"
    done
    echo "publish: docs/results/sensitivity/ regenerated from its batch.tar.xz archives"
  fi
  "$G" "$ROOT"
}
if [ "${1:-}" = "--docs" ]; then
  regenerate
  exit 0
fi
OUT=${1:-out/main}
S=${2:-out/sensitivity}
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
publish_batch fidelity_fresh fig1_fidelity
# the study: each factor's batch folder, without its per-run outputs, as FACTOR/batch.tar.xz; the
# reports and figures are then made again from those archives (below), never copied
pack_factor() {  # FOLDER ARCHIVE
  local d=$1 tmp
  tmp=$2.tmp-$$
  (cd "$d" && find runs -mindepth 2 -maxdepth 2 -name provenance.json | LC_ALL=C sort > "$tmp.list")
  tar -C "$d" --sort=name --mtime=@0 --owner=0 --group=0 --numeric-owner -cf - \
    version.yaml batch.yaml manifest.csv resolved.sha256 runs.csv provenance.json jobs.log configs \
    -T "$tmp.list" | xz -9 > "$tmp"
  rm -f "$tmp.list"
  mv "$tmp" "$2"
}
if [ -f "$S/study.md" ]; then
  for d in "$S"/*/; do
    f=$(basename "$d")
    [ -f "$d/runs.csv" ] || continue
    mkdir -p "$R/sensitivity/$f"
    pack_factor "$d" "$R/sensitivity/$f/batch.tar.xz"
  done
  echo "publish: $S -> docs/results/sensitivity/*/batch.tar.xz"
else
  echo "publish: no study report in $S; skipped" >&2
fi
regenerate

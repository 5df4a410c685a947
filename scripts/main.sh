#!/usr/bin/env bash
# The main job: install packages, build, then run the default experiment into out/main:
#   the quick batch (every method, two swarm sizes, three seeds) -> figures + report,
#   and the demo run (16 s-bots, Null-informed) -> video, still frame and run figures.
# `scripts/main.sh paper` runs the paper's Fig. 1 and Fig. 2 batches instead of the quick one.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
BIN=./build/app/battswarm
OUT=${OUT:-out/main}
mkdir -p "$OUT"
if [ "${1:-quick}" = "paper" ]; then
  for fig in paper_fig1 paper_fig2; do
    $BIN batch "configs/$fig.yaml" -o "$OUT/$fig"
    $BIN plot "$OUT/$fig"
    $BIN report "$OUT/$fig"
  done
else
  $BIN batch configs/quick.yaml -o "$OUT/quick"
  $BIN plot "$OUT/quick"
  $BIN report "$OUT/quick"
fi
$BIN run configs/demo.yaml -o "$OUT/demo" --force   # replaces the demo of an earlier main.sh
$BIN plot "$OUT/demo"
echo "main: figures, report and video in $OUT"

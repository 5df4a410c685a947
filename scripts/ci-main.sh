#!/usr/bin/env bash
# CI: runs the README's main command (scripts/main.sh) and checks that everything it promises
# exists and is not empty: the quick batch's figures, report and video, its baseline-against-Null
# comparison video, and the demo run's video, still frame and figures. Nothing else would notice
# if that command broke.
set -euo pipefail
cd "$(dirname "$0")/.."
export OUT=${OUT:-out/main}
bash scripts/main.sh
missing=0
need() {  # need FILE...: each exists and is not empty
  for f in "$@"; do
    if [ ! -s "$f" ]; then echo "ci-main: missing or empty: $f" >&2; missing=1; fi
  done
}
video() {  # video FILE: an H.264 stream with frames
  need "$1"
  [ -s "$1" ] || return 0
  local frames
  frames=$(ffprobe -v error -select_streams v:0 -count_packets -show_entries stream=codec_name,nb_read_packets \
           -of csv=p=0 "$1" || true)
  case "$frames" in
    h264,[1-9]*|mpeg4,[1-9]*) ;;
    *) echo "ci-main: $1: not a playable video (ffprobe: '$frames')" >&2; missing=1 ;;
  esac
}
Q=$OUT/quick
need "$Q/runs.csv" "$Q/report.md"
for fig in fig1 fig2 eta collected; do need "$Q/figures/$fig".{png,svg,pdf,csv}; done
if grep -q ',failed,\|,missing,' "$Q/runs.csv"; then echo "ci-main: $Q/runs.csv has failed or missing runs" >&2; missing=1; fi
video "$Q/runs/method=null,swarm.size=16,seed=0/video.mp4"
# baseline against Null from the quick batch, side by side with the chart strip
video "$OUT/compare/baseline_vs_null.mp4"
D=$OUT/demo
video "$D/video.mp4"
need "$D/frame_000060.00.png" "$D/trajectory.bin" "$D/summary.csv"
for fig in resources energy thresholds states; do need "$D/figures/$fig".{png,svg,pdf}; done
[ "$missing" -eq 0 ] || exit 1
echo "ci-main: the main command's figures, report and videos are all there ($OUT)"

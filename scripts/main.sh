#!/usr/bin/env bash
# The main job: install packages, build, then run the default experiment into out/main:
#   the quick batch (every method, two swarm sizes, three seeds) -> figures + report,
#   a comparison video of baseline against Null from it (out/main/compare),
#   and the demo run (16 s-bots, Null-informed) -> video, still frame and run figures.
# `scripts/main.sh paper` runs the paper's Fig. 1 and Fig. 2 batches instead of the quick one,
# `scripts/main.sh paper-full` the same on the full 3D s-bot fidelity and the fidelity comparison.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
BIN=./build/app/battswarm
OUT=${OUT:-out/main}
mkdir -p "$OUT"
# A batch resumes only into a folder of the same build (docs/config.md). After a code change, the
# previous build's batch folder is moved aside, not deleted, and this build runs the batch anew.
build_line=$($BIN --version | sed -n 's/^git commit //p')
set_aside_other_build() {
  local dir=$1 commit dirty
  [ -f "$dir/version.yaml" ] || return 0
  commit=$(sed -n 's/^git_commit: //p' "$dir/version.yaml")
  dirty=$(sed -n 's/^git_dirty: //p' "$dir/version.yaml")
  # the same build only when both are the same clean commit: uncommitted changes cannot be compared
  if [ "$commit" != "${build_line%% *}" ] || [ "$dirty" = true ] || [[ $build_line == *uncommitted* ]]; then
    local aside="$dir.build-${commit:0:7}-$(date -u +%Y%m%dT%H%M%S)"
    mv "$dir" "$aside"
    echo "main: $dir was made by another build (${commit:0:7}); kept as $aside"
  fi
}
batch_plot_report() {  # BATCH [batch flags...]: one batch, then its figures and report
  local name=$1
  shift
  set_aside_other_build "$OUT/$name"
  $BIN batch "configs/$name.yaml" -o "$OUT/$name" "$@"
  $BIN plot "$OUT/$name"
  $BIN report "$OUT/$name"
}
case "${1:-quick}" in
  paper)  # the paper's Fig. 1 and Fig. 2 (planar): 1280 runs, about 2 minutes on 2 cores
    batch_plot_report paper_fig1
    batch_plot_report paper_fig2 ;;
  paper-full)  # the same on the full 3D s-bot, then Fig. 1 under both fidelities (its full runs
    # are copies of paper_fig1_full's seeds 0-9: --reuse)
    batch_plot_report paper_fig1_full
    batch_plot_report paper_fig2_full
    batch_plot_report fidelity_fig1 --reuse "$OUT/paper_fig1_full" ;;  # plot draws fig1_fidelity too
  quick)
    batch_plot_report quick ;;
  *)
    echo "usage: scripts/main.sh [quick|paper|paper-full]" >&2
    exit 2 ;;
esac
if [ "${1:-quick}" = quick ]; then
  # baseline against Null (16 robots, seed 0) side by side with the chart strip: the batch records
  # no trajectories, so both runs go again from their resolved config.yaml (the same run, bit for
  # bit) with one, then are replayed on one clock
  mkdir -p "$OUT/compare"
  for m in baseline null; do
    # copied first: `run` reads an argument with '=' in it (the run folder's name) as an override
    cp "$OUT/quick/runs/method=$m,swarm.size=16,seed=0/config.yaml" "$OUT/compare/$m.yaml"
    $BIN run "$OUT/compare/$m.yaml" -o "$OUT/compare/$m" --force --quiet output.trajectory=true render.video=false
  done
  $BIN render "$OUT/compare/baseline" "$OUT/compare/null" -o "$OUT/compare/baseline_vs_null.mp4" --force \
    camera=top width=1920 height=1080 speed=60 frames_at_s=[1500]
fi
$BIN run configs/demo.yaml -o "$OUT/demo" --force   # replaces the demo of an earlier main.sh
$BIN plot "$OUT/demo"
echo "main: figures, report and video in $OUT"

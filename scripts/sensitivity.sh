#!/usr/bin/env bash
# The sensitivity study (issue 10): one batch per factor in configs/sensitivity/, one folder per
# factor under DIR (default out/sensitivity).
#   scripts/sensitivity.sh run [-j N] [--shard K/N] [-o DIR] [--configs CDIR]
#       runs every factor's batch into DIR/<factor> (DIR/<factor>/shard-K with --shard). Each batch
#       gets `--reuse` with every other factor folder already under DIR, so a run whose resolved
#       config another factor already finished (the paper's default level, repeated in every factor)
#       is copied, not simulated again. Resumable: the same command again skips finished runs and
#       reruns failed ones. Shards with N dividing 320 (2, 4, 8, ...) keep each default run in the
#       same shard K for every factor, so reuse works within a shard too.
#   scripts/sensitivity.sh merge [DIR] [--configs CDIR]
#       merges each factor's shard folders (DIR/<factor>/shard-*) into DIR/<factor>.
#   scripts/sensitivity.sh report [DIR] [--configs CDIR]
#       merges as above, then per factor draws the sensitivity figure
#       (battswarm plot DIR/<factor> --figure sensitivity), and last `battswarm report DIR/<factor>...`,
#       which writes every factor's report.md and the study report DIR/study.md over them.
# BATTSWARM names the binary (default build/app/battswarm). Exit 2 on bad input, 1 if any run failed.
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BIN=${BATTSWARM:-$ROOT/build/app/battswarm}

usage() {
  echo "usage: scripts/sensitivity.sh run [-j N] [--shard K/N] [-o DIR] [--configs CDIR]" >&2
  echo "       scripts/sensitivity.sh merge|report [DIR] [--configs CDIR]" >&2
  exit 2
}

verb=${1:-}
[ $# -gt 0 ] && shift
out=out/sensitivity
configs=$ROOT/configs/sensitivity
jobs=()
shard=
while [ $# -gt 0 ]; do
  case "$1" in
    -j) [ $# -ge 2 ] || usage; jobs=(-j "$2"); shift 2 ;;
    -j*) jobs=(-j "${1#-j}"); shift ;;
    --shard) [ $# -ge 2 ] || usage; shard=$2; shift 2 ;;
    -o) [ $# -ge 2 ] || usage; out=$2; shift 2 ;;
    --configs) [ $# -ge 2 ] || usage; configs=$2; shift 2 ;;
    -*) echo "sensitivity.sh: unknown option '$1'" >&2; usage ;;
    *) [ "$verb" != run ] || { echo "sensitivity.sh: unexpected argument '$1'" >&2; usage; }; out=$1; shift ;;
  esac
done
[ -x "$BIN" ] || { echo "sensitivity.sh: no battswarm binary at $BIN (build first, or set BATTSWARM)" >&2; exit 2; }
shopt -s nullglob
factors=("$configs"/*.yaml)
[ ${#factors[@]} -gt 0 ] || { echo "sensitivity.sh: no batch configs in $configs" >&2; exit 2; }

# the factor folders under $out that hold finished runs, other than $1
finished_folders() {
  local d
  for d in "$out"/*/ "$out"/*/shard-*/; do
    d=${d%/}
    [ -d "$d/runs" ] && [ "$d" != "$1" ] && echo "$d"
  done
  return 0
}

run_study() {
  mkdir -p "$out"
  local failed=0 i=0 cfg name dest rc
  for cfg in "${factors[@]}"; do
    i=$((i + 1))
    name=$(basename "$cfg" .yaml)
    dest=$out/$name
    local args=("${jobs[@]}")
    if [ -n "$shard" ]; then
      dest=$out/$name/shard-${shard%%/*}
      args+=(--shard "$shard")
    fi
    local reuse=()
    mapfile -t reuse < <(finished_folders "$dest")
    [ ${#reuse[@]} -gt 0 ] && args+=(--reuse "${reuse[@]}")
    echo "sensitivity: factor $i/${#factors[@]} $name -> $dest" >&2
    rc=0
    "$BIN" batch "$cfg" -o "$dest" "${args[@]}" || rc=$?
    if [ $rc -eq 2 ]; then exit 2; fi
    if [ $rc -ne 0 ]; then failed=1; fi
  done
  if [ $failed -ne 0 ]; then
    echo "sensitivity: some runs failed (see $out/*/runs/*.failed); run the same command again to retry them" >&2
    exit 1
  fi
  echo "sensitivity: all ${#factors[@]} factors done in $out; next: scripts/sensitivity.sh report $out" >&2
}

merge_study() {
  local cfg dest
  for cfg in "${factors[@]}"; do
    dest=$out/$(basename "$cfg" .yaml)
    local shards=("$dest"/shard-*)
    if [ ${#shards[@]} -gt 0 ]; then "$BIN" merge "${shards[@]}"; fi
    [ -f "$dest/runs.csv" ] || { echo "sensitivity.sh: $dest/runs.csv missing: run the study first" >&2; exit 2; }
  done
}

report_study() {
  merge_study
  local cfg dest folders=()
  for cfg in "${factors[@]}"; do
    dest=$out/$(basename "$cfg" .yaml)
    "$BIN" plot "$dest" --figure sensitivity
    folders+=("$dest")
  done
  # each folder's report.md, then the study report over them
  "$BIN" report "${folders[@]}"
}

case "$verb" in
  run) run_study ;;
  merge) [ -z "$shard" ] && [ ${#jobs[@]} -eq 0 ] || usage; merge_study ;;
  report) [ -z "$shard" ] && [ ${#jobs[@]} -eq 0 ] || usage; report_study ;;
  *) usage ;;
esac

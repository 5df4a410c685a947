#!/usr/bin/env bash
# How the full 3D s-bot differs from the planar disc (docs/method.md, "The 3D s-bot"): Null-informed
# robots for 1500 s in the paper's arena, 20 seeds at 8 robots and 10 at 32, on the planar disc, on
# the 3D s-bot, and on the 3D s-bot with frictionless hulls; then, per variant and size, the means
# of r, eta', the share of successful rounds, encounters per round, dE per round, rounds and round
# length (from each run's summary.csv and rounds.csv).
#   scripts/fidelity-probe.sh [-o DIR]                 # DIR default out/fidelity_probe; prints the table
#   scripts/fidelity-probe.sh --only full --name wave1 # one variant under another name, e.g. with
#                                                      #   BATTSWARM set to an older build's binary
# BATTSWARM names the binary (default build/app/battswarm). Finished runs are kept and not rerun.
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BIN=${BATTSWARM:-$ROOT/build/app/battswarm}
out=out/fidelity_probe
only=
name=
while [ $# -gt 0 ]; do
  case "$1" in
    -o) out=$2; shift 2 ;;
    --only) only=$2; shift 2 ;;
    --name) name=$2; shift 2 ;;
    *) echo "usage: scripts/fidelity-probe.sh [-o DIR] [--only VARIANT] [--name NAME]" >&2; exit 2 ;;
  esac
done
variants=("planar|swarm.fidelity=planar" "full|swarm.fidelity=full" "full_hull_friction_0|swarm.fidelity=full physics.hull_friction=0")
mkdir -p "$out"
for v in "${variants[@]}"; do
  var=${v%%|*}
  overrides=${v#*|}
  [ -z "$only" ] || [ "$only" = "$var" ] || continue
  label=${name:-$var}
  for size_seeds in 8:20 32:10; do
    n=${size_seeds%%:*}
    for ((s = 0; s < ${size_seeds##*:}; ++s)); do
      d=$out/$label/n$n-seed$s
      [ -f "$d/summary.csv" ] && continue
      # shellcheck disable=SC2086
      "$BIN" run "$ROOT/configs/paper.yaml" method=null swarm.size=$n stop.time_limit_s=1500 seed=$s $overrides \
        output.trajectory=false -o "$d" --quiet
    done
  done
done
# the table: one line per (variant, size), means over seeds
printf '| variant | robots | runs | r | eta'"'"' | successful rounds | encounters / round | dE / round | rounds | round length, s |\n'
printf '| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n'
for vdir in "$out"/*/; do
  label=$(basename "$vdir")
  for n in 8 32; do
    files=("$vdir"n$n-seed*/summary.csv)
    [ -f "${files[0]}" ] || continue
    awk -F, -v label="$label" -v n="$n" '
      FNR == 1 { file_is_summary = (FILENAME ~ /summary.csv$/); for (i = 1; i <= NF; ++i) col[$i] = i; next }
      file_is_summary { runs++; r += $col["resources_collected"]; eta += $col["eta_prime"]; next }
      { rounds++; ok += ($col["f"] == 1); enc += $col["v"]; de += $col["dE"]; len += $col["t_return_s"] - $col["t_leave_s"] }
      END { printf "| %s | %d | %d | %.1f | %.3f | %.3f | %.2f | %.3f | %.1f | %.1f |\n", label, n, runs, r / runs, eta / runs,
            ok / rounds, enc / rounds, de / rounds, rounds / runs, len / rounds }' \
      "$vdir"n$n-seed*/summary.csv "$vdir"n$n-seed*/rounds.csv
  done
done

#!/usr/bin/env bash
# How well a batch uses its workers: runs a batch (default configs/quick.yaml) at -j 1 and -j 2
# with each battswarm binary given, the binaries interleaved round by round, and writes one JSON
# record per batch (wall seconds, the sum of its runs' own seconds from jobs.log, its longest run).
#   scripts/batch-efficiency.sh [--rounds N] [--batch FILE] [--no-videos] [--out FILE.json] [LABEL=]BATTSWARM...
# (--no-videos: the batch without its `videos:` list, so that every run is one thread: a video
# run renders on both cores by itself at -j 1, which no second worker can match.)
# (LABEL names the binary in the JSON and the table, e.g. before=/tmp/old/battswarm.)
# Two figures come out, per binary (medians over the rounds):
#   worker throughput = runs' seconds at -j 1 / runs' seconds at -j 2 (1.0: a worker in a batch
#                       runs as fast as a lone one);
#   wall efficiency   = wall at -j 1 / (2 x wall at -j 2) (also bounded by the longest run).
# Measure on a quiet machine: other work on the cores is counted against the batch.
set -euo pipefail
rounds=3 batch= out= no_videos=0
bins=()
while [ $# -gt 0 ]; do
  case "$1" in
    --rounds) rounds=$2; shift 2 ;;
    --batch) batch=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --no-videos) no_videos=1; shift ;;
    -h|--help) sed -n '2,14p' "$0"; exit 0 ;;
    -*) echo "batch-efficiency.sh: unknown option $1" >&2; exit 2 ;;
    *) bins+=("$1"); shift ;;
  esac
done
root=$(cd "$(dirname "$0")/.." && pwd)
batch=${batch:-$root/configs/quick.yaml}
[ ${#bins[@]} -gt 0 ] || { echo "batch-efficiency.sh: give at least one battswarm binary" >&2; exit 2; }
[ -f "$batch" ] || { echo "batch-efficiency.sh: $batch: no such batch file" >&2; exit 2; }
for b in "${bins[@]}"; do [ -x "${b#*=}" ] || { echo "batch-efficiency.sh: ${b#*=}: not an executable" >&2; exit 2; }; done
case "$rounds" in ''|*[!0-9]*|0) echo "batch-efficiency.sh: --rounds: a whole number >= 1 (got $rounds)" >&2; exit 2 ;; esac
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
if [ "$no_videos" = 1 ]; then
  # a copy without `videos:`, its `base:` made absolute (it is read beside the batch file)
  python3 - "$batch" "$work/$(basename "$batch")" <<'PY'
import os, sys, yaml
src, dst = sys.argv[1], sys.argv[2]
d = yaml.safe_load(open(src))
d.pop("videos", None)
if isinstance(d.get("base"), str) and not os.path.isabs(d["base"]):
    d["base"] = os.path.join(os.path.dirname(os.path.abspath(src)), d["base"])
yaml.safe_dump(d, open(dst, "w"), sort_keys=False)
PY
  batch=$work/$(basename "$batch")
fi
records=()
for ((r = 1; r <= rounds; r++)); do
  for j in 1 2; do
    for spec in "${bins[@]}"; do
      b=${spec#*=} label=$spec
      [ "$b" != "$spec" ] && label=${spec%%=*}
      dir="$work/batch"
      rm -rf "$dir"
      t0=$(date +%s.%N)
      if ! "$b" batch "$batch" -j "$j" -o "$dir" > "$work/log" 2>&1; then
        echo "batch-efficiency.sh: $b batch $batch -j $j failed:" >&2
        tail -3 "$work/log" >&2
        exit 1
      fi
      t1=$(date +%s.%N)
      # "... ok <run> 1.2s" lines: each run's own seconds
      read -r runs longest < <(awk '$2 == "ok" { s = $NF; sub(/s$/, "", s); t += s; if (s > m) m = s } END { printf "%.1f %.1f\n", t, m }' "$dir/jobs.log")
      wall=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.2f", b - a }')
      echo "round $r  -j $j  $b: wall $wall s, runs $runs s, longest run $longest s" >&2
      records+=("{\"binary\": \"$label\", \"round\": $r, \"jobs\": $j, \"wall_s\": $wall, \"run_seconds_sum\": $runs, \"longest_run_s\": $longest}")
    done
  done
done
json="{\n  \"batch\": \"$(basename "$batch")\",\n  \"videos_removed\": $([ "$no_videos" = 1 ] && echo true || echo false),\n  \"date\": \"$(date -u +%Y-%m-%dT%H:%M:%SZ)\",\n  \"cpus\": $(nproc),\n  \"cpu\": \"$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -1)\",\n  \"records\": [\n    $(IFS=,; echo "${records[*]}" | sed 's/},{/},\n    {/g')\n  ]\n}"
if [ -n "$out" ]; then printf '%b\n' "$json" > "$out"; fi
# medians per binary
printf '%b\n' "$json" | python3 -c '
import json, statistics as st, sys
d = json.load(sys.stdin)
print("| binary | wall -j1 s | wall -j2 s | worker throughput | wall efficiency |")
print("| --- | --- | --- | --- | --- |")
W, R = "wall_s", "run_seconds_sum"
for b in dict.fromkeys(r["binary"] for r in d["records"]):
    g = lambda j, k: st.median(r[k] for r in d["records"] if r["binary"] == b and r["jobs"] == j)
    ratio = lambda a, c: f"{a / c:.2f}" if c > 0 else "n/a (runs under 0.1 s)"
    print(f"| {b} | {g(1, W):.2f} | {g(2, W):.2f} | {ratio(g(1, R), g(2, R))} | {ratio(g(1, W), 2 * g(2, W))} |")
'

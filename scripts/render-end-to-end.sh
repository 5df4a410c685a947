#!/usr/bin/env bash
# `battswarm render RUN` end to end against its like-for-like benchmark (render_bench's
# BM_RenderOne: one panel through the compositor, trails, the followed robot, the strip, H.264, of
# the same recording, made in memory by the benchmark),
# interleaved round by round, as issue 20's "at least 90 % of the benchmark's rate" asks.
#   scripts/render-end-to-end.sh [--rounds N] [--out FILE.json] [BUILD_DIR]
# The recording: 256 Null-informed robots, planar, seed 0, 240 s (481 frames at the default
# render.stride_s 0.5 and 1280x720, msaa 4). Start-up and the video's check are in the render's
# time. Measure on a quiet machine: other work on the cores counts against both.
set -euo pipefail
rounds=3 out=
while [ $# -gt 0 ]; do
  case "$1" in
    --rounds) rounds=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    -h|--help) sed -n '2,8p' "$0"; exit 0 ;;
    -*) echo "render-end-to-end.sh: unknown option $1" >&2; exit 2 ;;
    *) break ;;
  esac
done
case "$rounds" in ''|*[!0-9]*|0) echo "render-end-to-end.sh: --rounds: a whole number >= 1 (got $rounds)" >&2; exit 2 ;; esac
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
bs=$build/app/battswarm rb=$build/tests/bench/render_bench
for b in "$bs" "$rb"; do [ -x "$b" ] || { echo "render-end-to-end.sh: $b: not built (scripts/build.sh)" >&2; exit 2; }; done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$bs" run "$root/configs/paper.yaml" method=null swarm.size=256 seed=0 stop.time_limit_s=240 \
  output.trajectory=true -o "$work/rec" -q
frames=481
records=()
for ((r = 1; r <= rounds; r++)); do
  rm -f "$work/v.mp4"
  t0=$(date +%s.%N)
  "$bs" render "$work/rec" -o "$work/v.mp4" > "$work/log" 2>&1 || { cat "$work/log" >&2; exit 1; }
  t1=$(date +%s.%N)
  "$rb" --benchmark_filter='BM_RenderOne/w:1280' --benchmark_out="$work/b.json" --benchmark_out_format=json > /dev/null 2>&1
  records+=("$(python3 - "$work/b.json" "$t0" "$t1" "$frames" "$r" <<'E'
import json, sys
b = json.load(open(sys.argv[1]))["benchmarks"][0]
wall = float(sys.argv[3]) - float(sys.argv[2]); frames = int(sys.argv[4])
fps = frames / wall
print(json.dumps({"round": int(sys.argv[5]), "render_wall_s": round(wall, 3), "render_fps": round(fps, 2),
                  "BM_RenderOne_fps": round(b["fps"], 2), "BM_RenderOne_cpu_ms_per_frame": round(b["cpu_ms_per_frame"], 2),
                  "render_over_BM_RenderOne": round(fps / b["fps"], 3)}))
E
)")
  echo "round $r: ${records[-1]}" >&2
done
json=$(printf '%s\n' "${records[@]}" | python3 -c '
import json, sys, datetime, os
rounds = [json.loads(l) for l in sys.stdin if l.strip()]
print(json.dumps({"what": "battswarm render RUN (default: trails, followed robot, strip; start-up and the video check included) of a 240 s recording of 256 Null-informed robots (planar, seed 0, 481 frames, 1280x720, msaa 4) against render_bench BM_RenderOne, interleaved",
                  "frames": 481, "rounds": rounds,
                  "date": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
                  "cpus": os.cpu_count()}, indent=1))')
[ -n "$out" ] && printf '%s\n' "$json" > "$out"
printf '%s\n' "$json" | python3 -c '
import json, sys
d = json.load(sys.stdin)
r = sorted(x["render_over_BM_RenderOne"] for x in d["rounds"])
print(f"render / BM_RenderOne: median {r[len(r) // 2]:.3f} (min {r[0]:.3f}, max {r[-1]:.3f}) over {len(r)} rounds")'

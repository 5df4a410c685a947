#!/usr/bin/env python3
"""Prints docs/render.md's speed table from a render_bench JSON (frames/s; CPU ms per frame
when the JSON has it). Usage: tests/bench/render_bench_table.py docs/bench/debian12-2core/render_bench.json"""
import json
import re
import sys

data = json.load(open(sys.argv[1]))
rows = {}
cols = []
for b in data["benchmarks"]:
    if b.get("run_type", "iteration") != "iteration":
        continue
    args = dict(re.findall(r"(\w+):(\d+)", b["name"]))
    kind = b["name"].split("/")[0]
    label = {"BM_RenderFrame": "render only", "BM_RenderEncode": "render + H.264",
             "BM_RenderCompare": "2-run comparison + strip + H.264",
             "BM_EncodeOnly": "H.264 only, " + ("libavcodec" if args.get("libav") == "1" else "OpenCV writer")}.get(kind, kind)
    row = f"{label}, msaa {args.get('msaa', '?')}"
    col = f"{int(args['h'])}p, {args['robots']}"
    if col not in cols:
        cols.append(col)
    cell = f"{b['fps']:.1f}"
    if "cpu_ms_per_frame" in b:
        cell += f" ({b['cpu_ms_per_frame']:.0f} ms CPU)"
    rows.setdefault(row, {})[col] = cell
print("| frames/s | " + " | ".join(cols) + " |")
print("| --- " * (len(cols) + 1) + "|")
for row, cells in rows.items():
    print(f"| {row} | " + " | ".join(cells.get(c, "") for c in cols) + " |")
print(f"\n(from `{sys.argv[1]}`, {data['context'].get('date', '?')}, {data['context'].get('num_cpus', '?')} CPUs)")

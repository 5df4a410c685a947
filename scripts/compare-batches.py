#!/usr/bin/env python3
"""Compares one measure between two batches, cell by cell: is B the same experiment as A in
distribution? Used when a change moves bits but should not move results (docs/method.md, the
planar solver): each cell (by default method x swarm.size) gets both means, their ratio and
Welch's t-test, Holm-corrected over the cells.

    scripts/compare-batches.py A B [--metric eta_prime] [--by method,swarm.size]

A and B are batch folders (their runs.csv is read) or runs.csv files. Only runs with status ok
count. Prints a Markdown table and one summary line; exit 2 on bad input.
"""
import argparse
import csv
import math
import os
import sys


def fail(msg):
    print(f"compare-batches: {msg}", file=sys.stderr)
    sys.exit(2)


def load(path, metric, by):
    f = os.path.join(path, "runs.csv") if os.path.isdir(path) else path
    if not os.path.isfile(f):
        fail(f"{f}: no such file")
    cells = {}
    with open(f, newline="") as fh:
        rows = csv.DictReader(fh)
        for key in [metric, "status", *by]:
            if key not in (rows.fieldnames or []):
                fail(f"{f}: no column {key!r}")
        for row in rows:
            if row["status"] != "ok" or row[metric] == "":
                continue
            cells.setdefault(tuple(row[k] for k in by), []).append(float(row[metric]))
    return cells


def betacf(a, b, x):
    # continued fraction of the regularised incomplete beta (modified Lentz)
    tiny = 1e-300
    c, d = 1.0, 1.0 - (a + b) * x / (a + 1.0)
    d = 1.0 / (d if abs(d) > tiny else tiny)
    h = d
    for m in range(1, 300):
        m2 = 2 * m
        for num in (m * (b - m) * x / ((a + m2 - 1) * (a + m2)), -(a + m) * (a + b + m) * x / ((a + m2) * (a + m2 + 1))):
            d = 1.0 + num * d
            d = 1.0 / (d if abs(d) > tiny else tiny)
            c = 1.0 + num / c
            c = c if abs(c) > tiny else tiny
            h *= d * c
        if abs(d * c - 1.0) < 1e-15:
            break
    return h


def betainc(a, b, x):
    if x <= 0:
        return 0.0
    if x >= 1:
        return 1.0
    front = math.exp(math.lgamma(a + b) - math.lgamma(a) - math.lgamma(b) + a * math.log(x) + b * math.log1p(-x))
    if x < (a + 1) / (a + b + 2):
        return front * betacf(a, b, x) / a
    return 1.0 - front * betacf(b, a, 1 - x) / b


def welch(xs, ys):
    n, m = len(xs), len(ys)
    mx, my = sum(xs) / n, sum(ys) / m
    vx = sum((v - mx) ** 2 for v in xs) / (n - 1)
    vy = sum((v - my) ** 2 for v in ys) / (m - 1)
    se2 = vx / n + vy / m
    if se2 == 0:
        return 1.0 if mx == my else 0.0
    t = (mx - my) / math.sqrt(se2)
    df = se2 ** 2 / ((vx / n) ** 2 / (n - 1) + (vy / m) ** 2 / (m - 1))
    return betainc(df / 2, 0.5, df / (df + t * t))  # two-sided p


def holm(ps):
    order = sorted(range(len(ps)), key=lambda i: ps[i])
    out, running = [0.0] * len(ps), 0.0
    for rank, i in enumerate(order):
        running = max(running, min(1.0, (len(ps) - rank) * ps[i]))
        out[i] = running
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("a")
    ap.add_argument("b")
    ap.add_argument("--metric", default="eta_prime")
    ap.add_argument("--by", default="method,swarm.size")
    args = ap.parse_args()
    by = [k for k in args.by.split(",") if k]
    a, b = load(args.a, args.metric, by), load(args.b, args.metric, by)
    keys = sorted(set(a) & set(b), key=lambda k: tuple((0, float(v)) if v.replace(".", "", 1).isdigit() else (1, v) for v in k))
    if not keys:
        fail("the two batches share no cell")
    rows, ps = [], []
    for k in keys:
        xs, ys = a[k], b[k]
        if len(xs) < 2 or len(ys) < 2:
            continue
        ma, mb = sum(xs) / len(xs), sum(ys) / len(ys)
        rows.append((k, len(xs), len(ys), ma, mb))
        ps.append(welch(xs, ys))
    hp = holm(ps)
    print(f"| {' | '.join(by)} | n A | n B | mean A | mean B | B / A | Welch p | Holm p |")
    print("|" + " --- |" * (len(by) + 7))
    for (k, na, nb, ma, mb), p, h in zip(rows, ps, hp):
        ratio = f"{mb / ma:.4f}" if ma != 0 else ""
        print(f"| {' | '.join(k)} | {na} | {nb} | {ma:.4g} | {mb:.4g} | {ratio} | {p:.3f} | {h:.3f} |")
    ratios = [mb / ma for (_, _, _, ma, mb) in rows if ma != 0]
    print(f"\n{args.metric}: {len(rows)} cells; {sum(p < 0.05 for p in ps)} differ at p < 0.05 "
          f"(by chance alone about {0.05 * len(rows):.1f}), {sum(h < 0.05 for h in hp)} after Holm; "
          f"B / A from {min(ratios):.4f} to {max(ratios):.4f}")


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Valve roughness of runs: the RMS second difference of the 14 valve commands (the `_u` columns
of trajectory.csv, D/A units) per logged tick, over time windows (docs/walking.md).

    python3 scripts/valve-roughness.py RUN/trajectory.csv [...] [--window 5.9:7.9 --window 7.9:]

Each window is FROM:TO in simulated seconds, TO left out for the run's end. Prints one line per
file, a figure per window. The rows must be logged every tick (`output.log_every: 1`).
"""
import argparse
import csv
import math
import sys


def window(text):
    a, _, b = text.partition(":")
    return float(a), (float(b) if b else math.inf)


def roughness(path, windows):
    with open(path, newline="") as f:
        rows = csv.reader(f)
        head = next(rows)
        t_col = head.index("time")
        u_cols = [i for i, name in enumerate(head) if name.endswith("_u")]
        if not u_cols:
            raise SystemExit(f"{path}: no valve (_u) columns")
        sums = [0.0] * len(windows)
        counts = [0] * len(windows)
        last = []  # the two rows before, for the second difference
        for r in rows:
            t = float(r[t_col])
            u = [float(r[i]) for i in u_cols]
            if len(last) == 2:
                d2 = sum((c - 2 * b + a) ** 2 for a, b, c in zip(last[0], last[1], u))
                for k, (t0, t1) in enumerate(windows):
                    if t0 <= t < t1:
                        sums[k] += d2
                        counts[k] += len(u_cols)
            last = (last + [u])[-2:]
    return [math.sqrt(s / n) if n else math.nan for s, n in zip(sums, counts)]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("files", nargs="+")
    ap.add_argument("--window", action="append", type=window, help="FROM:TO [s]; default 5.9:7.9 and 7.9:")
    args = ap.parse_args()
    windows = args.window or [(5.9, 7.9), (7.9, math.inf)]
    print("file " + " ".join(f"{a:g}-{b:g}s" for a, b in windows))
    for p in args.files:
        print(p, " ".join(f"{v:.0f}" for v in roughness(p, windows)))
    return 0


if __name__ == "__main__":
    sys.exit(main())

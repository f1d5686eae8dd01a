#!/usr/bin/env python3
"""Prints a Markdown table of the median final cost per result directory, environment and planner
in two result trees (e.g. two scripts/results-snapshot.sh outputs), before and after a change.

usage: compare-medians.py BEFORE_DIR AFTER_DIR

Only successful trials count (c_final finite); the trial counts are shown. Rows are the
(directory, env, planner) groups present in both trees, in sorted order.
"""
import csv
import math
import os
import statistics
import sys


def groups(root):
    found = {}
    for dirpath, _, files in os.walk(root):
        if "trials.csv" not in files:
            continue
        name = os.path.relpath(dirpath, root)
        with open(os.path.join(dirpath, "trials.csv"), newline="") as f:
            for row in csv.DictReader(f):
                cost = float(row["c_final"])
                found.setdefault((name, row["env"], row["planner"]), []).append(cost)
    return found


def median(costs):
    finite = [c for c in costs if math.isfinite(c)]
    return (statistics.median(finite) if finite else math.inf), len(finite), len(costs)


def main():
    if len(sys.argv) != 3:
        print(__doc__.strip().splitlines()[3], file=sys.stderr)
        return 2
    before, after = groups(sys.argv[1]), groups(sys.argv[2])
    print("| results | env | planner | solved before | median c_final before | solved after | median c_final after | change |")
    print("|---|---|---|---:|---:|---:|---:|---:|")
    for key in sorted(set(before) & set(after)):
        mb, sb, nb = median(before[key])
        ma, sa, na = median(after[key])
        change = f"{100.0 * (ma - mb) / mb:+.2f}%" if math.isfinite(ma) and math.isfinite(mb) else "-"
        print(f"| {key[0]} | {key[1]} | {key[2]} | {sb}/{nb} | {mb:.4f} | {sa}/{na} | {ma:.4f} | {change} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())

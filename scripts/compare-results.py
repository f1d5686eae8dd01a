#!/usr/bin/env python3
"""Compares the non-timing columns of every trials.csv below two result trees.

usage: compare-results.py BEFORE_DIR AFTER_DIR

A refactoring or speed-up that must not change results (issue 11, 12, 13) is checked with it:
run the same commands before and after the change, then compare. Timing columns (t_init_s,
wall_s, time_*) and the thread count are skipped; every other cell must match as text, which is
bit for bit for the numbers (results_io writes them with round-trip precision). Rows are matched
by (env, planner, trial). Exits 1 and names the first differences when anything differs.

A column only one side has (a new counter, a removed one) is not a difference: it is listed
separately, with how many of its cells are nonzero, and the other columns are still compared.
"""
import csv
import os
import sys


def timing(column):
    return column in ("t_init_s", "wall_s", "threads") or column.startswith("time_")


def load(path):
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        rows = list(reader)
        columns = list(reader.fieldnames or [])
    table, full = {}, {}
    for row in rows:
        key = (row.get("env"), row.get("planner"), row.get("trial"))
        table[key] = {k: v for k, v in row.items() if not timing(k)}
        full[key] = row
    return table, full, columns


def nonzero(value):
    try:
        return float(value) != 0.0
    except (TypeError, ValueError):
        return value not in (None, "")


def trials_files(root):
    found = {}
    for dirpath, _, files in os.walk(root):
        if "trials.csv" in files:
            found[os.path.relpath(dirpath, root)] = os.path.join(dirpath, "trials.csv")
    return found


def main():
    if len(sys.argv) != 3:
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    before, after = trials_files(sys.argv[1]), trials_files(sys.argv[2])
    problems = []
    # column -> [side, trials with a nonzero cell, trials]
    one_sided = {}
    for name in sorted(set(before) | set(after)):
        if name not in before or name not in after:
            problems.append(f"{name}: trials.csv only in {'after' if name in after else 'before'}")
            continue
        (a, full_a, columns_a), (b, full_b, columns_b) = load(before[name]), load(after[name])
        if set(a) != set(b):
            problems.append(f"{name}: different trials ({len(a)} before, {len(b)} after)")
            continue
        added = set(columns_b) - set(columns_a)
        removed = set(columns_a) - set(columns_b)
        for side, columns, table in (("added", added, full_b), ("removed", removed, full_a)):
            for column in columns:
                entry = one_sided.setdefault(column, [side, 0, 0])
                for row in table.values():
                    entry[1] += nonzero(row.get(column))
                    entry[2] += 1
        for key in sorted(a, key=str):
            for column in sorted((set(a[key]) | set(b[key])) - added - removed):
                if a[key].get(column) != b[key].get(column):
                    problems.append(f"{name} {key} {column}: {a[key].get(column)} -> {b[key].get(column)}")
    print(f"{len(before)} result directories before, {len(after)} after, {len(problems)} differences")
    for p in problems[:40]:
        print("  " + p)
    for column in sorted(one_sided):
        side, nonzero_cells, cells = one_sided[column]
        timing_note = " (a timing column)" if timing(column) else ""
        print(f"  column {side}: {column}{timing_note}, nonzero in {nonzero_cells} of {cells} trials")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""Median best cost at fixed wall-clock budgets, from the progress.csv of `ritstar bench` runs.

usage: anytime-costs.py [--budgets 0.01,0.1,1,10] [--optimum ENV=COST ...] LABEL=DIR [LABEL=DIR ...]

For each results directory (one bench run, LABEL names it in the table, e.g. the --set it ran
with) and each (env, planner) in it, a trial's cost at budget t is the best cost it had reported by
t (progress.csv: every improvement with its time), infinite before its first solution; the median
is over every trial of trials.csv, unsolved ones included (Planner Arena's convention), so a median
is finite only when more than half the trials had solved by t. With --optimum the table also gives
each median's excess over the optimum in percent.
"""
import argparse
import csv
import math
import os
import sys


def median(values):
    values = sorted(values)
    n = len(values)
    if n == 0:
        return math.nan
    if n % 2:
        return values[n // 2]
    a, b = values[n // 2 - 1], values[n // 2]
    return a if a == b else (a + b) / 2  # inf + inf stays inf, inf + x is inf


def load(directory):
    trials = {}
    with open(os.path.join(directory, "trials.csv")) as f:
        for row in csv.DictReader(f):
            trials.setdefault((row["env"], row["planner"]), set()).add(row["trial"])
    progress = {}
    with open(os.path.join(directory, "progress.csv")) as f:
        for row in csv.DictReader(f):
            key = (row["env"], row["planner"])
            progress.setdefault(key, {}).setdefault(row["trial"], []).append((float(row["t_s"]), float(row["best_cost"])))
    return trials, progress


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--budgets", default="0.01,0.1,1,10")
    parser.add_argument("--optimum", action="append", default=[], help="ENV=COST")
    parser.add_argument("runs", nargs="+", help="LABEL=DIR")
    args = parser.parse_args()
    budgets = [float(b) for b in args.budgets.split(",")]
    optimum = {}
    for item in args.optimum:
        env, value = item.split("=", 1)
        optimum[env] = float(value)
    header = ["env", "planner", "setting", "trials"] + [f"{b:g} s" for b in budgets]
    print("| " + " | ".join(header) + " |")
    print("|" + "---|" * 4 + "---:|" * len(budgets))
    for run in args.runs:
        label, directory = run.split("=", 1)
        if not os.path.isdir(directory):
            sys.exit(f"anytime-costs.py: {directory}: not a results directory")
        trials, progress = load(directory)
        for (env, planner), ids in sorted(trials.items()):
            cells = []
            for budget in budgets:
                costs = []
                for trial in ids:
                    points = progress.get((env, planner), {}).get(trial, [])
                    reached = [c for t, c in points if t <= budget]
                    costs.append(min(reached) if reached else math.inf)
                m = median(costs)
                if math.isinf(m):
                    cells.append("-")
                elif env in optimum:
                    cells.append(f"{m:.4f} (+{100 * (m / optimum[env] - 1):.2f}%)")
                else:
                    cells.append(f"{m:.4f}")
            print(f"| {env} | {planner} | {label} | {len(ids)} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()

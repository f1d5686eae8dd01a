#!/usr/bin/env python3
"""Each planner's time per valid sample against a reference planner's (issue 13's measure).

usage: time-per-sample.py [--reference PLANNER] DIR [DIR...]

For every environment of the bench directories' trials.csv files: the mean over trials of
wall_s / samples (wall_s is thread CPU time under --set clock=thread_cpu) per planner, and its
ratio to the reference planner's mean (default bit). A directory run with --set metric.* is its
own group: pass it as LABEL=DIR to name it (e.g. d612=/tmp/ratio/b). Prints a Markdown table.
"""
import csv
import os
import sys


def means(path):
    sums = {}
    with open(os.path.join(path, "trials.csv"), newline="") as f:
        for row in csv.DictReader(f):
            samples = float(row["samples"])
            if samples <= 0:
                continue
            total, count = sums.get((row["env"], row["planner"]), (0.0, 0))
            sums[(row["env"], row["planner"])] = (total + float(row["wall_s"]) / samples, count + 1)
    return {key: (total / count, count) for key, (total, count) in sums.items()}


def table(groups, reference):
    lines = ["| group | env | planner | trials | us per valid sample | times " + reference + "'s |",
             "|---|---|---|---:|---:|---:|"]
    for label, path in groups:
        found = means(path)
        for env in sorted({e for e, _ in found}):
            base = found.get((env, reference))
            for (e, planner), (mean, count) in sorted(found.items()):
                if e != env:
                    continue
                ratio = f"{mean / base[0]:.2f}" if base else "-"
                lines.append(f"| {label} | {env} | {planner} | {count} | {mean * 1e6:.2f} | {ratio} |")
    return "\n".join(lines)


def main(argv):
    reference = "bit"
    if len(argv) >= 2 and argv[0] == "--reference":
        reference, argv = argv[1], argv[2:]
    if not argv:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    groups = []
    for item in argv:
        label, _, path = item.rpartition("=")
        path = path if label else item
        if not os.path.isfile(os.path.join(path, "trials.csv")):
            print(f"time-per-sample.py: {path}: no trials.csv", file=sys.stderr)
            return 2
        groups.append((label or os.path.basename(os.path.normpath(path)), path))
    print(table(groups, reference))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

#!/usr/bin/env python3
"""Cost per batch of a batch planner: neighbour-search share and growth with the batch index.

usage: batch_cost.py RITSTAR_BINARY [--env diagonal_3d] [--planner rit_no_carm] [--seed 60]
                     [--reps 3] [--first 100] [--last 400]

Runs `ritstar plan` with --max-batches FIRST and --max-batches LAST (time limit 1000 s, so only
the batch count stops it), REPS times each, alternating, and prints per run and as medians: the
wall time (trials.csv wall_s), the neighbour-search time (time_neighbours_s) and its share, and
the CPU time of the process (getrusage of the child). The runs are deterministic, so the first
FIRST batches of the LAST-batch run are the FIRST-batch run, and
  mean time per batch over batches 1..FIRST          = t(FIRST) / FIRST
  mean time per batch over batches FIRST+1..LAST     = (t(LAST) - t(FIRST)) / (LAST - FIRST)
The script checks that every run of a batch count ends with the same c_final (determinism).
"""
import argparse
import csv
import os
import resource
import statistics
import subprocess
import sys
import tempfile


def run(binary, args, batches, out):
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    subprocess.run([binary, "plan", "--env", args.env, "--planner", args.planner, "--seed", str(args.seed),
                    "--max-batches", str(batches), "--time-limit", "1000", "--out", out],
                   check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    with open(os.path.join(out, "trials.csv"), newline="") as f:
        row = next(csv.DictReader(f))
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return {"wall": float(row["wall_s"]), "neighbours": float(row["time_neighbours_s"]), "cpu": cpu,
            "c_final": row["c_final"], "batches": int(row["batches"])}


def main():
    parser = argparse.ArgumentParser(description=__doc__.strip().splitlines()[0])
    parser.add_argument("binary")
    parser.add_argument("--env", default="diagonal_3d")
    parser.add_argument("--planner", default="rit_no_carm")
    parser.add_argument("--seed", type=int, default=60)
    parser.add_argument("--reps", type=int, default=3)
    parser.add_argument("--first", type=int, default=100)
    parser.add_argument("--last", type=int, default=400)
    args = parser.parse_args()
    runs = {args.first: [], args.last: []}
    with tempfile.TemporaryDirectory() as tmp:
        for _ in range(args.reps):
            for batches in (args.first, args.last):
                r = run(args.binary, args, batches, os.path.join(tmp, str(batches)))
                runs[batches].append(r)
                print(f"batches {batches:4d}: wall {r['wall']:.3f} s, neighbours {r['neighbours']:.3f} s "
                      f"({100 * r['neighbours'] / r['wall']:.1f}%), cpu {r['cpu']:.3f} s, c_final {r['c_final']}")
    for batches, rs in runs.items():
        if len({r["c_final"] for r in rs}) != 1 or any(r["batches"] != batches for r in rs):
            print(f"runs of {batches} batches differ: not deterministic, or stopped early", file=sys.stderr)
            return 1
    med = {b: {k: statistics.median(r[k] for r in rs) for k in ("wall", "neighbours", "cpu")}
           for b, rs in runs.items()}
    shares = [r["neighbours"] / r["wall"] for r in runs[args.last]]
    print(f"median over {args.reps}: {args.last} batches: wall {med[args.last]['wall']:.3f} s, "
          f"cpu {med[args.last]['cpu']:.3f} s, neighbour share {100 * statistics.median(shares):.1f}%")
    for clock in ("wall", "cpu"):
        early = med[args.first][clock] / args.first
        late = (med[args.last][clock] - med[args.first][clock]) / (args.last - args.first)
        print(f"{clock}: mean per batch over 1-{args.first} {1000 * early:.2f} ms, over "
              f"{args.first + 1}-{args.last} {1000 * late:.2f} ms, ratio {late / early:.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

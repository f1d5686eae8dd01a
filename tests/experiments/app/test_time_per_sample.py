#!/usr/bin/env python3
"""Known answers of scripts/time-per-sample.py (issue 13's time per valid sample against BIT*)."""
import importlib.util
import os
import sys
import tempfile

here = os.path.dirname(os.path.abspath(__file__))
spec = importlib.util.spec_from_file_location(
    "per_sample", os.path.join(here, "..", "..", "..", "scripts", "time-per-sample.py"))
per_sample = importlib.util.module_from_spec(spec)
spec.loader.exec_module(per_sample)

with tempfile.TemporaryDirectory() as d:
    with open(os.path.join(d, "trials.csv"), "w") as f:
        f.write("env,planner,trial,wall_s,samples\n")
        # bit: 1 s / 1000 and 3 s / 1000 samples -> mean 2 ms per sample.
        f.write("e,bit,0,1.0,1000\ne,bit,1,3.0,1000\n")
        # ait: 10 s / 1000 and 30 s / 2000 -> mean of 10 and 15 ms = 12.5 ms: 6.25 times bit's
        # (a ratio of means of per-trial rates, not of summed times, which would give 40/3000).
        f.write("e,ait,0,10.0,1000\ne,ait,1,30.0,2000\n")
        # a trial that drew no sample is left out.
        f.write("e,ait,2,5.0,0\n")
        # an environment without the reference planner has no ratio.
        f.write("g,eit,0,1.0,100\n")
    found = per_sample.means(d)
    failures = []
    if abs(found[("e", "bit")][0] - 0.002) > 1e-15: failures.append(f"bit mean {found[('e', 'bit')]}")
    if found[("e", "ait")] != (0.0125, 2): failures.append(f"ait mean {found[('e', 'ait')]}")
    text = per_sample.table([("x", d)], "bit")
    if "| x | e | ait | 2 | 12500.00 | 6.25 |" not in text: failures.append("ait row:\n" + text)
    if "| x | g | eit | 1 | 10000.00 | - |" not in text: failures.append("eit row:\n" + text)
    if per_sample.main([os.path.join(d, "missing")]) != 2: failures.append("a directory without trials.csv")

for failure in failures:
    print("FAILED:", failure)
sys.exit(1 if failures else 0)

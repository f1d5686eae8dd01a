#!/usr/bin/env python3
"""Plots for a results directory (called by `ritstar report DIR`); each is drawn when its input
exists, as SVG and PNG in DIR/report/:

- convergence (trials.csv + progress.csv of `ritstar bench`): for every environment one column of
  two panels, as the paper's Fig. 5: success rate against time (top) and the median best cost with
  its interquartile band against time (bottom), one line per planner. The best cost of a trial at
  time t is the last improvement recorded at or before t; the median is drawn where at least half
  of the trials have a solution.
- tree (snapshots/ + scene.csv + path.csv of `ritstar plan --snapshots N` in 2-D): the last
  snapshot's tree and samples, the path, and the informed set (Sec. IV-A) of every snapshot.
- carm_field (the same snapshots): the CARM scale s(x) = 1 + alpha f(x) (eq. 14) over the domain
  at up to four batch counts.
- frames (report/frames_spheres.csv, written by the report for a robot `ritstar plan` directory):
  the path as frames of the collision-sphere model, with the scene's boxes.
- scaling (trials.csv whose `threads` column holds two or more thread counts): the speed-up of the
  median wall time against the planner's threads, per environment.
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402
from matplotlib.patches import Patch, Rectangle  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # noqa: E402


def read_csv(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def save(fig, directory, name, wrote):
    out = os.path.join(directory, "report")
    os.makedirs(out, exist_ok=True)
    fig.savefig(os.path.join(out, name + ".svg"))
    fig.savefig(os.path.join(out, name + ".png"), dpi=120)
    plt.close(fig)
    wrote.append(name)


def convergence(directory, trials, progress, wrote):
    envs, planners = [], []
    for row in trials:
        if row["env"] not in envs:
            envs.append(row["env"])
        if row["planner"] not in planners:
            planners.append(row["planner"])
    steps = {}
    for row in progress:
        key = (row["env"], row["planner"], row["trial"])
        steps.setdefault(key, []).append((float(row["t_s"]), float(row["best_cost"])))
    for s in steps.values():
        s.sort()

    fig, axes = plt.subplots(2, len(envs), figsize=(4.2 * len(envs), 6.0), squeeze=False, sharex="col")
    for column, env in enumerate(envs):
        runs = [r for r in trials if r["env"] == env]
        t_max = max(float(r["wall_s"]) for r in runs)
        t_min = min((p[0][0] for k, p in steps.items() if k[0] == env and p), default=t_max / 1000.0)
        t_min = max(t_min * 0.8, 1e-5)
        grid = [t_min * (t_max / t_min) ** (i / 199.0) for i in range(200)] if t_max > t_min else [t_max]
        for planner in planners:
            keys = [(env, planner, r["trial"]) for r in runs if r["planner"] == planner]
            if not keys:
                continue
            success, med, lo, hi = [], [], [], []
            for t in grid:
                costs = []
                for k in keys:
                    best = math.inf
                    for (ts, c) in steps.get(k, []):
                        if ts <= t:
                            best = c
                        else:
                            break
                    costs.append(best)
                costs.sort()
                n = len(costs)
                solved = sum(1 for c in costs if math.isfinite(c))
                success.append(100.0 * solved / n)

                def quantile(q):
                    v = costs[min(n - 1, int(q * (n - 1) + 0.5))]
                    return v if math.isfinite(v) else math.nan

                med.append(quantile(0.5) if solved * 2 >= n else math.nan)
                lo.append(quantile(0.25))
                hi.append(quantile(0.75))
            axes[0][column].plot(grid, success, label=planner)
            line = axes[1][column].plot(grid, med, label=planner)[0]
            axes[1][column].fill_between(grid, lo, hi, color=line.get_color(), alpha=0.2, linewidth=0)
        axes[0][column].set_title(env)
        axes[0][column].set_ylim(-2, 102)
        axes[0][column].set_ylabel("success rate (%)")
        axes[1][column].set_ylabel("cost (base metric)")
        axes[1][column].set_xlabel("time (s)")
        for row in (0, 1):
            axes[row][column].set_xscale("log")
            axes[row][column].grid(True, alpha=0.3)
    axes[1][0].legend(fontsize=8)
    fig.tight_layout()
    save(fig, directory, "convergence", wrote)


def scene(directory):
    """bounds, start, goal and boxes of scene.csv as (lower, upper) tuples."""
    rows = read_csv(os.path.join(directory, "scene.csv"))
    d = (len(rows[0]) - 1) // 2
    out = {"box": []}
    for r in rows:
        lo = [float(r["l%d" % i]) for i in range(d)]
        hi = [float(r["u%d" % i]) for i in range(d)]
        if r["kind"] == "box":
            out["box"].append((lo, hi))
        else:
            out[r["kind"]] = (lo, hi)
    return out


def informed_ellipse(w, start, goal, c_best, n=200):
    """Boundary of { x : |W (x - x_s)| + |W (x - x_g)| <= c_best } in 2-D (Sec. IV-A)."""
    ys, yg = w @ start, w @ goal
    c_min = np.linalg.norm(yg - ys)
    if not math.isfinite(c_best) or c_best <= c_min:
        return None
    u = (yg - ys) / c_min
    v = np.array([-u[1], u[0]])
    a, b = c_best / 2.0, math.sqrt(c_best * c_best - c_min * c_min) / 2.0
    theta = np.linspace(0.0, 2.0 * math.pi, n)
    y = 0.5 * (ys + yg)[:, None] + a * np.cos(theta)[None, :] * u[:, None] + b * np.sin(theta)[None, :] * v[:, None]
    return np.linalg.solve(w, y)


def draw_scene_2d(ax, sc):
    (lo, hi) = sc["bounds"]
    ax.add_patch(Rectangle(lo, hi[0] - lo[0], hi[1] - lo[1], fill=False, color="black", linewidth=1.0))
    for (blo, bhi) in sc["box"]:
        ax.add_patch(Rectangle(blo, bhi[0] - blo[0], bhi[1] - blo[1], color="0.35", alpha=0.8, linewidth=0))
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])
    ax.set_aspect("equal")


def plan_label(directory):
    """"PLANNER on ENV" from a `ritstar plan` directory's metadata.yaml (top-level keys only)."""
    meta = {}
    with open(os.path.join(directory, "metadata.yaml")) as f:
        for line in f:
            if ":" in line and not line.startswith(" "):
                key, value = line.split(":", 1)
                meta[key.strip()] = value.strip().strip('"')
    return "%s on %s" % (meta.get("planner", "?"), meta.get("environment", "?"))


def snapshots(directory, wrote):
    index = read_csv(os.path.join(directory, "snapshots", "index.csv"))
    if not index or "w11" not in index[0] or "w22" in index[0]:
        print("snapshots: not a 2-D run, no tree or CARM plot")
        return
    sc = scene(directory)
    start, goal = np.array(sc["start"][0]), np.array(sc["goal"][0])
    label = plan_label(directory)

    # (a) The tree, the path and the informed sets.
    last = index[-1]
    tree = read_csv(os.path.join(directory, "snapshots", "tree_%s.csv" % last["batch"]))
    fig, ax = plt.subplots(figsize=(6.0, 6.0))
    draw_scene_2d(ax, sc)
    states = {r["id"]: (float(r["q0"]), float(r["q1"])) for r in tree}
    samples = [states[r["id"]] for r in tree if r["status"] == "sample"]
    if samples:
        ax.scatter([p[0] for p in samples], [p[1] for p in samples], s=2, color="0.6", label="samples", zorder=2)
    segments = [(states[str(r["parent"])], states[r["id"]]) for r in tree if r["status"] == "vertex" and r["parent"] != "-1"]
    ax.add_collection(LineCollection(segments, colors="tab:blue", linewidths=0.5, label="tree", zorder=3))
    cmap = plt.get_cmap("viridis")
    finite = [r for r in index if math.isfinite(float(r["c_best"]))]
    for k, r in enumerate(finite):
        w = np.array([[float(r["w00"]), float(r["w01"])], [float(r["w10"]), float(r["w11"])]])
        boundary = informed_ellipse(w, start, goal, float(r["c_best"]))
        if boundary is not None:
            ax.plot(boundary[0], boundary[1], color=cmap(k / max(1, len(finite) - 1)), linewidth=1.0,
                    label="informed set, batch %s" % r["batch"] if k in (0, len(finite) - 1) else None, zorder=4)
    path_file = os.path.join(directory, "path.csv")
    if os.path.exists(path_file):
        path = read_csv(path_file)
        ax.plot([float(p["q0"]) for p in path], [float(p["q1"]) for p in path], color="tab:red", linewidth=2.0,
                label="path", zorder=5)
    ax.plot(*start, marker="o", color="green", markersize=7, zorder=6, label="start")
    ax.plot(*goal, marker="*", color="gold", markeredgecolor="black", markersize=12, zorder=6, label="goal")
    ax.set_title("%s: tree and path after batch %s" % (label, last["batch"]), fontsize=10)
    ax.legend(fontsize=7, loc="lower right")
    fig.tight_layout()
    save(fig, directory, "tree", wrote)

    # (b) The CARM field at up to four batch counts, the last included.
    with_field = [r for r in index if int(r["field_res"]) > 0]
    updated = [r for r in with_field if int(r["carm_updates"]) > 0]
    chosen = updated if updated else with_field[-1:]
    if len(chosen) > 4:
        chosen = [chosen[round(i * (len(chosen) - 1) / 3)] for i in range(4)]
    if not chosen:
        return
    fields = []
    for r in chosen:
        rows = read_csv(os.path.join(directory, "snapshots", "carm_%s.csv" % r["batch"]))
        n = int(r["field_res"])
        fields.append(np.array([float(x["scale"]) for x in rows]).reshape(n, n))
    vmax = max(f.max() for f in fields)
    (lo, hi) = sc["bounds"]
    fig, axes = plt.subplots(1, len(chosen), figsize=(3.6 * len(chosen) + 0.8, 3.8), squeeze=False)
    for ax, r, f in zip(axes[0], chosen, fields):
        image = ax.imshow(f, origin="lower", extent=(lo[0], hi[0], lo[1], hi[1]), vmin=1.0, vmax=max(vmax, 1.0 + 1e-9),
                          cmap="magma")
        for (blo, bhi) in sc["box"]:
            ax.add_patch(Rectangle(blo, bhi[0] - blo[0], bhi[1] - blo[1], fill=False, edgecolor="cyan", linewidth=0.6))
        ax.set_title("batch %s (%s CARM updates)" % (r["batch"], r["carm_updates"]), fontsize=9)
        ax.set_aspect("equal")
    fig.colorbar(image, ax=list(axes[0]), label="CARM scale s(x)", shrink=0.85)
    fig.suptitle("%s: the CARM scale s(x) = 1 + alpha f(x) as it evolves" % label, fontsize=10)
    save(fig, directory, "carm_field", wrote)


def frames(directory, wrote):
    rows = read_csv(os.path.join(directory, "report", "frames_spheres.csv"))
    boxes_file = os.path.join(directory, "report", "robot_boxes.csv")
    boxes = read_csv(boxes_file) if os.path.exists(boxes_file) else []
    fig = plt.figure(figsize=(7.0, 6.0))
    ax = fig.add_subplot(projection="3d")
    count = 1 + max(int(r["frame"]) for r in rows)
    cmap = plt.get_cmap("plasma")
    u = np.linspace(0.0, 2.0 * math.pi, 9)
    v = np.linspace(0.0, math.pi, 6)
    unit = (np.outer(np.cos(u), np.sin(v)), np.outer(np.sin(u), np.sin(v)), np.outer(np.ones_like(u), np.cos(v)))
    lo, hi = np.full(3, np.inf), np.full(3, -np.inf)
    for r in rows:
        f, c, radius = int(r["frame"]), np.array([float(r["x"]), float(r["y"]), float(r["z"])]), float(r["r"])
        ax.plot_surface(c[0] + radius * unit[0], c[1] + radius * unit[1], c[2] + radius * unit[2],
                        color=cmap(f / max(1, count - 1) * 0.85), alpha=0.35, linewidth=0, shade=False)
        lo, hi = np.minimum(lo, c - radius), np.maximum(hi, c + radius)
    for b in boxes:
        blo = np.array([float(b["lx"]), float(b["ly"]), float(b["lz"])])
        bhi = np.array([float(b["ux"]), float(b["uy"]), float(b["uz"])])
        corners = [[blo[0] if i & 1 == 0 else bhi[0], blo[1] if i & 2 == 0 else bhi[1], blo[2] if i & 4 == 0 else bhi[2]]
                   for i in range(8)]
        faces = [[corners[i] for i in q] for q in ((0, 1, 3, 2), (4, 5, 7, 6), (0, 1, 5, 4), (2, 3, 7, 6), (0, 2, 6, 4), (1, 3, 7, 5))]
        ax.add_collection3d(Poly3DCollection(faces, facecolor="0.6", edgecolor="0.3", linewidths=0.3, alpha=0.15))
        lo, hi = np.minimum(lo, blo), np.maximum(hi, bhi)
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])
    ax.set_zlim(lo[2], hi[2])
    ax.set_box_aspect(tuple(np.maximum(hi - lo, 1e-3)))
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_zlabel("z (m)")
    handles = [Patch(color=cmap(f / max(1, count - 1) * 0.85), alpha=0.6,
                     label="s = %.2f" % float(next(r["s"] for r in rows if int(r["frame"]) == f))) for f in range(count)]
    ax.legend(handles=handles, fontsize=7, loc="upper left", title="arc length", title_fontsize=7)
    ax.set_title("%s: the path as frames of the collision-sphere model" % plan_label(directory), fontsize=10)
    save(fig, directory, "frames", wrote)


def scaling(directory, trials, wrote):
    if not trials or "threads" not in trials[0]:
        return
    counts = sorted({int(r["threads"]) for r in trials if r.get("threads")})
    if len(counts) < 2:
        return
    # One curve per (environment, planner label) that ran at two or more thread counts; labels that
    # each ran at one count (variants such as rit_t1, rit_t2) are pooled per environment.
    walls = {}
    for r in trials:
        if r.get("threads"):
            walls.setdefault((r["env"], r["planner"]), {}).setdefault(int(r["threads"]), []).append(float(r["wall_s"]))
    curves = {}
    for (env, planner), by_threads in walls.items():
        key = (env, planner) if len(by_threads) >= 2 else (env, None)
        for k, v in by_threads.items():
            curves.setdefault(key, {}).setdefault(k, []).extend(v)
    fig, ax = plt.subplots(figsize=(5.0, 4.0))
    for (env, planner), by_threads in curves.items():
        xs = sorted(by_threads)
        if len(xs) < 2:
            continue
        base = median(by_threads[xs[0]])  # measured from the fewest threads this curve ran with
        ax.plot(xs, [base / median(by_threads[k]) for k in xs], marker="o",
                label=env if planner is None else "%s, %s" % (env, planner))
    ax.plot(counts, [k / counts[0] for k in counts], linestyle="--", color="0.5", label="ideal")
    ax.set_xlabel("planner threads")
    ax.set_ylabel("speed-up of the median wall time (vs %d thread%s)" % (counts[0], "" if counts[0] == 1 else "s"))
    ax.set_xticks(counts)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title("scaling", fontsize=10)
    fig.tight_layout()
    save(fig, directory, "scaling", wrote)


def median(values):
    v = sorted(values)
    n = len(v)
    return v[n // 2] if n % 2 else 0.5 * (v[n // 2 - 1] + v[n // 2])


def main(directory):
    wrote = []
    trials_file = os.path.join(directory, "trials.csv")
    trials = read_csv(trials_file) if os.path.exists(trials_file) else []
    progress_file = os.path.join(directory, "progress.csv")
    if trials and os.path.exists(progress_file):
        progress = read_csv(progress_file)
        if progress:
            convergence(directory, trials, progress, wrote)
    if os.path.exists(os.path.join(directory, "snapshots", "index.csv")):
        snapshots(directory, wrote)
    if os.path.exists(os.path.join(directory, "report", "frames_spheres.csv")):
        frames(directory, wrote)
    scaling(directory, trials, wrote)
    print("wrote", ", ".join(name + ".svg/.png" for name in wrote) if wrote else "no plots", "in",
          os.path.join(directory, "report"))


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: plot_results.py RESULTS_DIR")
    main(sys.argv[1])

#!/usr/bin/python3
"""Plots of a fempd run: fempd_plot.py OUT_DIR [--output PREFIX]

Reads OUT_DIR/summary.json and OUT_DIR/nodes.csv (written by `fempd run`) and writes
PNGs next to them (or at PREFIX): 1D - displacement and nodal force along the bar
with FEM nodes, PD nodes and the coupling zone marked; 2D - the deformed plate with
the PD region shaded (a cut-out's nodes left out), and the out-of-balance force per
node as a colour map. A fracture run adds the load against the load factor
(history.csv) and the damage map of its last state. Needs python3-matplotlib (Debian)."""
import argparse
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def load(out_dir):
    with open(os.path.join(out_dir, "summary.json")) as f:
        summary = json.load(f)
    with open(os.path.join(out_dir, "nodes.csv")) as f:
        # A cut-out's nodes are in the grid's numbering but not in the body.
        rows = [r for r in csv.DictReader(f) if r["region"] != "cutout"]
    return summary, rows


def plot_fracture(out_dir, summary, rows, prefix):
    """history.csv's load measure against the load factor, and the final damage."""
    paths = []
    history = os.path.join(out_dir, "history.csv")
    if os.path.exists(history):
        with open(history) as f:
            steps = list(csv.DictReader(f))
        lam = [float(s["load_factor"]) for s in steps]
        load = [float(s["load_measure"]) for s in steps]
        fig, ax = plt.subplots(figsize=(6, 4))
        ax.plot(lam, load, "o-", ms=2.5, lw=1)
        if steps:
            k = max(range(len(load)), key=lambda i: load[i])
            ax.annotate("peak %.4g" % load[k], (lam[k], load[k]), textcoords="offset points", xytext=(8, 4),
                        fontsize=8)
        ax.set_xlabel("load factor (prescribed values and loads x factor)")
        ax.set_ylabel("load (work-conjugate to the prescribed values)")
        ax.set_title("load history: %s" % summary.get("run", summary["scene"]), fontsize=9)
        ax.grid(alpha=0.3)
        fig.tight_layout()
        paths.append(prefix + "load.png")
        fig.savefig(paths[-1], dpi=110)
    if rows and "damage" in rows[0] and "y" in rows[0]:
        x = [float(r["x"]) for r in rows]
        y = [float(r["y"]) for r in rows]
        d = [float(r["damage"]) for r in rows]
        fig, ax = plt.subplots(figsize=(6, 5))
        sc = ax.scatter(x, y, c=d, s=4, cmap="magma_r", vmin=0, vmax=max(0.5, max(d)))
        fig.colorbar(sc, ax=ax, label="damage phi")
        ax.set_aspect("equal")
        ax.set_title("damage at the end: %s" % summary["scene"], fontsize=9)
        fig.tight_layout()
        paths.append(prefix + "damage.png")
        fig.savefig(paths[-1], dpi=110)
    return paths


def coupling_zone(summary):
    """Intervals [cut - delta, cut + delta] around each 1D transition."""
    delta = (summary["model"].get("peridynamics") or {}).get("horizon", 0.0)
    return [(t["x"] - delta, t["x"] + delta) for t in summary.get("transitions", [])]


def plot_bar_field(ax, summary, rows, title=None):
    x = [float(r["x"]) for r in rows]
    u = [float(r["u"]) for r in rows]
    pd = [r["region"] == "pd" for r in rows]
    ax.plot(x, u, "-", color="0.6", lw=1, zorder=1)
    ax.plot([a for a, p in zip(x, pd) if not p], [b for b, p in zip(u, pd) if not p], "D", ms=3.5,
            color="tab:blue", label="FEM nodes", zorder=2)
    ax.plot([a for a, p in zip(x, pd) if p], [b for b, p in zip(u, pd) if p], "o", ms=3.5,
            color="tab:green", label="PD nodes", zorder=2)
    for lo, hi in coupling_zone(summary):
        for edge in (lo, hi):
            ax.axvline(edge, color="tab:red", ls=(0, (2, 2)), lw=1)
    ax.set_xlabel("x")
    ax.set_ylabel("u")
    if title:
        ax.set_title(title, fontsize=9)
    ax.grid(alpha=0.3)


def plot_bar(summary, rows, prefix):
    fig, axes = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    plot_bar_field(axes[0], summary, rows, "%s: displacement" % summary["scene"])
    axes[0].legend(fontsize=8)
    x = [float(r["x"]) for r in rows]
    axes[1].plot(x, [float(r["fx"]) for r in rows], ".-", label="f = K u")
    if "ox" in rows[0]:
        axes[1].plot(x, [float(r["ox"]) for r in rows], "x", color="tab:red", label="out-of-balance force")
    for lo, hi in coupling_zone(summary):
        for edge in (lo, hi):
            axes[1].axvline(edge, color="tab:red", ls=(0, (2, 2)), lw=1)
    axes[1].set_xlabel("x")
    axes[1].set_ylabel("nodal force")
    axes[1].legend(fontsize=8)
    axes[1].grid(alpha=0.3)
    fig.tight_layout()
    path = prefix + "bar.png"
    fig.savefig(path, dpi=110)
    return [path]


def plot_plate(summary, rows, prefix, scale=None):
    x = [float(r["x"]) for r in rows]
    y = [float(r["y"]) for r in rows]
    u = [float(r["u"]) for r in rows]
    v = [float(r["v"]) for r in rows]
    pd = [r["region"] == "pd" for r in rows]
    size = max(max(x) - min(x), max(y) - min(y))
    umax = max(max(abs(a) for a in u), max(abs(b) for b in v)) or 1.0
    scale = scale or 0.1 * size / umax
    paths = []
    fig, ax = plt.subplots(figsize=(8, 4.5))
    ax.scatter([a for a, p in zip(x, pd) if p], [b for b, p in zip(y, pd) if p], s=30, color="tab:green",
               alpha=0.15, lw=0, label="PD region")
    ax.scatter([a + scale * du for a, du in zip(x, u)], [b + scale * dv for b, dv in zip(y, v)], s=2,
               c=["tab:green" if p else "tab:blue" for p in pd])
    ax.set_aspect("equal")
    ax.set_title("deformed shape (displacement x %.3g): %s" % (scale, summary["scene"]), fontsize=9)
    ax.legend(fontsize=8, loc="upper right")
    fig.tight_layout()
    paths.append(prefix + "deformed.png")
    fig.savefig(paths[-1], dpi=110)
    if "ox" in rows[0]:
        o = [math.hypot(float(r["ox"]), float(r["oy"])) for r in rows]
        fig, ax = plt.subplots(figsize=(8, 4.5))
        sc = ax.scatter(x, y, c=o, s=6, cmap="inferno_r")
        fig.colorbar(sc, ax=ax, label="|out-of-balance force| per node")
        ax.set_aspect("equal")
        e_r = summary["equilibrium"]["e_r"][1]
        ax.set_title("where the coupling is out of balance (sum f_y = %.3g, e_r y = %s)" % (
            summary["equilibrium"]["sum_f"][1], "%.3g" % e_r if e_r is not None else "n/a"), fontsize=9)
        fig.tight_layout()
        paths.append(prefix + "out_of_balance.png")
        fig.savefig(paths[-1], dpi=110)
    return paths


def plot_run(out_dir, prefix=None):
    summary, rows = load(out_dir)
    prefix = prefix or os.path.join(out_dir, "")
    if summary["model"]["dimension"] == 3 and rows:
        # A 3D block drawn as its top face (the largest z): the plots are plan views.
        top = max(float(r["z"]) for r in rows)
        rows = [r for r in rows if float(r["z"]) == top]
        summary = dict(summary, scene="%s, face z = %g" % (summary["scene"], top), run=summary["scene"])
    paths = plot_fracture(out_dir, summary, rows, prefix)
    if summary["model"]["dimension"] == 1:
        return plot_bar(summary, rows, prefix) + paths
    return plot_plate(summary, rows, prefix) + paths


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("out_dir")
    p.add_argument("--output", help="file prefix for the PNGs (default: inside OUT_DIR)")
    args = p.parse_args()
    if not os.path.exists(os.path.join(args.out_dir, "summary.json")):
        print("fempd_plot: no summary.json in '%s' (run fempd run ... --out DIR first)" % args.out_dir,
              file=sys.stderr)
        return 2
    for path in plot_run(args.out_dir, args.output):
        print("wrote", path)
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""The energy a growing crack dissipates per unit area, over G0 (docs/fracture.md,
"Calibrating s0 for growth").

Runs inputs/strip2d_stable_crack.yaml (stable growth at fixed grips; with --dim 3,
inputs/strip3d_stable_crack.yaml, the strip as a slab) at a spacing, reads each load
step's dissipated energy (history.csv: external work - stored energy), its new crack
area (history.csv's crack_area: the broken bonds over a straight cut's, pre-crack left
out) and the crack tip (the Exodus damage: the last node next to y = 0 as damaged as
the pre-crack's faces, as tests/app/test_fracture_growth.cpp measures it), and prints

  total R      = dissipated at the end / (G0 x (tip - pre-crack tip) x thickness)
  steady R     = the slope of dissipated against the tip (times the thickness), fitted
                 over the steps whose tip lies past two horizons from the pre-crack's
                 tip (the start-up of growth left out)
  total_R_area, steady_R_area: the same with the crack area in place of the tip's
                 advance (every broken bond counted as crack; through a slab's
                 thickness, where the tip is not one line, the measure to read)

R is what `fracture.dissipation_ratio` takes: with it, s0 from G0 is divided by
sqrt(R) and a growing crack dissipates G0 per unit area (energies scale as s0^2).

  /usr/bin/python3 benchmarks/growth_dissipation.py --dx 0.05 --ranks 2 [--dim 3] [--set key=value ...]

Needs python3-vtk9 (Debian) for the Exodus reader.
"""
import argparse
import csv
import glob
import json
import os
import subprocess
import sys

import vtk
from vtk.util.numpy_support import vtk_to_numpy

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PRECRACK_TIP = 2.0  # inputs/strip2d_stable_crack.yaml: the pre-crack runs to x = 2


SCENES = {2: "strip2d_stable_crack.yaml", 3: "strip3d_stable_crack.yaml"}
THICKNESS = {2: 1.0, 3: 1.0}  # the scenes' material.thickness (2D) and z extent (3D)


def grips(dim, half):
    """The scenes' grips with their edges (2D) or faces (3D) at y = +-half."""
    if dim == 2:
        return ("[{segment: [[0, %r], [10, %r]], u: 0, v: \"0.1 * (1 - x / 10)\"},"
                " {segment: [[0, %r], [10, %r]], u: 0, v: \"-0.1 * (1 - x / 10)\"}]" % (half, half, -half, -half))
    face = "{box: {x: [0, 10], y: [%r, %r], z: [0, 1]}, u: 0, v: \"%s0.1 * (1 - x / 10)\", w: 0}"
    return "[" + face % (half, half, "") + ", " + face % (-half, -half, "-") + "]"


def run_strip(args, out):
    half = 1.0 + args.dx / 2  # node rows at +-dx/2, so y = 0 runs between two
    sets = ["domain.spacing=%r" % args.dx, "domain.y=[%r, %r]" % (-half, half), "job.constraints=" + grips(args.dim, half)]
    sets += args.set
    fempd = os.path.join(REPO, "build", "bin", "fempd")
    mpi = "mpirun -np %d " % args.ranks if args.ranks > 1 else ""
    line = "source %s && %s%s run %s --quiet --out %s %s" % (
        os.path.join(REPO, "scripts", "mpi_env.sh"), mpi, fempd,
        os.path.join(REPO, "inputs", SCENES[args.dim]), out,
        " ".join("--set '%s'" % s for s in sets))
    subprocess.run(["bash", "-c", line], check=True)


def tips_per_step(out, dx):
    """The crack tip at every Exodus time step (one per load step), from every rank's file."""
    rows = None  # per step: (x, damage) of the nodes next to y = 0, a copy per file
    for f in sorted(glob.glob(os.path.join(out, "fempd.e*"))):
        r = vtk.vtkExodusIIReader()
        r.SetFileName(f)
        r.SetApplyDisplacements(0)  # the reference positions
        r.UpdateInformation()
        r.SetPointResultArrayStatus("damage", 1)
        steps = r.GetNumberOfTimeSteps()
        rows = rows or [[] for _ in range(steps)]
        for k in range(steps):
            r.SetTimeStep(k)
            r.Update()
            it = r.GetOutput().NewIterator()
            it.InitTraversal()
            while not it.IsDoneWithTraversal():
                block = it.GetCurrentDataObject()
                xyz = vtk_to_numpy(block.GetPoints().GetData())
                phi = vtk_to_numpy(block.GetPointData().GetArray("damage"))
                near = abs(xyz[:, 1]) < dx
                rows[k].append((xyz[near, 0].copy(), phi[near].copy()))  # the reader reuses its arrays
                it.GoToNextItem()
    tips = []
    for blocks in rows or []:
        face = max((p[x < 1.5].max(initial=0.0) for x, p in blocks), default=0.0)  # the pre-crack's faces
        tip = PRECRACK_TIP
        for x, p in blocks:
            if (p >= 0.9 * face).any():
                tip = max(tip, float(x[p >= 0.9 * face].max()))
        tips.append(tip)
    return tips


def ratios(grown, dissipated, G0, start):
    """R at the end and as the slope of dissipated against the grown area, fitted over
    the steps grown past `start` (the points fitted are returned too)."""
    total = dissipated[-1] / (G0 * grown[-1]) if grown[-1] > 0 else float("nan")
    pts = [(g, d) for g, d in zip(grown, dissipated) if g > start]
    steady = float("nan")
    if len(pts) >= 3 and pts[-1][0] > pts[0][0]:
        n = len(pts)
        mg = sum(p[0] for p in pts) / n
        md = sum(p[1] for p in pts) / n
        steady = sum((p[0] - mg) * (p[1] - md) for p in pts) / sum((p[0] - mg) ** 2 for p in pts) / G0
    return total, steady, pts


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--dx", type=float, default=0.1)
    ap.add_argument("--ranks", type=int, default=1)
    ap.add_argument("--dim", type=int, choices=(2, 3), default=2, help="the 2D strip or the 3D slab")
    ap.add_argument("--set", action="append", default=[], help="a further scene override (repeatable)")
    ap.add_argument("--out", default=None, help="output folder (default: out/growth_dissipation-DX)")
    ap.add_argument("--csv", default=None, help="append the result as a row of this CSV file")
    ap.add_argument("--label", default="", help="the row's label in --csv (the model, m)")
    ap.add_argument("--analyse-only", action="store_true", help="read the run already in --out instead of running")
    a = ap.parse_args()
    out = a.out or os.path.join(REPO, "out", "growth_dissipation-%g" % a.dx)
    if not a.analyse_only:
        run_strip(a, out)
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    G0 = summary["fracture"]["fracture_energy"]
    with open(os.path.join(out, "history.csv")) as f:
        rows = list(csv.DictReader(f))
    dissipated = [float(r["external_work"]) - float(r["stored_energy"]) for r in rows]
    tips = tips_per_step(out, a.dx)
    if len(tips) != len(rows):
        sys.exit("growth_dissipation: %d Exodus steps for %d load steps; give fracture.output_every = 1"
                 % (len(tips), len(rows)))
    delta = summary["model"]["peridynamics"]["horizon"]
    thickness = THICKNESS[a.dim]
    areas = [float(r["crack_area"]) for r in rows]
    total, steady, pts = ratios([(t - PRECRACK_TIP) * thickness for t in tips], dissipated, G0, 2 * delta * thickness)
    total_area, steady_area, _ = ratios(areas, dissipated, G0, 2 * delta * thickness)
    row = {"label": a.label, "dim": a.dim, "dx": a.dx, "m": summary["model"]["peridynamics"]["m"],
           "model": summary["model"]["peridynamics"]["model"], "sets": " ".join(a.set), "s0": summary["fracture"]["critical_stretch"],
           "dissipation_ratio": summary["fracture"].get("dissipation_ratio", 1.0), "tip_end": round(tips[-1], 6),
           "dissipated_end": dissipated[-1], "total_R": total, "steady_R": steady, "steady_points": len(pts),
           "steady_tip_from": PRECRACK_TIP + pts[0][0] / thickness if pts else "", "crack_area_end": areas[-1],
           "total_R_area": total_area, "steady_R_area": steady_area, "wall_s": summary["timing_s"]["total"]}
    print(json.dumps(row))
    if a.csv:
        new = not os.path.exists(a.csv)
        with open(a.csv, "a", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(row.keys()))
            if new:
                w.writeheader()
            w.writerow(row)


if __name__ == "__main__":
    main()

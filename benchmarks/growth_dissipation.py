#!/usr/bin/env python3
"""The energy a growing crack dissipates per unit area, over G0 (docs/fracture.md,
"Calibrating s0 for growth").

Runs inputs/strip2d_stable_crack.yaml (stable growth at fixed grips) at a spacing,
reads each load step's dissipated energy (history.csv: external work - stored energy)
and the crack tip (the Exodus damage: the last node next to y = 0 as damaged as the
pre-crack's faces, as tests/app/test_fracture.cpp measures it), and prints

  total R      = dissipated at the end / (G0 x (tip - pre-crack tip))
  steady R     = the slope of dissipated against the tip, fitted over the steps whose
                 tip lies past two horizons from the pre-crack's tip (the start-up of
                 growth left out)

R is what `fracture.dissipation_ratio` takes: with it, s0 from G0 is divided by
sqrt(R) and a growing crack dissipates G0 per unit area (energies scale as s0^2).

  /usr/bin/python3 benchmarks/growth_dissipation.py --dx 0.05 --ranks 2 [--set key=value ...]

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


def run_strip(args, out):
    half = 1.0 + args.dx / 2  # node rows at +-dx/2, so y = 0 runs between two
    grips = ("[{segment: [[0, %r], [10, %r]], u: 0, v: \"0.1 * (1 - x / 10)\"},"
             " {segment: [[0, %r], [10, %r]], u: 0, v: \"-0.1 * (1 - x / 10)\"}]" % (half, half, -half, -half))
    sets = ["domain.spacing=%r" % args.dx, "domain.y=[%r, %r]" % (-half, half), "job.constraints=" + grips]
    sets += args.set
    fempd = os.path.join(REPO, "build", "bin", "fempd")
    mpi = "mpirun -np %d " % args.ranks if args.ranks > 1 else ""
    line = "source %s && %s%s run %s --quiet --out %s %s" % (
        os.path.join(REPO, "scripts", "mpi_env.sh"), mpi, fempd,
        os.path.join(REPO, "inputs", "strip2d_stable_crack.yaml"), out,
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


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--dx", type=float, default=0.1)
    ap.add_argument("--ranks", type=int, default=1)
    ap.add_argument("--set", action="append", default=[], help="a further scene override (repeatable)")
    ap.add_argument("--out", default=None, help="output folder (default: out/growth_dissipation-DX)")
    ap.add_argument("--csv", default=None, help="append the result as a row of this CSV file")
    ap.add_argument("--label", default="", help="the row's label in --csv (the model, m)")
    a = ap.parse_args()
    out = a.out or os.path.join(REPO, "out", "growth_dissipation-%g" % a.dx)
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
    pts = [(t, d) for t, d in zip(tips, dissipated) if t > PRECRACK_TIP + 2 * delta]
    total = dissipated[-1] / (G0 * (tips[-1] - PRECRACK_TIP)) if tips[-1] > PRECRACK_TIP else float("nan")
    steady = float("nan")
    if len(pts) >= 3 and pts[-1][0] > pts[0][0]:
        n = len(pts)
        mt = sum(p[0] for p in pts) / n
        md = sum(p[1] for p in pts) / n
        steady = sum((p[0] - mt) * (p[1] - md) for p in pts) / sum((p[0] - mt) ** 2 for p in pts) / G0
    row = {"label": a.label, "dx": a.dx, "m": summary["model"]["peridynamics"]["m"],
           "model": summary["model"]["peridynamics"]["model"], "sets": " ".join(a.set), "s0": summary["fracture"]["critical_stretch"],
           "dissipation_ratio": summary["fracture"].get("dissipation_ratio", 1.0), "tip_end": round(tips[-1], 6),
           "dissipated_end": dissipated[-1], "total_R": total, "steady_R": steady, "steady_points": len(pts),
           "steady_tip_from": pts[0][0] if pts else "", "wall_s": summary["timing_s"]["total"]}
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

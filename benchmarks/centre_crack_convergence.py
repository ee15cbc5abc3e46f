#!/usr/bin/python3
"""The centre-cracked plate's peak against fracture mechanics as the grid is refined
(issue #13, verification 1; docs/fracture.md, "Calibrating s0 for growth").

inputs/plate2d_fracture.yaml, the coupled model, whole runs to complete failure on 2 ranks
(benchmarks/fracture_cost_study.py's one_run: node rows half a spacing off the crack line,
the PD band of its table), at each spacing and each calibration of s0: `classical`
(fracture.dissipation_ratio absent) and `growth` (fracture.dissipation_ratio = R). The load
steps are finer than the scene's (`--load-steps`, default 120: 0.8 % of the peak load each)
so that the peak is resolved below the 5 % the issue asks for.
-> benchmarks/results/centre_crack_convergence.csv (docs/benchmarks.md).
Usage: benchmarks/centre_crack_convergence.py [--spacings 0.2,0.1,0.05,0.025] [--ratio 1.45|measured]
       [--calibrations classical,growth] [--load-steps 120] [--pd-model bond|lps] [--nu NU]
       [--plane stress|strain] [--m M] [--append] [--out CSV]
"""
import argparse
import csv
import math
import os

from fracture_cost_study import LEFM, ROOT, one_run  # benchmarks/fracture_cost_study.py
from sweep import write_csv  # benchmarks/sweep.py


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--fempd", default=os.path.join(ROOT, "build", "bin", "fempd"))
    ap.add_argument("--spacings", default="0.2,0.1,0.05,0.025")
    ap.add_argument("--ratio", default="1.45", help="R for the growth calibration: a number, or `measured` (the "
                    "lattice's own, src/scene/measured_dissipation.cpp)")
    ap.add_argument("--calibrations", default="classical,growth")
    ap.add_argument("--load-steps", type=int, default=120)
    ap.add_argument("--pd-model", default="bond", help="the scene's pd_model: bond (nu = 1/3) or lps (nu = 0.2)")
    ap.add_argument("--nu", default=None, help="with lps: another Poisson ratio (material.nu)")
    ap.add_argument("--plane", default="stress", choices=("stress", "strain"), help="material.plane (LEFM's "
                    "load in plane strain: E / (1 - nu^2) for E)")
    ap.add_argument("--m", default=None, help="another horizon ratio (peridynamics.m)")
    ap.add_argument("--append", action="store_true", help="keep the rows already in --out")
    ap.add_argument("--out", default=os.path.join(ROOT, "benchmarks", "results", "centre_crack_convergence.csv"))
    args = ap.parse_args()
    rows = []
    if args.append and os.path.exists(args.out):
        with open(args.out) as fh:
            rows = list(csv.DictReader(fh))
    nu = float(args.nu) if args.nu is not None else (0.2 if args.pd_model == "lps" else 1 / 3)
    lefm = LEFM / math.sqrt(1 - nu * nu) if args.plane == "strain" else LEFM
    label = args.pd_model + ("" if args.nu is None else ", nu = %s" % args.nu)
    label += "" if args.plane == "stress" else ", plane strain"
    label += "" if args.m is None else ", m = %s" % args.m
    for dx in [float(v) for v in args.spacings.split(",")]:
        for cal in args.calibrations.split(","):
            extra = ["fracture.load_steps=%d" % args.load_steps, "parameters.pd_model=" + args.pd_model]
            if args.nu is not None:
                extra.append("material.nu=" + args.nu)
            if args.plane == "strain":
                extra.append("material.plane=strain")
            if args.m is not None:
                extra.append("peridynamics.m=" + args.m)
            if cal == "growth":
                extra.append("fracture.dissipation_ratio=" + args.ratio)
            r = one_run(args.fempd, dx, "coupled", extra, lefm)
            r["calibration"] = cal
            r["pd_model"] = label
            print(r, flush=True)
            rows.append(r)
            write_csv(args.out, rows)  # after every run: a long study keeps what it has


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""Crack growth: the coupled model against PD everywhere (issue #13, "Speed").

inputs/plate2d_fracture.yaml, the centre-cracked plate, whole runs to complete failure on
2 ranks, at each spacing: the coupled model (PD band |y| <= w, quadrilaterals
elsewhere), the same with coarse elements away from the band (`coarse`:
regions.fem_coarsening = --coarsening, src/model/fem_coarsening.hpp) and PD everywhere
(`parameters.model=pd`), alternating, `--repeats` runs each.
The node rows stay half a spacing off the crack line (y edges at +-(5 + dx/2)), the band
as tests/app/test_fracture.cpp's refinement rows (w = 0.55 at dx = 0.1, 0.525 at 0.05).
Per run: wall time (summary.json timing_s.total) and its phases, the peak resident memory
(the larger rank's), the peak grip force against LEFM, broken bonds, breaking rounds, GMRES
iterations and preconditioner setups (history.csv sums).
-> benchmarks/results/fracture_cost.csv (docs/benchmarks.md, "Crack growth: coupled
against PD everywhere").
Usage: benchmarks/fracture_cost_study.py [--spacings 0.1,0.05] [--repeats 3,1] [--coarsening 4] [--fempd BIN]
(--repeats: runs of each model per spacing, in the order of --spacings)
"""
import argparse
import math
import os
import statistics

from sweep import fracture_run, write_csv  # benchmarks/sweep.py

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCENE = os.path.join(ROOT, "inputs", "plate2d_fracture.yaml")
BAND = {0.1: 0.55, 0.05: 0.525, 0.2: 0.8, 0.025: 0.5125}
# LEFM, Feddersen's finite-width factor: sigma_c W with E = 1, G0 = 1e-3, a = 2, W = 10.
LEFM = math.sqrt(1e-3 / (math.pi * 2 / math.cos(math.pi * 2 / 10))) * 10


def growth_bracket(hist):
    """Growth starts between the last load step with no broken bond and the elastic
    load of the first step with one (the last load scaled by the load factors)."""
    for i, r in enumerate(hist):
        if int(r["broken_step"]) > 0 and i > 0:
            last = hist[i - 1]
            lo = float(last["load_measure"])
            return [lo, lo * float(r["load_factor"]) / float(last["load_factor"])]
    return None


def one_run(fempd, dx, model, extra=(), lefm=LEFM):
    """One whole run on 2 ranks; `extra`: further --set overrides. `coarse` is the
    coupled model with the extra overrides (regions.fem_coarsening). `lefm`: the peak
    load LEFM gives the scene as run (plane strain: LEFM / sqrt(1 - nu^2))."""
    h = 5 + dx / 2
    w = BAND.get(dx, 0.55)
    sets = ["domain.spacing=%g" % dx, "domain.y=[-%g, %g]" % (h, h),
            "job.constraints=[{segment: [[-5, %g], [5, %g]], v: 0.3}, {segment: [[-5, -%g], [5, -%g]], v: 0}, "
            "{point: [0, -%g], u: 0}]" % (h, h, h, h, h),
            "parameters.model=%s" % ("coupled" if model == "coarse" else model), "output.vtu=false", "output.exodus=false", "output.csv=false"]
    if model != "pd":  # the pd variant sets regions.pd: all
        sets.append("regions.pd=[{x: [-5, 5], y: [-%g, %g]}]" % (w, w))
    sets += list(extra)
    s, hist = fracture_run(fempd, SCENE, sets)
    t = s["timing_s"]
    fr = s["fracture"]
    coarse = s["model"].get("fem_coarsening")
    return {"dx": dx, "model": model, "dofs": s["model"]["dofs"], "pd_nodes": s["model"]["pd_nodes"],
            "solved_dofs": coarse["solved_dofs"] if coarse else s["model"]["dofs"],
            "solved_nnz": coarse["solved_nnz"] if coarse else s["model"]["nnz"],
            "nnz": s["model"]["nnz"], "wall_s": t["total"], "assembly_s": t["assembly"], "solve_s": t["solve"],
            "peak_rss_mb": max(s["memory"]["peak_rss_mb"]), "peak_load": fr["peak_load"],
            "peak_over_lefm": fr["peak_load"] / lefm, "peak_step": fr["peak_step"], "steps": fr["steps"],
            "broken_bonds": fr["broken_bonds"], "rounds": sum(int(r["rounds"]) for r in hist),
            "iterations": sum(int(r["iterations"]) for r in hist), "setups": sum(int(r["setups"]) for r in hist),
            "stop": fr["stop"], "growth_bracket": growth_bracket(hist),
            "dissipation_ratio": fr.get("dissipation_ratio", 1.0), "dissipated": fr["dissipated_energy"]}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--fempd", default=os.path.join(ROOT, "build", "bin", "fempd"))
    ap.add_argument("--spacings", default="0.1,0.05")
    ap.add_argument("--repeats", default="3,1")
    ap.add_argument("--coarsening", type=int, default=4, help="regions.fem_coarsening of the coarse model")
    ap.add_argument("--out", default=os.path.join(ROOT, "benchmarks", "results", "fracture_cost.csv"))
    args = ap.parse_args()
    rows = []
    spacings = [float(v) for v in args.spacings.split(",")]
    repeats = [int(v) for v in args.repeats.split(",")]
    repeats += [repeats[-1]] * (len(spacings) - len(repeats))
    for dx, n in zip(spacings, repeats):
        models = ("coupled", "coarse", "pd")
        runs = {m: [] for m in models}
        for _ in range(n):
            for model in models:
                extra = ["regions.fem_coarsening=%d" % args.coarsening] if model == "coarse" else []
                runs[model].append(one_run(args.fempd, dx, model, extra))
                print(runs[model][-1], flush=True)
        for model in models:
            r = dict(runs[model][0])
            for k in ("wall_s", "assembly_s", "solve_s", "peak_rss_mb"):
                r[k] = statistics.median(x[k] for x in runs[model])
            r["repeats"] = n
            rows.append(r)
    write_csv(args.out, rows)


if __name__ == "__main__":
    main()

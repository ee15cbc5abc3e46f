#!/usr/bin/python3
"""Loose re-solves between breaking rounds (fracture.round_tolerance, issue #13) on whole runs.

Each fracture scene runs twice on 2 ranks, alternating: with every solve at the solver's
tolerance (`--set fracture.round_tolerance=1e-10`, the scenes' solver.tolerance) and with
the default round tolerance (1e-7), which solves a step's re-solves loosely and continues
them to 1e-10 before a decision they cannot take and at every step's end
(src/results/fracture_result.hpp). Per pair: wall time (summary.json timing_s.total), GMRES
iterations and rounds (history.csv sums), the loose run's re-solves, continuations, largest
measured change of a bond's s / s0 and final decision margin (summary.json fracture), the
peaks, and whether every step broke the same bonds in the same rounds.
-> benchmarks/results/round_tolerance.csv (docs/benchmarks.md, "Loose re-solves on whole
runs"; docs/fracture.md, "Re-solves").
Usage: benchmarks/round_tolerance_study.py [--cases plate,plate_fine,...] [--fempd BIN]
"""
import argparse
import os

from sweep import fracture_run, write_csv  # benchmarks/sweep.py

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def plate_at(dx, band):
    """inputs/plate2d_fracture.yaml at spacing dx, node rows half a spacing off the crack
    line, the PD band |y| <= band (as benchmarks/fracture_cost_study.py)."""
    h = 5 + dx / 2
    return ["domain.spacing=%g" % dx, "domain.y=[-%g, %g]" % (h, h), "regions.pd=[{x: [-5, 5], y: [-%g, %g]}]" % (band, band),
            "job.constraints=[{segment: [[-5, %g], [5, %g]], v: 0.3}, {segment: [[-5, -%g], [5, -%g]], v: 0}, "
            "{point: [0, -%g], u: 0}]" % (h, h, h, h, h)]


PLATE = "inputs/plate2d_fracture.yaml"
CASES = {
    "plate": (PLATE, []),
    "plate_fine": (PLATE, plate_at(0.05, 0.525)),
    "plate_dx02": (PLATE, plate_at(0.2, 0.8)),  # the tests' plate (a ctest smoke run); not in the default list
    "plate_lps": (PLATE, ["parameters.pd_model=lps"]),
    "plate_grow": (PLATE, ["parameters.model=grow"]),
    "plate_coarse": (PLATE, ["parameters.model=coarse"]),
    "lpanel": ("inputs/lpanel2d_winkler.yaml", []),
    "slab3d": ("inputs/slab3d_fracture.yaml", []),
}


def one_run(fempd, scene, sets):
    return fracture_run(fempd, scene, sets + ["output.vtu=false", "output.exodus=false", "output.csv=false"])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--fempd", default=os.path.join(ROOT, "build", "bin", "fempd"))
    ap.add_argument("--cases", default=",".join(c for c in CASES if c != "plate_dx02"))
    ap.add_argument("--out", default=os.path.join(ROOT, "benchmarks", "results", "round_tolerance.csv"))
    args = ap.parse_args()
    rows = []
    for name in args.cases.split(","):
        scene, sets = CASES[name]
        tight, th = one_run(args.fempd, scene, sets + ["fracture.round_tolerance=1e-10"])
        loose, lh = one_run(args.fempd, scene, sets)
        tf, lf = tight["fracture"], loose["fracture"]
        same = len(th) == len(lh) and all(a["broken_total"] == b["broken_total"] and a["rounds"] == b["rounds"]
                                          for a, b in zip(th, lh))
        row = {"case": name, "dofs": loose["model"]["dofs"], "steps": len(lh),
               "rounds": sum(int(r["rounds"]) for r in lh), "broken_bonds": lf["broken_bonds"],
               "tight_s": tight["timing_s"]["total"], "loose_s": loose["timing_s"]["total"],
               "tight_iterations": sum(int(r["iterations"]) for r in th),
               "loose_iterations": sum(int(r["iterations"]) for r in lh),
               "round_tolerance": lf["round_tolerance"], "loose_resolves": lf["loose_resolves"],
               "continuations": lf["tightened_solves"], "largest_change": lf["round_stretch_error"],
               "margin": lf["round_decision_margin"], "dropped_step": lf["round_tolerance_dropped_step"],
               "tight_peak": tf["peak_load"], "loose_peak": lf["peak_load"], "same_path": same}
        row["time_ratio"] = row["loose_s"] / row["tight_s"]
        print(row, flush=True)
        rows.append(row)
    write_csv(args.out, rows)


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""One row of benchmarks/results/softening.csv from a finished fempd fracture run
(benchmarks/run_softening.sh): the peak and where it came, the load at a given
displacement of the load point, the energy, and the Newton solver's counts.

  softening_row.py OUT_DIR CSV LABEL SECONDS GRIP [AT]

GRIP is the prescribed displacement at load factor 1 (the history's load_measure is
the grip force; displacement = factor x GRIP); AT the displacement at which the load
is read (default: none). Under dissipation control (fracture.softening.control) the
row also gives its steps, halvings and held steps (benchmarks/run_dissipation_control.sh)."""
import csv
import json
import os
import sys


def main():
    out, path, label, seconds, grip = sys.argv[1:6]
    at = float(sys.argv[6]) if len(sys.argv) > 6 else None
    grip = float(grip)
    summary = json.load(open(os.path.join(out, "summary.json")))
    fr = summary["fracture"]
    rows = list(csv.DictReader(open(os.path.join(out, "history.csv"))))
    peak = max(rows, key=lambda r: float(r["load_measure"]))
    load_at = ""
    if at is not None:
        for r in rows:
            if float(r["load_factor"]) * grip >= at - 1e-12:
                load_at = float(r["load_measure"])
                break
    g0 = fr["fracture_energy"]
    soft = fr["softening"] or {}
    control = soft.get("control") or {}
    row = {
        "label": label,
        "nodes": summary["model"]["nodes"],
        "pd_nodes": summary["model"]["pd_nodes"],
        "peak": float(peak["load_measure"]),
        "peak_at": float(peak["load_factor"]) * grip,
        "load_at": load_at,
        "at": at if at is not None else "",
        "steps": fr["steps"],
        "stop": fr["stop"],
        "dissipated": fr["dissipated_energy"],
        "new_crack_area": fr["new_crack_area"],
        "dissipated_over_G0_area": fr["dissipated_energy"] / (g0 * fr["new_crack_area"])
        if g0 and fr["new_crack_area"] else "",
        "newton_iterations": soft.get("newton_iterations", ""),
        "bisections": soft.get("bisections", ""),
        "relaxed_steps": soft.get("relaxed_steps", ""),
        "relaxation_rounds": soft.get("relaxation_rounds", ""),
        "dissipation_step": control.get("dissipation", ""),
        "dissipation_steps": control.get("steps", ""),
        "halvings": control.get("halvings", ""),
        "held_steps": control.get("held_load_steps", ""),
        "gmres_iterations": sum(int(r["iterations"]) for r in rows),
        "seconds": float(seconds),
    }
    fresh = not os.path.exists(path)
    with open(path, "a", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(row))
        if fresh:
            w.writeheader()
        w.writerow(row)
    print(", ".join(f"{k} {v}" for k, v in row.items()))


if __name__ == "__main__":
    main()

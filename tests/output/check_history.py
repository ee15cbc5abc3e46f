#!/usr/bin/env python3
"""Checks a crack-growth run's history.csv against its summary.json.

Usage: check_history.py OUT_DIR RANKS

history.csv holds one row per load step with the columns of docs/fracture.md; as
many rows as summary.json's fracture.steps; the largest load_measure in the step
and with the value summary.json names as the peak; the load factors increasing;
broken_total the running sum of broken_step; external work never below the stored
energy; crack_area zero until a bond breaks under load, then positive and never
falling, ending at summary.json's new_crack_area. The Exodus files
(vtkExodusIIReader, one per rank) hold one time step per load step
(fracture.output_every = 1), at the load factors, with a nodal variable 'damage'
that never falls from one step to the next at any node and ends at summary.json's
largest damage. Exit 0 and 'history-ok' on success.
"""
import csv
import json
import os
import sys


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


def check_exodus(out, ranks, factors, max_damage):
    import vtk

    from fempd_output import blocks, exodus_names, open_exodus
    top = 0.0
    for name in exodus_names(ranks):
        reader = open_exodus(out, name)
        n = reader.GetNumberOfTimeSteps()
        if n != len(factors):
            fail(f"{name}: {n} time steps for {len(factors)} load steps")
        times = list(reader.GetOutputInformation(0).Get(vtk.vtkStreamingDemandDrivenPipeline.TIME_STEPS()))
        if any(abs(t - f) > 1e-12 for t, f in zip(times, factors)):
            fail(f"{name}: times {times[:3]}... against load factors {factors[:3]}...")
        previous = None
        for step in range(n):
            reader.SetTimeStep(step)
            reader.Update()
            phis = []
            for _, block in blocks(reader.GetOutput()):
                arr = block.GetPointData().GetArray("damage")
                if arr is None:
                    fail(f"{name}: no damage at step {step}")
                phis.append([arr.GetTuple1(k) for k in range(arr.GetNumberOfTuples())])
            if previous is not None:
                for a, b in zip(previous, phis):
                    if any(y < x - 1e-15 for x, y in zip(a, b)):
                        fail(f"{name}: damage falls at step {step}")
            previous = phis
        top = max(top, max(max(p) for p in previous))
    if top != max_damage:
        fail(f"last Exodus step's largest damage {top}, summary.json says {max_damage}")


def main():
    out = sys.argv[1]
    with open(os.path.join(out, "history.csv")) as f:
        rows = list(csv.DictReader(f))
    frac = json.load(open(os.path.join(out, "summary.json")))["fracture"]
    expected = ["step", "load_factor", "rounds", "broken_step", "broken_total", "load_x", "load_y", "reaction_x",
                "reaction_y", "load_measure", "imbalance_x", "imbalance_y", "stored_energy", "external_work", "energy_rise",
                "iterations", "setups", "seconds", "pd_nodes", "crack_area"]
    if not rows or list(rows[0].keys()) != expected:
        fail(f"columns {list(rows[0].keys()) if rows else None}")
    if len(rows) != frac["steps"]:
        fail(f"{len(rows)} rows, summary.json says {frac['steps']} steps")
    peak = max(rows, key=lambda r: float(r["load_measure"]))
    if int(peak["step"]) != frac["peak_step"] or float(peak["load_measure"]) != frac["peak_load"]:
        fail(f"peak at step {peak['step']} ({peak['load_measure']}), summary.json: {frac['peak_step']} ({frac['peak_load']})")
    total = 0
    for k, r in enumerate(rows):
        total += int(r["broken_step"])
        if int(r["step"]) != k + 1 or int(r["broken_total"]) != total:
            fail(f"row {k}: step {r['step']}, broken_total {r['broken_total']} against {total}")
        if k and not float(r["load_factor"]) > float(rows[k - 1]["load_factor"]):
            fail(f"row {k}: load factor does not increase")
        if float(r["external_work"]) < float(r["stored_energy"]) * (1 - 1e-9):
            fail(f"row {k}: external work below the stored energy")
        area = float(r["crack_area"])
        if (area > 0) != (total > 0) or (k and area < float(rows[k - 1]["crack_area"])):
            fail(f"row {k}: crack_area {area} with {total} bonds broken (the row before: "
                 f"{rows[k - 1]['crack_area'] if k else None})")
    if rows and float(rows[-1]["crack_area"]) != frac["new_crack_area"]:
        fail(f"last crack_area {rows[-1]['crack_area']}, summary.json's new_crack_area {frac['new_crack_area']}")
    check_exodus(out, int(sys.argv[2]), [float(r["load_factor"]) for r in rows], frac["max_damage"])
    print("history-ok")


if __name__ == "__main__":
    main()

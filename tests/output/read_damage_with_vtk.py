#!/usr/bin/env python3
"""Opens a run of inputs/plate2d_precrack.yaml with VTK's readers and checks its damage.

Usage: read_damage_with_vtk.py OUT_DIR RANKS

The crack is the segment (-1, 0) - (1, 0); the horizon 0.3 and HHB families
(reach below (m + 1/2) dx = 0.35). Checked on fempd.pvtu (vtkXMLPUnstructuredGridReader)
and on the Exodus files (vtkExodusIIReader):
  - the point array 'damage' (Exodus: the nodal variable) equals nodes.csv's
    column bit for bit at every node;
  - damage is positive at the nodes of the two rows facing the crack along its
    length, zero at every node farther than the family's reach from the segment
    and at every FEM node, and never above summary.json's model.cracks.max_damage,
    which some node reaches.
Exit 0 and 'damage-read-ok' on success.
"""
import csv
import json
import math
import os
import sys

import vtk

from fempd_output import blocks, exodus_names, open_exodus

CRACK = ((-1.0, 0.0), (1.0, 0.0))
REACH = 0.35


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


def distance_to_crack(x, y):
    (x0, y0), (x1, y1) = CRACK
    ex, ey = x1 - x0, y1 - y0
    t = max(0.0, min(1.0, ((x - x0) * ex + (y - y0) * ey) / (ex * ex + ey * ey)))
    return math.hypot(x - x0 - t * ex, y - y0 - t * ey)


def key(x, y):
    return (round(x, 6), round(y, 6))


def check_point(x, y, phi, region, rows, max_damage, what):
    row = rows.get(key(x, y))
    if row is None:
        fail(f"{what}: node ({x}, {y}) not in nodes.csv")
    if phi != float(row["damage"]):
        fail(f"{what}: damage {phi!r} at ({x}, {y}) differs from nodes.csv {row['damage']}")
    d = distance_to_crack(x, y)
    if phi > 0 and (d > REACH or region == 0):
        fail(f"{what}: damage {phi} at ({x}, {y}), {d:.3f} from the crack (region {region})")
    if abs(y) < 0.06 and abs(x) < 0.95 and not phi > 0:
        fail(f"{what}: no damage at ({x}, {y}), facing the crack")
    if phi > max_damage:
        fail(f"{what}: damage {phi} above max_damage {max_damage}")


def main():
    out, ranks = sys.argv[1], int(sys.argv[2])
    with open(os.path.join(out, "nodes.csv")) as f:
        rows = {key(float(r["x"]), float(r["y"])): r for r in csv.DictReader(f)}
    max_damage = json.load(open(os.path.join(out, "summary.json")))["model"]["cracks"]["max_damage"]

    reader = vtk.vtkXMLPUnstructuredGridReader()
    reader.SetFileName(os.path.join(out, "fempd.pvtu"))
    reader.Update()
    ds = reader.GetOutput()
    phi, region = ds.GetPointData().GetArray("damage"), ds.GetPointData().GetArray("region")
    if phi is None:
        fail("fempd.pvtu has no point array 'damage'")
    top = 0.0
    for k in range(ds.GetNumberOfPoints()):
        x, y, _ = ds.GetPoint(k)
        check_point(x, y, phi.GetTuple1(k), region.GetTuple1(k), rows, max_damage, "fempd.pvtu")
        top = max(top, phi.GetTuple1(k))
    if top != max_damage or not top > 0:
        fail(f"largest damage in the VTU {top}, summary.json says {max_damage}")

    seen = 0
    for name in exodus_names(ranks):
        ex = open_exodus(out, name)
        ex.Update()
        for _, block in blocks(ex.GetOutput()):
            pd = block.GetPointData()
            arr, reg = pd.GetArray("damage"), pd.GetArray("region")
            if arr is None:
                fail(f"{name}: no nodal variable 'damage'")
            for k in range(block.GetNumberOfPoints()):
                x, y, _ = block.GetPoint(k)
                check_point(x, y, arr.GetTuple1(k), reg.GetTuple1(k), rows, max_damage, name)
                seen += 1
    if seen < len(rows):
        fail(f"Exodus: {seen} node records for {len(rows)} nodes")
    print("damage-read-ok")


if __name__ == "__main__":
    main()

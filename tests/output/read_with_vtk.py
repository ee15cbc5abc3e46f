#!/usr/bin/env python3
"""Opens a run's output with VTK's own readers (python3-vtk9, Debian) and checks it.

Usage: read_with_vtk.py OUT_DIR RANKS [cutout]

OUT_DIR holds a run of inputs/plate2d_patch.yaml (the linear field, imposed), so
every node's displacement is known without fempd: u = 1e-3 (x + 0.5 y),
v = 1e-3 (0.3 x - y). Checked, for the Exodus files (vtkExodusIIReader, one per
rank) and for the VTU pieces (vtkXMLPUnstructuredGridReader on fempd.pvtu):
  - the files name RANKS pieces; together, with duplicates (Exodus: the nodal
    variable 'duplicate'; VTU: vtkGhostType) left out, they hold every node of the
    41 x 21 grid exactly once (by global id / by coordinates);
  - the cells cover the 40 x 20 grid cells once, with 12 x 8 of them all-PD; with
    `cutout` (the run had domain.cutouts=[{x: [15, 20], y: [0, 5]}]) the 10 x 10
    cells of the cut-out are left out; its 10 x 10 removed nodes stay in the VTU
    pieces (the numbering is the grid's) and, in no cell, out of what VTK reads from Exodus;
  - displacement and region agree with the analytic field and the PD box
    x in [7, 13], y in [3, 7] at every node, and with nodes.csv bit for bit.
Exit 0 and 'vtk-read-ok' on success.
"""
import csv
import math
import os
import sys

from fempd_output import blocks, exodus_names, open_exodus, open_pvtu

NX, NY, DX = 41, 21, 0.5
A = 1e-3
CUT = 0  # cells of the cut-out, when the run had one (main)
REMOVED = 0  # its nodes that no cell holds: VTK's Exodus reader leaves those out


def analytic(x, y):
    return A * (x + 0.5 * y), A * (0.3 * x - y)


def in_pd_box(x, y):
    return 7 - 1e-9 <= x <= 13 + 1e-9 and 3 - 1e-9 <= y <= 7 + 1e-9


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


def node_of(x, y):
    i, j = round(x / DX), round(y / DX)
    if abs(i * DX - x) > 1e-12 or abs(j * DX - y) > 1e-12:
        fail(f"point ({x}, {y}) is not a grid node")
    return i + NX * j


def read_csv(path):
    rows = {}
    with open(path) as f:
        for r in csv.DictReader(f):
            rows[int(r["node"])] = (float(r["u"]), float(r["v"]))
    return rows


def check_node(gid, x, y, u, v, region, csv_rows, what):
    eu, ev = analytic(x, y)
    scale = A * 30
    if abs(u - eu) > 1e-14 * scale or abs(v - ev) > 1e-14 * scale:
        fail(f"{what}: node {gid} at ({x}, {y}): displacement ({u}, {v}), expected ({eu}, {ev})")
    if (u, v) != csv_rows[gid]:
        fail(f"{what}: node {gid}: ({u!r}, {v!r}) differs from nodes.csv {csv_rows[gid]!r}")
    if bool(region) != in_pd_box(x, y):
        fail(f"{what}: node {gid} at ({x}, {y}) has region {region}")


def check_exodus(out, ranks, csv_rows):
    names = exodus_names(ranks)
    seen, cells = {}, {"fem_elements": 0, "pd_cells": 0}
    for name in names:
        path = os.path.join(out, name)
        if not os.path.exists(path):
            fail(f"missing {path}")
        reader = open_exodus(out, name)
        if reader.GetNumberOfTimeSteps() != 1:
            fail(f"{name}: {reader.GetNumberOfTimeSteps()} time steps, expected 1")
        reader.GenerateGlobalNodeIdArrayOn()
        reader.Update()
        for block, ds in blocks(reader.GetOutput()):
            cells[block] += ds.GetNumberOfCells()
            pd = ds.GetPointData()
            disp, region, dup, gids = (pd.GetArray(n) for n in ("displacement_", "region", "duplicate", "GlobalNodeId"))
            if None in (disp, region, dup, gids):
                fail(f"{name}/{block}: missing point arrays")
            for k in range(ds.GetNumberOfPoints()):
                gid = int(gids.GetTuple1(k)) - 1
                x, y, _ = ds.GetPoint(k)
                if node_of(x, y) != gid:
                    fail(f"{name}: global id {gid} at ({x}, {y})")
                if dup.GetTuple1(k) == 0:
                    if seen.setdefault(gid, name) != name:
                        fail(f"node {gid} is owned by {seen[gid]} and {name}")
                u, v, _ = disp.GetTuple3(k)
                check_node(gid, x, y, u, v, region.GetTuple1(k), csv_rows, name)
    if len(seen) != NX * NY - REMOVED:
        fail(f"Exodus: {len(seen)} owned nodes, expected {NX * NY - REMOVED}")
    if cells != {"fem_elements": (NX - 1) * (NY - 1) - CUT - 12 * 8, "pd_cells": 12 * 8}:
        fail(f"Exodus cells {cells}")


def check_vtu(out, ranks, csv_rows):
    ds, ghost = open_pvtu(out, ranks, fail)
    pd = ds.GetPointData()
    disp, region = pd.GetArray("displacement"), pd.GetArray("region")
    seen = set()
    for k in range(ds.GetNumberOfPoints()):
        x, y, _ = ds.GetPoint(k)
        gid = node_of(x, y)
        u, v, w = disp.GetTuple3(k)
        check_node(gid, x, y, u, v, region.GetTuple1(k), csv_rows, "fempd.pvtu")
        if ghost.GetTuple1(k) == 0:
            if gid in seen:
                fail(f"fempd.pvtu: node {gid} appears twice without a ghost mark")
            seen.add(gid)
    if len(seen) != NX * NY:
        fail(f"fempd.pvtu: {len(seen)} unmarked nodes, expected {NX * NY}")
    fem = ds.GetCellData().GetArray("fem_element")
    all_pd = sum(1 for c in range(ds.GetNumberOfCells()) if fem.GetTuple1(c) == 0)
    if ds.GetNumberOfCells() != (NX - 1) * (NY - 1) - CUT or all_pd != 12 * 8:
        fail(f"fempd.pvtu: {ds.GetNumberOfCells()} cells, {all_pd} all-PD")


def main():
    global CUT, REMOVED
    out, ranks = sys.argv[1], int(sys.argv[2])
    if len(sys.argv) > 3 and sys.argv[3] == "cutout":
        CUT = REMOVED = 10 * 10  # x in 15.5..20, y in 0..4.5
    csv_rows = read_csv(os.path.join(out, "nodes.csv"))
    check_exodus(out, ranks, csv_rows)
    check_vtu(out, ranks, csv_rows)
    print("vtk-read-ok")


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Opens a 3D run's output with VTK's own readers (python3-vtk9, Debian) and checks it.

Usage: read_cube_with_vtk.py OUT_DIR RANKS [cutout]

OUT_DIR holds a run of inputs/cube3d_patch.yaml (the linear field, coupled), so every
node's displacement is known without fempd. Checked, for the Exodus files
(vtkExodusIIReader, one per rank) and for the VTU pieces (vtkXMLPUnstructuredGridReader
on fempd.pvtu):
  - the files name RANKS pieces; together, duplicates left out, they hold every node of
    the 17 x 17 x 17 grid exactly once;
  - the cells are hexahedra covering the 16^3 grid cells once, 8^3 of them all-PD, each
    of volume dx^3 (vtkMeshQuality: a node order other than VTK's would give a
    negative or different volume) and together the cube's 8;
  - with `cutout` (the run had domain.cutouts=[{x: [1.5, 2], y: [0, 2], z: [0, 0.5]}])
    the 4 x 16 x 4 cells of the cut-out are left out; its 4 x 17 x 4 removed nodes stay
    in the VTU pieces (the numbering is the grid's) and, in no cell, out of what VTK
    reads from Exodus;
  - displacement and region agree with the analytic field and the PD box
    [0.5, 1.5]^3 at every node, and with nodes.csv bit for bit.
Exit 0 and 'vtk-cube-ok' on success.
"""
import csv
import os
import sys

import vtk

from fempd_output import blocks, exodus_names, open_exodus, open_pvtu

N, DX, A = 17, 0.125, 1e-3
CELLS, PD_CELLS = 16 ** 3, 8 ** 3
REMOVED = 0  # nodes no cell holds, with `cutout`: VTK's Exodus reader leaves those out


def analytic(x, y, z):
    return (A * (x + 0.5 * y - 0.2 * z), A * (0.3 * x - y + 0.4 * z), A * (0.1 * x + 0.2 * y + 0.7 * z))


def in_pd_box(x, y, z):
    return all(0.5 - 1e-9 <= c <= 1.5 + 1e-9 for c in (x, y, z))


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


def node_of(x, y, z):
    idx = [round(c / DX) for c in (x, y, z)]
    if any(abs(i * DX - c) > 1e-12 for i, c in zip(idx, (x, y, z))):
        fail(f"point ({x}, {y}, {z}) is not a grid node")
    return idx[0] + N * (idx[1] + N * idx[2])


def read_csv(path):
    with open(path) as f:
        return {int(r["node"]): (float(r["u"]), float(r["v"]), float(r["w"])) for r in csv.DictReader(f)}


def check_node(gid, p, u, region, csv_rows, what):
    want = analytic(*p)
    if any(abs(a - b) > 1e-14 * A * 10 for a, b in zip(u, want)):
        fail(f"{what}: node {gid} at {p}: displacement {u}, expected {want}")
    if tuple(u) != csv_rows[gid]:
        fail(f"{what}: node {gid}: {u!r} differs from nodes.csv {csv_rows[gid]!r}")
    if bool(region) != in_pd_box(*p):
        fail(f"{what}: node {gid} at {p} has region {region}")


def check_hexahedra(ds, what):
    """Every cell a hexahedron of volume dx^3; returns their count."""
    for c in range(ds.GetNumberOfCells()):
        if ds.GetCellType(c) != vtk.VTK_HEXAHEDRON:
            fail(f"{what}: cell {c} has VTK type {ds.GetCellType(c)}, expected a hexahedron")
    quality = vtk.vtkMeshQuality()
    quality.SetInputData(ds)
    quality.SetHexQualityMeasureToVolume()
    quality.Update()
    vol = quality.GetOutput().GetCellData().GetArray("Quality")
    for c in range(ds.GetNumberOfCells()):
        if abs(vol.GetTuple1(c) - DX ** 3) > 1e-12:
            fail(f"{what}: cell {c} has volume {vol.GetTuple1(c)}, expected {DX ** 3}")
    return ds.GetNumberOfCells()


def check_exodus(out, ranks, csv_rows):
    seen, cells = {}, {"fem_elements": 0, "pd_cells": 0}
    for name in exodus_names(ranks):
        if not os.path.exists(os.path.join(out, name)):
            fail(f"missing {os.path.join(out, name)}")
        reader = open_exodus(out, name)
        reader.GenerateGlobalNodeIdArrayOn()
        reader.Update()
        for block, ds in blocks(reader.GetOutput()):
            cells[block] += check_hexahedra(ds, f"{name}/{block}")
            pd = ds.GetPointData()
            disp, region, dup, gids = (pd.GetArray(n) for n in ("displacement_", "region", "duplicate", "GlobalNodeId"))
            if None in (disp, region, dup, gids):
                fail(f"{name}/{block}: missing point arrays")
            for k in range(ds.GetNumberOfPoints()):
                gid = int(gids.GetTuple1(k)) - 1
                p = ds.GetPoint(k)
                if node_of(*p) != gid:
                    fail(f"{name}: global id {gid} at {p}")
                if dup.GetTuple1(k) == 0 and seen.setdefault(gid, name) != name:
                    fail(f"node {gid} is owned by {seen[gid]} and {name}")
                check_node(gid, p, disp.GetTuple3(k), region.GetTuple1(k), csv_rows, name)
    if len(seen) != N ** 3 - REMOVED:
        fail(f"Exodus: {len(seen)} owned nodes, expected {N ** 3 - REMOVED}")
    if cells != {"fem_elements": CELLS - PD_CELLS, "pd_cells": PD_CELLS}:
        fail(f"Exodus cells {cells}")


def check_vtu(out, ranks, csv_rows):
    ds, ghost = open_pvtu(out, ranks, fail)
    pd = ds.GetPointData()
    disp, region = pd.GetArray("displacement"), pd.GetArray("region")
    seen = set()
    for k in range(ds.GetNumberOfPoints()):
        p = ds.GetPoint(k)
        gid = node_of(*p)
        check_node(gid, p, disp.GetTuple3(k), region.GetTuple1(k), csv_rows, "fempd.pvtu")
        if ghost.GetTuple1(k) == 0:
            if gid in seen:
                fail(f"fempd.pvtu: node {gid} appears twice without a ghost mark")
            seen.add(gid)
    if len(seen) != N ** 3:
        fail(f"fempd.pvtu: {len(seen)} unmarked nodes, expected {N ** 3}")
    fem = ds.GetCellData().GetArray("fem_element")
    all_pd = sum(1 for c in range(ds.GetNumberOfCells()) if fem.GetTuple1(c) == 0)
    if check_hexahedra(ds, "fempd.pvtu") != CELLS or all_pd != PD_CELLS:
        fail(f"fempd.pvtu: {ds.GetNumberOfCells()} cells, {all_pd} all-PD")


def main():
    global CELLS, REMOVED
    out, ranks = sys.argv[1], int(sys.argv[2])
    if len(sys.argv) > 3 and sys.argv[3] == "cutout":
        CELLS -= 4 * 16 * 4  # x in 1.5..2, z in 0..0.5: no PD cell among them
        REMOVED = 4 * 17 * 4  # x in 1.625..2, z in 0..0.375
    csv_rows = read_csv(os.path.join(out, "nodes.csv"))
    check_exodus(out, ranks, csv_rows)
    check_vtu(out, ranks, csv_rows)
    print("vtk-cube-ok")


if __name__ == "__main__":
    main()

"""Opening a fempd run's Exodus files with VTK (python3-vtk9), for the test scripts
beside this one (docs/output.md: file names, blocks, variables)."""
import os

import vtk


def exodus_names(ranks):
    """fempd.e on one rank; the Nemesis spread names fempd.e.N.r (r padded) on N."""
    if ranks == 1:
        return ["fempd.e"]
    return [f"fempd.e.{ranks}.{r:0{len(str(ranks))}d}" for r in range(ranks)]


def open_exodus(out, name):
    """A vtkExodusIIReader on OUT/NAME with every nodal variable on and the points
    undisplaced; UpdateInformation done, Update left to the caller (time steps)."""
    reader = vtk.vtkExodusIIReader()
    reader.SetFileName(os.path.join(out, name))
    reader.UpdateInformation()
    reader.SetAllArrayStatus(vtk.vtkExodusIIReader.NODAL, 1)
    reader.ApplyDisplacementsOff()
    return reader


def blocks(multiblock):
    """(block name, data set) of each element block of a reader's output."""
    it = multiblock.NewIterator()
    it.InitTraversal()
    while not it.IsDoneWithTraversal():
        yield it.GetCurrentMetaData().Get(vtk.vtkCompositeDataSet.NAME()), it.GetCurrentDataObject()
        it.GoToNextItem()


def open_pvtu(out, ranks, fail):
    """OUT/fempd.pvtu read whole with vtkXMLPUnstructuredGridReader: (data set, its
    vtkGhostType array), after checking that it names RANKS pieces and carries the
    ghost marks (fail(message) otherwise)."""
    reader = vtk.vtkXMLPUnstructuredGridReader()
    reader.SetFileName(os.path.join(out, "fempd.pvtu"))
    reader.Update()
    if reader.GetNumberOfPieces() != ranks:
        fail(f"fempd.pvtu names {reader.GetNumberOfPieces()} pieces, expected {ranks}")
    ds = reader.GetOutput()
    ghost = ds.GetPointGhostArray()
    if ghost is None:
        fail("the VTU pieces carry no vtkGhostType")
    return ds, ghost

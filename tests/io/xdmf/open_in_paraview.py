"""run.xmf opened by ParaView's XDMF 3 reader (pvpython): at every snapshot time the grains are
the snapshot's points with its radius, velocity and species, and the liquid is a rectilinear grid
on the stored cell edges whose cell fields equal the stored rows, cell for cell in VTK's order
(x fastest), to the bit.

usage: pvpython open_in_paraview.py RUN_FOLDER"""
import os
import sys

import h5py
import numpy as np
from paraview import servermanager as sm
from paraview.simple import Xdmf3ReaderS
from vtkmodules.util.numpy_support import vtk_to_numpy


def fail(msg):
    print("open_in_paraview: " + msg)
    sys.exit(1)


def leaves(o):
    if o.IsA("vtkDataSet"):
        yield o
    elif o.IsA("vtkMultiPieceDataSet"):
        for i in range(o.GetNumberOfPieces()):
            yield from leaves(o.GetPiece(i))
    else:
        for i in range(o.GetNumberOfBlocks()):
            yield from leaves(o.GetBlock(i))


def same(name, vtk_array, stored):
    if vtk_array is None:
        fail(f"{name} is not in what ParaView read")
    v = vtk_to_numpy(vtk_array)
    if v.shape != stored.shape or not np.array_equal(v, stored):
        fail(f"{name} as ParaView reads it differs from the stored dataset")


def main(folder):
    reader = Xdmf3ReaderS(FileName=[os.path.join(folder, "run.xmf")])
    reader.UpdatePipelineInformation()
    snapshots = sorted(os.listdir(os.path.join(folder, "snapshots")))
    times = list(reader.TimestepValues)
    if len(times) != len(snapshots):
        fail(f"{len(times)} time steps for {len(snapshots)} snapshots")
    for t, snap in zip(times, snapshots):
        reader.UpdatePipeline(t)
        blocks = list(leaves(sm.Fetch(reader)))
        points = [b for b in blocks if b.IsA("vtkUnstructuredGrid")]
        grids = [b for b in blocks if b.IsA("vtkRectilinearGrid")]
        if len(points) != 1 or len(grids) != 1:
            fail(f"t = {t}: {len(points)} point sets and {len(grids)} grids, not one of each")
        p, g = points[0], grids[0]
        with h5py.File(os.path.join(folder, "snapshots", snap), "r") as f:
            if f.attrs["time"] != t:
                fail(f"time step {t} is not {snap}'s time")
            same("the grain positions", p.GetPoints().GetData(), f["grains/position"][()])
            for name in ("radius", "velocity", "species"):
                same(f"grains {name}", p.GetPointData().GetArray(name), f["grains/" + name][()])
            for axis, coords in zip("xyz", (g.GetXCoordinates(), g.GetYCoordinates(),
                                            g.GetZCoordinates())):
                same(f"the liquid's {axis} edges", coords, f["fluid/grid/" + axis][()])
            n = (f["fluid"].attrs["nx"], f["fluid"].attrs["ny"], f["fluid"].attrs["nz"])
            if g.GetNumberOfCells() != int(np.prod(n)):
                fail(f"{g.GetNumberOfCells()} liquid cells for a grid of {n}")
            for name, stored in (("velocity_at_centres", "velocity"), ("alpha", "alpha"),
                                 ("pressure", "pressure")):
                same(f"liquid {name}", g.GetCellData().GetArray(name), f["fluid/" + stored][()])
    print(f"open_in_paraview: {len(times)} time steps, grains and liquid as stored")


if __name__ == "__main__":
    main(sys.argv[1])

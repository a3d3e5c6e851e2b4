"""run.xmf read against its HDF5 files: every DataItem names a dataset that exists with exactly
the shape its Dimensions give and the number type and precision it states; the grains are a
Polyvertex of as many points as the positions' rows; the liquid is a 3DRectMesh whose point
counts (z, y, x) are the lengths of its VX, VY, VZ edge arrays and whose cell fields have one
value (or vector) per cell; every snapshot file appears once per collection, at its time.

usage: check_xdmf.py RUN_FOLDER"""
import os
import sys
import xml.etree.ElementTree as ET

import h5py
import numpy as np

KINDS = {("Float", "8"): np.float64, ("Float", "4"): np.float32,
         ("Int", "4"): np.int32, ("Int", "8"): np.int64}


def fail(msg):
    print("check_xdmf: " + msg)
    sys.exit(1)


def dims(e):
    return tuple(int(v) for v in e.get("Dimensions").split())


def resolve(folder, item):
    """The dataset a DataItem names, checked against its Dimensions and number type."""
    path, _, name = item.text.strip().partition(":")
    f = h5py.File(os.path.join(folder, path), "r")
    if name not in f:
        fail(f"{path}:{name} does not exist")
    d = f[name]
    if d.shape != dims(item):
        fail(f"{path}:{name} has shape {d.shape}, the DataItem says {dims(item)}")
    kind = KINDS.get((item.get("NumberType", "Float"), item.get("Precision", "4")))
    if kind is None or d.dtype != kind:
        fail(f"{path}:{name} is {d.dtype}, the DataItem says {item.get('NumberType')} "
             f"{item.get('Precision')}")
    return path, d[()], f


def main(folder):
    root = ET.parse(os.path.join(folder, "run.xmf")).getroot()
    if root.tag != "Xdmf" or root.get("Version") != "3.0":
        fail("the root is not <Xdmf Version=\"3.0\">")
    collections = {g.get("Name"): g for g in root.find("Domain").findall("Grid")}
    for name, c in collections.items():
        if c.get("GridType") != "Collection" or c.get("CollectionType") != "Temporal":
            fail(f"{name} is not a temporal collection")
    if "liquid" not in collections:
        fail("no liquid collection")
    snapshots = sorted(os.listdir(os.path.join(folder, "snapshots")))
    fields = set()
    for cname, c in collections.items():
        grids = c.findall("Grid")
        if len(grids) != len(snapshots):
            fail(f"{cname}: {len(grids)} grids for {len(snapshots)} snapshots")
        for g, snap in zip(grids, snapshots):
            files = {i.text.split(":")[0] for i in g.iter("DataItem")}
            if files != {"snapshots/" + snap}:
                fail(f"{g.get('Name')} reads {files}, not snapshots/{snap}")
            with h5py.File(os.path.join(folder, "snapshots", snap), "r") as f:
                if float(g.find("Time").get("Value")) != f.attrs["time"]:
                    fail(f"{g.get('Name')}: its Time is not the snapshot's")
            top, geo = g.find("Topology"), g.find("Geometry")
            items = geo.findall("DataItem")
            if top.get("TopologyType") == "Polyvertex":
                _, x, _ = resolve(folder, items[0])
                if geo.get("GeometryType") != "XYZ" or x.shape[1] != 3:
                    fail("grain positions are not XYZ rows")
                n = int(top.get("NumberOfElements"))
                if n != x.shape[0]:
                    fail(f"Polyvertex of {n} elements for {x.shape[0]} points")
                points, cells = n, None
            elif top.get("TopologyType") == "3DRectMesh":
                if geo.get("GeometryType") != "VXVYVZ" or len(items) != 3:
                    fail("the liquid's geometry is not VX, VY, VZ")
                edges = [resolve(folder, i)[1] for i in items]
                if any(np.any(np.diff(e) <= 0) for e in edges):
                    fail("cell edges do not increase")
                if dims(top) != tuple(len(e) for e in reversed(edges)):
                    fail(f"3DRectMesh Dimensions {dims(top)} are not the edge counts (z, y, x)")
                points, cells = None, tuple(len(e) - 1 for e in reversed(edges))
            else:
                fail(f"unexpected topology {top.get('TopologyType')}")
            for a in g.findall("Attribute"):
                _, v, _ = resolve(folder, a.find("DataItem"))
                centre, kind = a.get("Center"), a.get("AttributeType")
                # One row per point, or per cell in XDMF's order (x fastest).
                expected = points if centre == "Node" else int(np.prod(cells))
                if v.shape[0] != expected:
                    fail(f"{a.get('Name')}: {v.shape[0]} rows for {expected} {centre}s")
                if (kind == "Vector") != (v.ndim == 2 and v.shape[1] == 3):
                    fail(f"{a.get('Name')}: shape {v.shape} is not a {kind}")
                fields.add(f"{cname}/{a.get('Name')}")
    print("check_xdmf: " + ", ".join(sorted(fields)))


if __name__ == "__main__":
    main(sys.argv[1])
